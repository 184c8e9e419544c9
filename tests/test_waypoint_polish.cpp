// The waypoint polish after refinement (waypoint_polish.hpp): it lowers the exact Z and keeps the
// path feasible, never moves the start or the target, keeps to its budget, does not depend on the
// thread count, and runs only where the waypoints are free (as many control points as waypoints).
// SPSO's benchmark, where it pays, is checked through the command line (test_spso_plugin.cpp).
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "scenario_fixtures.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"
#include "sprout/pipeline/waypoint_polish.hpp"

using namespace sprout;

namespace {

// small_scenario with a sphere beside the start-target line, scored at `samples` waypoints.
Problem problem_with(std::size_t samples) {
  Scenario s = test::small_scenario(nlohmann::json::array(
      {{{"center", {0, -6, 50}}, {"radius", 3}, {"hard_radius", 3}, {"danger_radius", 6}}}));
  s.evaluation.samples = samples;
  return Problem{std::make_shared<const Objective>(std::make_shared<const Scenario>(s)),
                 SplineSpec{12, 3}};
}

// 12 control points from the start to the target, bowed by `bow` m in +y and 5 m up, scored
// exactly.
Candidate bowed(const Problem& problem, double bow) {
  const Scenario& s = problem.scenario();
  Candidate c;
  for (std::size_t i = 0; i < 12; ++i) {
    const double u = static_cast<double>(i) / 11.0;
    Vec3 p = s.start + u * (s.target - s.start);
    p.y() += bow * std::sin(M_PI * u);
    p.z() += 5 * std::sin(2 * M_PI * u);
    c.control_points.push_back(p);
  }
  c.control_points.back() = s.target;  // not start + (target - start), which may round
  c.path = BSplineBasis(12, 3, s.evaluation.samples).evaluate(c.control_points);
  c.evaluation = problem.objective->evaluate(c.path);
  c.route = route_of(s, c.path);
  return c;
}

}  // namespace

TEST_CASE("waypoint polish: lowers the exact Z of a feasible path and keeps it feasible") {
  const Problem problem = problem_with(12);
  const Candidate seed = bowed(problem, 20);
  REQUIRE(seed.evaluation.feasible);
  const PolishResult r = polish_waypoints(problem, seed, 600);
  CHECK(r.skipped.empty());
  CHECK(r.moves > 0);
  CHECK(r.before == seed.evaluation.total);
  const Candidate& c = r.candidate;
  CHECK(c.evaluation.feasible);
  CHECK(c.evaluation.total < seed.evaluation.total - 1.0);
  // The candidate is consistent: its path is its spline's, its evaluation its path's.
  const Waypoints path = BSplineBasis(12, 3, 12).evaluate(c.control_points);
  for (std::size_t i = 0; i < path.size(); ++i) CHECK((path[i] - c.path[i]).norm() < 1e-12);
  CHECK(c.evaluation.total == problem.objective->evaluate(c.path).total);
  CHECK((c.path.front() - problem.scenario().start).norm() < 1e-12);
  CHECK((c.path.back() - problem.scenario().target).norm() < 1e-12);
  CHECK(c.control_points.front() == problem.scenario().start);
  CHECK(c.control_points.back() == problem.scenario().target);
}

TEST_CASE("waypoint polish: keeps to its budget, and the thread count does not change it") {
  const Problem problem = problem_with(12);
  const Candidate seed = bowed(problem, 20);
  const PolishResult one = polish_waypoints(problem, seed, 300, 0, 1);
  const PolishResult three = polish_waypoints(problem, seed, 300, 0, 3);
  // Checked between batches: a batch is at most (n - 2)^2 = 100 evaluations.
  CHECK(one.evaluations <= 300 + 100);
  CHECK(one.evaluations == three.evaluations);
  CHECK(one.moves == three.moves);
  CHECK(one.candidate.control_points == three.candidate.control_points);
  // More budget never ends higher: the polish only keeps moves that lower Z.
  const PolishResult more = polish_waypoints(problem, seed, 900);
  CHECK(more.candidate.evaluation.total <= one.candidate.evaluation.total);
}

TEST_CASE("waypoint polish: without as many control points as waypoints it does not run") {
  const Problem problem = problem_with(40);
  const Candidate seed = bowed(problem, 20);
  REQUIRE(seed.evaluation.feasible);
  const PolishResult r = polish_waypoints(problem, seed, 600);
  CHECK(r.skipped ==
        "it moves waypoints, which needs as many control points as waypoints (12 for 40)");
  CHECK(r.evaluations == 0);
  CHECK(r.candidate.control_points == seed.control_points);
}

TEST_CASE("waypoint polish: an infeasible path, or no budget, is returned unchanged") {
  const Problem problem = problem_with(12);
  const Candidate through = bowed(problem, -9);  // through the sphere at y = -6
  REQUIRE_FALSE(through.evaluation.feasible);
  const PolishResult r = polish_waypoints(problem, through, 600);
  CHECK(r.skipped == "the path is not feasible");
  CHECK(r.candidate.control_points == through.control_points);
  const PolishResult none = polish_waypoints(problem, bowed(problem, 20), 0);
  CHECK(none.moves == 0);
  CHECK(none.evaluations == 0);
}
