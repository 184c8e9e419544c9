// The refiner battery can fail: deliberately broken refiners must each be rejected by a verdict of
// refiner_verdicts.hpp, the one the conformance suite applies to every registered refiner. The
// first three would pass a battery that asks only "no worse than the seed", since refine() keeps
// the seed whenever a proposal is worse or infeasible.
#include <doctest/doctest.h>

#include "refiner_verdicts.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

RefineProposal proposal_of(Waypoints control_points, std::size_t evaluations) {
  RefineProposal p;
  p.points.push_back({std::move(control_points), ""});
  p.status = "success";
  p.evaluations = evaluations;
  return p;
}

// Proposes the seed itself: does nothing, and says it succeeded.
class EchoRefiner final : public Refiner {
 public:
  RefineProposal propose(const Problem&, const Candidate& seed,
                         const RefineBudget&) const override {
    return proposal_of(seed.control_points, 1);
  }
};

// Proposes the seed with its interior control points zigzagging 25 m to either side: longer and
// turning more, so worse (or infeasible, where a zig reaches a threat).
class ZigzagRefiner final : public Refiner {
 public:
  RefineProposal propose(const Problem&, const Candidate& seed,
                         const RefineBudget&) const override {
    Waypoints points = seed.control_points;
    for (std::size_t i = 1; i + 1 < points.size(); ++i) points[i].y() += i % 2 ? 25.0 : -25.0;
    return proposal_of(std::move(points), 1);
  }
};

// Proposes the straight line from start to target, shorter than any seed but through threats.
class StraightThroughRefiner final : public Refiner {
 public:
  RefineProposal propose(const Problem& problem, const Candidate& seed,
                         const RefineBudget&) const override {
    const Scenario& s = problem.scenario();
    Waypoints points(seed.control_points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
      const double t = static_cast<double>(i) / static_cast<double>(points.size() - 1);
      points[i] = s.start + t * (s.target - s.start);
    }
    return proposal_of(std::move(points), 1);
  }
};

// SLSQP run with the default budget (2000 evaluations), whatever it is asked for.
class BudgetIgnoringRefiner final : public Refiner {
 public:
  BudgetIgnoringRefiner()
      : slsqp_(builtin_refiner_registry().create(
            "nlopt:LD_SLSQP", builtin_refiner_registry().default_options("nlopt:LD_SLSQP"))) {}
  RefineProposal propose(const Problem& problem, const Candidate& seed,
                         const RefineBudget&) const override {
    return slsqp_->propose(problem, seed, RefineBudget{});
  }

 private:
  std::unique_ptr<Refiner> slsqp_;
};

Waypoints sampled_path(const Problem& problem, const Waypoints& control_points) {
  return BSplineBasis(control_points.size(), problem.spline.degree,
                      problem.scenario().evaluation.samples)
      .evaluate(control_points);
}

}  // namespace

TEST_CASE("refiner verdicts: each broken refiner is rejected") {
  const Problem problem = test::paper_problem();
  static const std::vector<Candidate> seeds = test::gain_verdict_seeds(problem);
  REQUIRE(seeds.size() == 3);

  SUBCASE("a refiner returning its input gains nothing") {
    const double gain = test::refiner_median_gain(EchoRefiner().refine(problem, seeds, {}));
    CHECK(gain == 0.0);
    CHECK(test::refiner_gain_verdict(gain, test::kDerivativeFreeRefinerMinGain) != "");
  }
  SUBCASE("a refiner proposing worse paths gains nothing") {
    // What it proposes is worse (+inf when infeasible) for every seed: it is broken as claimed.
    for (const Candidate& seed : seeds) {
      const Waypoints proposed =
          ZigzagRefiner().propose(problem, seed, {}).points.front().control_points;
      CHECK(problem.objective->total(sampled_path(problem, proposed)) > seed.evaluation.total);
    }
    const double gain = test::refiner_median_gain(ZigzagRefiner().refine(problem, seeds, {}));
    CHECK(test::refiner_gain_verdict(gain, test::kDerivativeFreeRefinerMinGain) != "");
  }
  SUBCASE("a refiner proposing an infeasible path gains nothing") {
    const Waypoints proposed =
        StraightThroughRefiner().propose(problem, seeds.front(), {}).points.front().control_points;
    const Evaluation straight = problem.objective->evaluate(sampled_path(problem, proposed));
    REQUIRE_FALSE(straight.feasible);
    // Were it feasible, it would win: its length alone is below every seed's Z.
    CHECK(straight.term("length") < seeds.front().evaluation.total);
    const double gain =
        test::refiner_median_gain(StraightThroughRefiner().refine(problem, seeds, {}));
    CHECK(test::refiner_gain_verdict(gain, test::kDerivativeFreeRefinerMinGain) != "");
  }
  SUBCASE("a refiner ignoring its budget fails the budget verdict") {
    CHECK(test::refiner_budget_verdict(BudgetIgnoringRefiner(), problem, seeds.front()) != "");
  }
}
