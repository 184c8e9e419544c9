// The cost-term gradient check can fail: a term whose surrogate gradient is 0.1 % too large
// (the value itself right) must be rejected by the verdict test_gradients.cpp applies to every
// standard term. The measured gap of the honest terms is logged, so the tolerance's margin is seen.
#include <doctest/doctest.h>

#include <algorithm>

#include "path_fixtures.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/objective/standard_terms.hpp"
#include "term_verdicts.hpp"

using namespace sprout;

namespace {

// Z1 with its gradient scaled by `factor`: a plausible slip (a dropped term, a wrong constant).
class MisscaledGradientLength final : public CostTerm {
 public:
  explicit MisscaledGradientLength(double factor) : factor_(factor) {}
  std::string name() const override { return "misscaled_length"; }
  double value(const Scenario& s, const Waypoints& path) const override {
    return honest_.value(s, path);
  }
  double surrogate(const Scenario& s, const Waypoints& path, Waypoints* grad) const override {
    if (!grad) return honest_.surrogate(s, path, nullptr);
    Waypoints own(path.size(), Vec3::Zero());
    const double v = honest_.surrogate(s, path, &own);
    for (std::size_t i = 0; i < path.size(); ++i) (*grad)[i] += factor_ * own[i];
    return v;
  }

 private:
  LengthTerm honest_;
  double factor_;
};

}  // namespace

TEST_CASE("term verdicts: a gradient 0.1 % off is rejected, the honest terms pass") {
  const auto s = test::paper();
  const SurrogateOptions options;
  const LengthTerm length;
  const AltitudeTerm altitude(options);
  const ThreatTerm threat(options);
  const ManeuverTerm maneuver(options);
  double worst = 0;
  for (unsigned seed : {1u, 2u}) {
    CAPTURE(seed);
    const Waypoints path = test::paper_route(*s, 15.0, seed);
    for (const CostTerm* term :
         {static_cast<const CostTerm*>(&length), static_cast<const CostTerm*>(&altitude),
          static_cast<const CostTerm*>(&threat), static_cast<const CostTerm*>(&maneuver)}) {
      CHECK(test::term_gradient_verdict(*term, *s, path) == "");
      const double gap =
          check_term_gradient(*term, *s, path, test::kTermGradientStep).relative_error;
      worst = std::max(worst, gap);
    }
    CHECK(test::term_gradient_verdict(MisscaledGradientLength(1.001), *s, path) != "");
    CHECK(test::term_gradient_verdict(MisscaledGradientLength(0.999), *s, path) != "");
    CHECK(test::term_gradient_verdict(MisscaledGradientLength(1.0), *s, path) == "");
  }
  // Measured: 5.9e-6, Z4's; the tolerance's margin is stated in term_verdicts.hpp.
  MESSAGE("worst relative gradient gap of the standard terms: "
          << worst << " (tolerance " << test::kTermGradientTolerance << ")");
}
