// The control-point shortcut before refinement (control_shortcut.hpp): it removes a detour the
// scene does not need, keeps one it does, never makes a path worse or infeasible, never moves
// the start or the target, keeps to its budget, and does not depend on the thread count.
#include <doctest/doctest.h>

#include <cmath>
#include <memory>

#include "scenario_fixtures.hpp"
#include "sprout/path/bspline.hpp"
#include "sprout/path/route.hpp"
#include "sprout/pipeline/control_shortcut.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

Problem problem_over(const nlohmann::json& threats) {
  return Problem{std::make_shared<const Objective>(
                     std::make_shared<const Scenario>(test::small_scenario(threats))),
                 SplineSpec{}};
}

// `m` control points from the start to the target, bowed sideways (+y) by `bow` metres at the
// middle (a half sine), scored exactly.
Candidate bowed_candidate(const Problem& problem, std::size_t m, double bow) {
  const Scenario& s = problem.scenario();
  Candidate c;
  for (std::size_t i = 0; i < m; ++i) {
    const double u = static_cast<double>(i) / static_cast<double>(m - 1);
    Vec3 p = s.start + u * (s.target - s.start);
    p.y() += bow * std::sin(M_PI * u);
    c.control_points.push_back(p);
  }
  c.path = BSplineBasis(m, problem.spline.degree, s.evaluation.samples).evaluate(c.control_points);
  c.evaluation = problem.objective->evaluate(c.path);
  c.route = route_of(s, c.path);
  return c;
}

// The largest distance of any control point from the start-target line.
double off_line(const Scenario& s, const Waypoints& controls) {
  const Vec3 axis = (s.target - s.start).normalized();
  double worst = 0;
  for (const auto& p : controls) {
    const Vec3 d = p - s.start;
    worst = std::max(worst, (d - d.dot(axis) * axis).norm());
  }
  return worst;
}

// A sphere on the start-target line (y = 3), hard radius 5, danger radius 8.
nlohmann::json sphere_on_the_line() {
  return nlohmann::json::array(
      {{{"center", {0, 3, 50}}, {"radius", 5}, {"hard_radius", 5}, {"danger_radius", 8}}});
}

auto default_mspgpp() {
  const SeederRegistry seeders = builtin_seeder_registry();
  return seeders.create("mspgpp", seeders.default_options("mspgpp"));
}

auto default_refiner(const std::string& name) {
  const RefinerRegistry refiners = builtin_refiner_registry();
  return refiners.create(name, refiners.default_options(name));
}

}  // namespace

TEST_CASE("shortcut: a detour through empty space is straightened to the start-target line") {
  const Problem problem = problem_over(nlohmann::json::array());
  const Candidate seed = bowed_candidate(problem, 8, 30.0);
  REQUIRE(seed.evaluation.feasible);
  REQUIRE(off_line(problem.scenario(), seed.control_points) > 29.0);

  const ShortcutResult r = shortcut_control_points(problem, seed, 200);
  CHECK(r.shortcuts >= 1);
  CHECK(r.evaluations <= 200);
  // The longest span, tried first, holds here: every control point lands on the line.
  CHECK(off_line(problem.scenario(), r.candidate.control_points) < 1e-9);
  CHECK(r.candidate.evaluation.feasible);
  CHECK(r.candidate.evaluation.total < seed.evaluation.total);
  CHECK(r.candidate.control_points.front() == seed.control_points.front());
  CHECK(r.candidate.control_points.back() == seed.control_points.back());
  // The candidate's path and evaluation are those of its new control points.
  const Scenario& s = problem.scenario();
  const Waypoints path = BSplineBasis(8, problem.spline.degree, s.evaluation.samples)
                             .evaluate(r.candidate.control_points);
  CHECK(problem.objective->evaluate(path).total == r.candidate.evaluation.total);
}

TEST_CASE("shortcut: a detour the scene needs is kept feasible, only shortened") {
  const Problem problem = problem_over(sphere_on_the_line());
  const Candidate seed = bowed_candidate(problem, 8, 30.0);
  REQUIRE(seed.evaluation.feasible);
  // The straight line itself runs through the sphere.
  REQUIRE_FALSE(bowed_candidate(problem, 8, 0.0).evaluation.feasible);

  const ShortcutResult r = shortcut_control_points(problem, seed, 400);
  CHECK(r.candidate.evaluation.feasible);
  CHECK(r.candidate.evaluation.total <= seed.evaluation.total);
  CHECK(r.shortcuts >= 1);  // the bow is wider than the sphere needs
  CHECK(off_line(problem.scenario(), r.candidate.control_points) > 5.0);
  CHECK(r.candidate.route == seed.route);
}

