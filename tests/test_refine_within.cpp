// Refining only the competitive candidates (RefineBudget::within): a candidate whose exact Z is
// far above the best one's keeps its seed, reported "skipped"; with within 0 every candidate is
// refined.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "scenario_fixtures.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

Problem open_problem() {
  return Problem{
      std::make_shared<const Objective>(std::make_shared<const Scenario>(test::small_scenario())),
      SplineSpec{}};
}

// 8 control points from the start to the target, bowed by `bow` m in +y, scored exactly.
Candidate bowed(const Problem& problem, double bow) {
  const Scenario& s = problem.scenario();
  Candidate c;
  for (std::size_t i = 0; i < 8; ++i) {
    const double u = static_cast<double>(i) / 7.0;
    Vec3 p = s.start + u * (s.target - s.start);
    p.y() += bow * std::sin(M_PI * u);
    c.control_points.push_back(p);
  }
  c.path = BSplineBasis(8, problem.spline.degree, s.evaluation.samples).evaluate(c.control_points);
  c.evaluation = problem.objective->evaluate(c.path);
  c.route = route_of(s, c.path);
  return c;
}

}  // namespace

TEST_CASE("refine within: a candidate far above the best keeps its seed, reported skipped") {
  const Problem problem = open_problem();
  const std::vector<Candidate> seeds = {bowed(problem, 2), bowed(problem, 30)};
  REQUIRE(seeds[1].evaluation.total > 1.1 * seeds[0].evaluation.total);
  const RefinerRegistry refiners = builtin_refiner_registry();
  const auto slsqp = refiners.create("nlopt:LD_SLSQP", refiners.default_options("nlopt:LD_SLSQP"));

  RefineBudget budget;
  budget.evaluations = 300;
  budget.within = 0.1;
  const RefineResult r = slsqp->refine(problem, seeds, budget);
  REQUIRE(r.reports.size() == 2);
  CHECK(r.reports[0].status != "skipped");
  CHECK(r.reports[0].accepted);
  CHECK(r.reports[1].status == "skipped");
  CHECK_FALSE(r.reports[1].accepted);
  CHECK(r.reports[1].after == seeds[1].evaluation.total);
  CHECK(r.reports[1].message.rfind("not refined: its Z is more than 10 % above the best", 0) == 0);
  CHECK(r.candidates.size() == 2);  // the skipped one stays, with its seed

  budget.within = 0;
  const RefineResult all = slsqp->refine(problem, seeds, budget);
  CHECK(all.reports[1].status != "skipped");
  CHECK(all.reports[1].accepted);
}
