#pragma once
// The stall rule of the NLopt refiners: a run ends once the best feasible value it has seen has
// not fallen by more than a relative `tolerance` within `iterations` objective calls. SLSQP meets
// its xtol/ftol late on a surrogate that is only piecewise smooth (a segment's node count changes
// in steps) and spends many calls creeping along the last fraction of a percent. Off by default
// (NloptRefinerOptions::stall_iterations): on `paper` and SPSO's benchmark the creep has gaps of
// up to 180 calls below 0.01 %, so a patience that leaves their results as they are saves a long
// path little (docs/refinement.md, *Budget per candidate*). Deterministic: it counts calls.
#include <cmath>
#include <cstddef>
#include <optional>

namespace sprout::nlopt_detail {

struct StallRule {
  std::size_t iterations = 0;  // objective calls without enough improvement; 0: never stall
  double tolerance = 0;        // relative improvement that counts
};

class StallWatch {
 public:
  explicit StallWatch(StallRule rule) : rule_(rule) {}

  // A value of a point that meets the solver's constraints, seen at objective call `call`.
  void feasible(double value, std::size_t call) {
    if (!reference_ || value < *reference_ - rule_.tolerance * std::fabs(*reference_)) {
      reference_ = value;
      since_ = call;
    }
  }
  // True once `iterations` calls have passed since the last improvement that counted. Never
  // before the first feasible point: a run still looking for one is not stalled.
  bool stalled(std::size_t call) const {
    return rule_.iterations > 0 && reference_ && call - since_ >= rule_.iterations;
  }
  const StallRule& rule() const { return rule_; }

 private:
  StallRule rule_;
  std::optional<double> reference_;
  std::size_t since_ = 0;
};

}  // namespace sprout::nlopt_detail