TEST_CASE("shortcut: an infeasible seed is returned as it is, without an evaluation") {
  const Problem problem = problem_over(sphere_on_the_line());
  const Candidate seed = bowed_candidate(problem, 8, 0.0);
  REQUIRE_FALSE(seed.evaluation.feasible);
  const ShortcutResult r = shortcut_control_points(problem, seed, 200);
  CHECK(r.evaluations == 0);
  CHECK(r.shortcuts == 0);
  CHECK(r.candidate.control_points == seed.control_points);
}

TEST_CASE("shortcut: it keeps to its evaluation budget; 0 evaluations change nothing") {
  const Problem problem = problem_over(sphere_on_the_line());
  const Candidate seed = bowed_candidate(problem, 12, 30.0);
  CHECK(shortcut_control_points(problem, seed, 3).evaluations == 3);
  const ShortcutResult none = shortcut_control_points(problem, seed, 0);
  CHECK(none.evaluations == 0);
  CHECK(none.candidate.control_points == seed.control_points);
}

TEST_CASE("shortcut: the candidates' shortcuts do not depend on the thread count") {
  const Problem problem = problem_over(sphere_on_the_line());
  const std::vector<Candidate> seeds = {bowed_candidate(problem, 8, 30.0),
                                        bowed_candidate(problem, 10, -25.0),
                                        bowed_candidate(problem, 12, 40.0)};
  const ShortcutStage one = shortcut_candidates(problem, seeds, 300, 0, 1);
  const ShortcutStage two = shortcut_candidates(problem, seeds, 300, 0, 2);
  REQUIRE(one.candidates.size() == seeds.size());
  CHECK(one.evaluations == two.evaluations);
  CHECK(one.shortcuts == two.shortcuts);
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    CHECK(one.candidates[i].control_points == two.candidates[i].control_points);
  }
}

TEST_CASE("shortcut: in plan_path it runs between seeding and refinement, and only when refining") {
  const Problem& problem = test::paper_problem();
  const auto seeder = default_mspgpp();
  const auto slsqp = default_refiner("nlopt:LD_SLSQP");
  PlanRequest request;
  request.seeding = {3, {40, 0, 0}, 3};
  request.threads = 1;

  const PlanResult raw = plan_path(problem, *seeder, nullptr, request);
  CHECK_FALSE(raw.shortcut.has_value());

  const PlanResult refined = plan_path(problem, *seeder, slsqp.get(), request);
  REQUIRE(refined.shortcut.has_value());
  REQUIRE(refined.refinement.has_value());
  // The refiner starts from the shortcut candidates: each report's "before" is one of theirs,
  // never above the seed it came from.
  double seeds_best = refined.seeding.candidates.front().evaluation.total;
  double shortcut_best = seeds_best;
  for (const auto& c : refined.shortcut->candidates) {
    shortcut_best = std::min(shortcut_best, c.evaluation.total);
  }
  CHECK(shortcut_best <= seeds_best);
  for (const auto& r : refined.refinement->reports) {
    bool from_a_shortcut = false;
    for (const auto& c : refined.shortcut->candidates) {
      from_a_shortcut = from_a_shortcut || r.before == c.evaluation.total;
    }
    CHECK(from_a_shortcut);
  }

  request.shortcut_evaluations = 0;
  const PlanResult without = plan_path(problem, *seeder, slsqp.get(), request);
  CHECK_FALSE(without.shortcut.has_value());
  CHECK(without.refinement->reports.front().before ==
        without.seeding.candidates.front().evaluation.total);
}

TEST_CASE("shortcut: unless the request says, the refiner's default decides (ipopt: none)") {
  const Problem& problem = test::paper_problem();
  const auto seeder = default_mspgpp();
  const auto ipopt = default_refiner("ipopt");
  CHECK(ipopt->default_shortcut_evaluations() == 0);
  PlanRequest request;
  request.seeding = {3, {20, 0, 0}, 2};
  request.threads = 1;
  request.refine_budget = {100, 0, 0};
  CHECK_FALSE(plan_path(problem, *seeder, ipopt.get(), request).shortcut.has_value());
  request.shortcut_evaluations = 50;
  const PlanResult asked = plan_path(problem, *seeder, ipopt.get(), request);
  REQUIRE(asked.shortcut.has_value());
  CHECK(asked.shortcut->evaluations >= 1);
  CHECK(asked.shortcut->evaluations <= 50 * asked.seeding.candidates.size());
}
