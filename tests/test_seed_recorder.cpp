// The bookkeeping shared by every seeder: the pool of distinct candidates, the budget, the history.
#include <doctest/doctest.h>

#include <limits>

#include "path_fixtures.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/pipeline/seed_recorder.hpp"

using namespace sprout;

namespace {

using test::paper_problem;

Waypoints shifted_route(const Scenario& s, double dy) {
  Waypoints c = test::paper_route_controls(s, 0, 1);
  for (std::size_t i = 1; i + 1 < c.size(); ++i) c[i].y() += dy;
  return BSplineBasis(c.size(), 3, s.evaluation.samples).evaluate(c);
}

}  // namespace

TEST_CASE("seed recorder: keeps the best candidate of each of the k best routes, best first") {
  const Problem problem = paper_problem();
  const Scenario& s = problem.scenario();
  SeedRecorder recorder(problem, SeedRequest{1, Budget{10, 0, 0}, 2});
  const double z0 = recorder.offer_path(shifted_route(s, 0));
  const double z_near = recorder.offer_path(shifted_route(s, 1.0));  // the same route, 1 m off
  REQUIRE(std::isfinite(z0));
  REQUIRE(std::isfinite(z_near));
  REQUIRE(recorder.pool().size() == 1);  // one route: the better of the two stands for it
  const std::string north = recorder.pool().front().route;
  // A path south of the threat wall: every threat on its other side.
  Waypoints south = {s.start,         {300, 120, 280}, {520, 180, 270},
                     {700, 300, 260}, {820, 520, 255}, s.target};
  const double z_south =
      recorder.offer_path(BSplineBasis(south.size(), 3, s.evaluation.samples).evaluate(south));
  REQUIRE(std::isfinite(z_south));
  recorder.end_iteration();
  const SeedResult r = recorder.finish();
  REQUIRE(r.candidates.size() == 2);
  const double kept_twin = std::min(z0, z_near);
  const double best = std::min(kept_twin, z_south), second = std::max(kept_twin, z_south);
  CHECK(r.candidates[0].evaluation.total == best);
  CHECK(r.candidates[1].evaluation.total == second);
  CHECK(r.candidates[0].route != r.candidates[1].route);
  CHECK((r.candidates[0].route == north || r.candidates[1].route == north));
  CHECK(r.history == std::vector<double>{best});
}

TEST_CASE("seed recorder: with room for one route, the better route holds it") {
  const Problem problem = paper_problem();
  const Scenario& s = problem.scenario();
  SeedRecorder recorder(problem, SeedRequest{1, Budget{10, 0, 0}, 1});
  Waypoints south = {s.start,         {300, 120, 280}, {520, 180, 270},
                     {700, 300, 260}, {820, 520, 255}, s.target};
  const Waypoints south_path = BSplineBasis(south.size(), 3, s.evaluation.samples).evaluate(south);
  const double z_south = recorder.offer_path(south_path);
  const double z_north = recorder.offer_path(shifted_route(s, 0));
  REQUIRE(std::isfinite(z_south));
  REQUIRE(std::isfinite(z_north));
  REQUIRE(z_north != z_south);
  REQUIRE(recorder.pool().size() == 1);
  const double better = std::min(z_north, z_south);
  CHECK(recorder.pool().front().evaluation.total == better);
  // Offered again, the worse route does not displace it.
  recorder.offer_path(z_south > z_north ? south_path : shifted_route(s, 0));
  REQUIRE(recorder.pool().size() == 1);
  CHECK(recorder.pool().front().evaluation.total == better);
}

TEST_CASE("seed recorder: an offered path becomes a spline that reproduces it") {
  const Problem problem = paper_problem();
  const Scenario& s = problem.scenario();
  SeedRecorder recorder(problem, SeedRequest{1, Budget{10, 0, 0}, 5});
  // A polyline with corners: no 12-point spline is within 0.5 % of its Z.
  Waypoints corners = resample_by_arc_length(
      {s.start, {250, 420, 300}, {420, 560, 280}, {700, 700, 260}, s.target}, s.evaluation.samples);
  const Evaluation original = problem.objective->evaluate(corners);
  REQUIRE(original.feasible);
  const double z = recorder.offer_path(corners);
  REQUIRE(recorder.pool().size() == 1);
  const Candidate& c = recorder.pool().front();
  CHECK(c.control_points.size() >= problem.spline.control_points);
  CHECK(std::fabs(z - original.total) <= SeedRecorder::kFitTolerance * original.total);
  const Waypoints sampled =
      BSplineBasis(c.control_points.size(), 3, s.evaluation.samples).evaluate(c.control_points);
  for (std::size_t i = 0; i < sampled.size(); ++i) CHECK((sampled[i] - c.path[i]).norm() < 1e-9);
}

TEST_CASE("seed recorder: an infeasible path is kept only for the report") {
  const Problem problem = paper_problem();
  const Scenario& s = problem.scenario();
  SeedRecorder recorder(problem, SeedRequest{1, Budget{10, 0, 0}, 5});
  Waypoints straight;
  for (std::size_t i = 0; i < s.evaluation.samples; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(s.evaluation.samples - 1);
    straight.push_back(s.start + t * (s.target - s.start));
  }
  CHECK(std::isinf(recorder.offer_path(straight)));
  recorder.end_iteration();
  const SeedResult r = recorder.finish();
  CHECK_FALSE(r.found());
  CHECK(r.best_infeasible.size() == 1);
  CHECK(r.infeasible_offers == 1);
  CHECK(std::isinf(r.history.front()));
  CHECK(r.iterations_to_within(0.01) == 0);
}

TEST_CASE("seed recorder: the budget stops by iterations, then evaluations") {
  const Problem problem = paper_problem();
  SeedRecorder by_iterations(problem, SeedRequest{1, Budget{3, 0, 0}, 5});
  int n = 0;
  while (by_iterations.may_continue()) {
    by_iterations.end_iteration();
    ++n;
  }
  CHECK(n == 3);
  CHECK(by_iterations.finish().stop_reason == "iterations");

  SeedRecorder by_evaluations(problem, SeedRequest{1, Budget{100, 2, 0}, 5});
  const Waypoints path = shifted_route(problem.scenario(), 0);
  while (by_evaluations.may_continue()) {
    by_evaluations.evaluate(path);
    by_evaluations.end_iteration();
  }
  const SeedResult r = by_evaluations.finish();
  CHECK(r.stop_reason == "evaluations");
  CHECK(r.evaluations == 2);
  CHECK(r.iterations == 2);
}

TEST_CASE("seed recorder: iterations to within a tolerance of the final value") {
  SeedResult r;
  Candidate c;
  r.candidates.push_back(c);  // found()
  r.history = {100, 50, 20, 10.05, 10};
  CHECK(r.iterations_to_within(0.01) == 4);
  CHECK(r.iterations_to_within(0.0) == 5);
  // A wandering history (a pool ranked by length): settled only after its last excursion.
  r.history = {10, 30, 10.02, 25, 10, 10};
  CHECK(r.iterations_to_within(0.01) == 5);
  r.history = {7, 7, 7};
  CHECK(r.iterations_to_within(0.01) == 1);
}
