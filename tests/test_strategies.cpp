// Each strategy switch of the plant-growth seeder changes its behaviour in the direction
// docs/algorithms.md states, on the paper scenario (the paper's four and sprout's extensions).
#include <doctest/doctest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "scenario_fixtures.hpp"
#include "sprout/pipeline/seeder.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

using namespace sprout;

namespace {

SeedResult seed_with(const std::string& seeder, const std::vector<std::string>& settings,
                     std::size_t iterations = 60, std::uint64_t seed = 1) {
  const SeederRegistry registry = builtin_seeder_registry();
  OptionValues options = registry.default_options(seeder);
  for (const auto& s : settings) options.assign(s);
  return registry.create(seeder, options)
      ->seed(test::paper_problem(), SeedRequest{seed, Budget{iterations, 0, 0}, 5});
}

double best(const SeedResult& r, const char* term = nullptr) {
  REQUIRE(r.found());
  const Evaluation& e = r.candidates.front().evaluation;
  return term ? e.term(term) : e.total;
}

bool holds_north_route(const SeedResult& r) {
  for (const auto& c : r.candidates) {
    if (c.route.rfind("LLL", 0) == 0) return true;  // north-west of the first three threats
  }
  return false;
}

}  // namespace

TEST_CASE("strategies: explore_routes reaches more routes, the north one among them") {
  const SeedResult on = seed_with("mspgpp", {}, 100);
  const SeedResult off = seed_with("mspgpp", {"explore_routes=off"}, 100);
  CHECK(on.candidates.size() > off.candidates.size());
  CHECK(on.candidates.size() >= 3);
  CHECK(holds_north_route(on));
  CHECK_FALSE(holds_north_route(off));
}

TEST_CASE("strategies: danger_shadow keeps growth out of the danger zones (a lower Z3)") {
  // Without route exploration, which finds the route clear of the zones on its own.
  const double on = best(seed_with("mspgpp", {"explore_routes=off"}), "threat");
  const double off =
      best(seed_with("mspgpp", {"explore_routes=off", "danger_shadow=off"}), "threat");
  CHECK(on < 0.5 * off);
}

TEST_CASE("strategies: multi_objective ranks by Z, not length (a lower best Z)") {
  const double on = best(seed_with("pgpp", {"multi_objective=on"}));
  const double off = best(seed_with("pgpp", {}));
  CHECK(on < off);
}

TEST_CASE("strategies: threat_sphere keeps grown paths out of the hard radii") {
  // PGPP's obstacles are R_o: now and then one of its paths crosses a threat sphere and scores
  // infeasible (a few in 500 runs); with the sphere as the obstacle, none does.
  std::size_t off = 0, on = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    off += seed_with("pgpp", {"choice_pool=6"}, 100, seed).infeasible_offers;
    on += seed_with("pgpp", {"threat_sphere=on"}, 100, seed).infeasible_offers;
  }
  CHECK(off > 0);
  CHECK(on == 0);
}

TEST_CASE("strategies: choice_pool makes the runs of one seeding differ") {
  auto history_of = [](const std::vector<std::string>& settings) {
    return seed_with("mspgpp", settings, 40).history;
  };
  // With the brightest cube always taken, the best Z stops changing early: the runs are alike.
  const std::vector<double> one = history_of({"choice_pool=1", "explore_routes=off"});
  const std::vector<double> six = history_of({"explore_routes=off"});
  auto changes = [](const std::vector<double>& h) {
    std::size_t n = 0;
    for (std::size_t i = 1; i < h.size(); ++i) n += h[i] != h[i - 1];
    return n;
  };
  CHECK(changes(one) < changes(six));
}

TEST_CASE("strategies: smoothing carries grown paths as small splines") {
  const SeedResult on = seed_with("mspgpp", {});
  const SeedResult off = seed_with("mspgpp", {"smoothing=off"});
  REQUIRE(on.found());
  REQUIRE(off.found());
  // Smoothed: 12 control points, 24 or 48 at most. Raw: the corners of a grown polyline need
  // more for a spline within 0.5 % of its Z.
  std::size_t most = 0;
  for (const auto& c : on.candidates) CHECK(c.control_points.size() <= 48);
  for (const auto& c : off.candidates) most = std::max(most, c.control_points.size());
  CHECK(most > 12);
}

TEST_CASE("strategies: bezier smooths by eq. 29, a curve that strays from the grown path") {
  const SeedResult spline = seed_with("mspgpp", {}, 30);
  const SeedResult bezier = seed_with("mspgpp", {"bezier=on"}, 30);
  REQUIRE(bezier.found());
  CHECK(bezier.candidates.front().path != spline.candidates.front().path);
  // A Bezier curve through all grown nodes is one global polynomial: flatter than the path.
  CHECK(bezier.candidates.front().evaluation.term("length") <
        spline.candidates.front().evaluation.term("length") * 1.2);
}
