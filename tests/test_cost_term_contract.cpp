// What a cost term of the user's own can say besides its value (cost_term.hpp): no gradient
// (central differences stand in), +inf with a reason (the path is infeasible at any weight), the
// waypoint count it is defined for, and its bound; and the scenario's weights for it.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "scenario_fixtures.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/evaluation_json.hpp"
#include "sprout/objective/finite_difference.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/objective/standard_terms.hpp"
#include "test_support.hpp"

using namespace sprout;
using namespace sprout::test;

namespace {

// The length term with its analytic gradient hidden: what finite differences must reproduce.
class LengthWithoutGradient final : public CostTerm {
 public:
  std::string name() const override { return "plain_length"; }
  double value(const Scenario& s, const Waypoints& p) const override {
    return LengthTerm().value(s, p);
  }
};

// The height of each interior waypoint above the terrain, summed: it has a kink wherever a
// waypoint sits on an edge of the bilinear terrain's cells.
class HeightAboveGround final : public CostTerm {
 public:
  std::string name() const override { return "above_ground"; }
  double value(const Scenario& s, const Waypoints& p) const override {
    double sum = 0;
    for (std::size_t i = 1; i + 1 < p.size(); ++i) sum += p[i].z() - s.ground(p[i].x(), p[i].y());
    return sum;
  }
};

// +inf for any path that goes above z = `ceiling` anywhere, with the reason.
class Ceiling final : public CostTerm {
 public:
  explicit Ceiling(double ceiling) : ceiling_(ceiling) {}
  std::string name() const override { return "ceiling"; }
  double value(const Scenario&, const Waypoints& p) const override {
    for (const auto& w : p) {
      if (w.z() > ceiling_) return std::numeric_limits<double>::infinity();
    }
    return 0;
  }
  std::string infeasibility(const Scenario&, const Waypoints&) const override {
    return "above the ceiling";
  }

 private:
  double ceiling_;
};

class TwelvePoints final : public CostTerm {
 public:
  std::string name() const override { return "twelve"; }
  double value(const Scenario&, const Waypoints& p) const override {
    return static_cast<double>(p.size());
  }
  std::size_t defined_waypoints() const override { return 12; }
};

Waypoints bent_path(const Scenario& s, std::size_t n) {
  Waypoints p;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(n - 1);
    p.push_back(s.start + t * (s.target - s.start) + Vec3(0, 15 * std::sin(3.1 * t), 4 * t * t));
  }
  return p;
}

}  // namespace

TEST_CASE("cost term: a term without a gradient is differentiated by central differences") {
  const auto s = std::make_shared<const Scenario>(small_scenario());
  const Waypoints path = bent_path(*s, 9);
  SurrogateOptions options;
  options.penalty_weight = 0;  // the path is feasible; only the term counts
  Objective plain(s, options);
  for (const char* name : {"length", "altitude", "threat", "maneuver"}) plain.set_weight(name, 0);
  plain.add_term(std::make_shared<LengthWithoutGradient>(), 1.0);
  CHECK(terms_without_gradient(plain) == std::vector<std::string>{"plain_length"});

  Waypoints numeric, exact(path.size(), Vec3::Zero());
  plain.surrogate(path, &numeric);
  LengthTerm().surrogate(*s, path, &exact);
  // Central differences of a smooth function with h = 1e-6 max(1, |x|): truncation O(h^2 f''') and
  // rounding eps |f| / h, about 1e-8 here; 1e-6 leaves a margin of 100.
  for (std::size_t i = 0; i < path.size(); ++i) {
    for (int a = 0; a < 3; ++a) CHECK(numeric[i][a] == doctest::Approx(exact[i][a]).epsilon(1e-6));
  }

  // The same gradient on one thread and on several: each waypoint's slot is its own task's.
  SurrogateOptions serial = options;
  serial.difference_threads = 1;
  SurrogateOptions parallel = options;
  parallel.difference_threads = 3;
  const LengthWithoutGradient term;
  CHECK(difference_gradient(term, *s, path, serial) ==
        difference_gradient(term, *s, path, parallel));
}

TEST_CASE("cost term: at a kink of the terrain the central difference is the mean of both slopes") {
  // A 3 x 3 grid of 10 m cells whose heights rise by 2 m per cell in x up to column 1, and by 6 m
  // per cell after it: the slope is 0.2 left of x = 10 and 0.6 right of it.
  Scenario scenario = small_scenario();
  scenario.terrain = std::make_shared<HeightField>(3, 3, 10.0, 0.0, 0.0,
                                                   std::vector<float>{0, 2, 8, 0, 2, 8, 0, 2, 8});
  const Waypoints path = {{0, 5, 50}, {10, 5, 50}, {20, 5, 50}};
  const HeightAboveGround term;
  const Waypoints g = difference_gradient(term, scenario, path, SurrogateOptions{});
  // d/dx of (z - ground) is minus the terrain's slope: -(0.2 + 0.6) / 2 at the kink.
  CHECK(g[1].x() == doctest::Approx(-0.4).epsilon(1e-6));
  CHECK(g[1].z() == doctest::Approx(1.0).epsilon(1e-9));
  CHECK(g[0] == Vec3::Zero());  // the endpoints are not part of the term
}

TEST_CASE("cost term: +inf makes a path infeasible at any weight, and the report says why") {
  const auto s = std::make_shared<const Scenario>(small_scenario());
  const Waypoints path = bent_path(*s, 20);  // climbs to z = 54
  for (const double weight : {1.0, 0.0}) {
    CAPTURE(weight);
    Objective o(s);
    o.add_term(std::make_shared<Ceiling>(52.0), weight);
    const Evaluation e = o.evaluate(path);
    CHECK_FALSE(e.feasible);
    CHECK(std::isinf(e.total));
    CHECK(std::isinf(o.total(path)));
    REQUIRE(e.infinite_terms.size() == 1);
    CHECK(e.infinite_terms[0].term == "ceiling");
    CHECK(e.infinite_terms[0].reason == "above the ceiling");
    CHECK(first_infeasibility(e) == "cost term 'ceiling': above the ceiling");
    const nlohmann::json j = evaluation_to_json(e);
    REQUIRE(j.at("infeasible").size() == 1);
    CHECK(j.at("infeasible")[0].at("reason") == "cost_term");
    CHECK(j.at("infeasible")[0].at("term") == "ceiling");
  }
  Objective high(s);
  high.add_term(std::make_shared<Ceiling>(80.0), 1.0);
  CHECK(high.evaluate(path).feasible);  // below this ceiling
}

TEST_CASE("cost term: a term defined for 12 waypoints refuses other scenarios and paths") {
  Scenario twelve = small_scenario();
  twelve.evaluation.samples = 12;
  Objective o(std::make_shared<const Scenario>(twelve));
  o.add_term(std::make_shared<TwelvePoints>(), 1.0);
  CHECK(o.evaluate(bent_path(twelve, 12)).feasible);
  const Evaluation wrong = o.evaluate(bent_path(twelve, 13));
  CHECK_FALSE(wrong.feasible);
  CHECK(contains(wrong.fault, "defined for paths of 12 waypoints, not 13"));

  Objective hundred(std::make_shared<const Scenario>(small_scenario()));
  hundred.add_term(std::make_shared<TwelvePoints>(), 1.0);  // it may be listed, evaluated...
  try {
    require_defined_waypoints(hundred);  // ... but not planned with (plan_path asks this)
    FAIL("a term for 12 waypoints was accepted for a scenario of 100");
  } catch (const InputError& e) {
    CHECK(e.field() == "evaluation.samples");
    CHECK(contains(e.problem(), "set it to 12"));
  }
  CHECK_NOTHROW(require_defined_waypoints(o));
}

TEST_CASE("cost term: the built-in terms bound their values over feasible paths") {
  const auto s = paper();
  const Objective o(s);
  const Waypoints straight = bent_path(*s, s->evaluation.samples);
  for (const auto& t : o.terms()) {
    CAPTURE(t.term->name());
    const auto bound = t.term->feasible_bound(*s);
    REQUIRE(bound.has_value());
    CHECK(t.term->value(*s, straight) <= *bound);
  }
  CHECK_FALSE(LengthWithoutGradient().feasible_bound(*s).has_value());
}

TEST_CASE("scenario: weights of plugin terms, plugins and heights above the terrain") {
  nlohmann::json doc = {
      {"bounds", {{"x", {0, 400}}, {"y", {0, 400}}, {"z", {0, 300}}}},
      {"start", {{"x", 50}, {"y", 60}, {"agl", 40}}},
      {"target", {{"x", 350}, {"y", 300}, {"z", 120}}},
      {"altitude", {{"min", 10}, {"max", 250}}},
      {"weights", {{"threat", 2}, {"plain_length", 3.5}}},
      {"plugins", {"libmine.so", "/abs/libother.so"}},
      {"terrain", {{"type", "synthetic"}, {"seed", 4}, {"max_height", 60}}},
      {"threats", nlohmann::json::array()},
  };
  const Scenario s = parse_scenario(doc, "/data/here");
  CHECK(s.start.z() == doctest::Approx(40 + s.ground(50, 60)).epsilon(1e-12));
  CHECK(s.ground(50, 60) > 0);  // the conversion did something
  CHECK(s.target.z() == 120);
  CHECK(s.weights.threat == 2);
  CHECK(s.term_weights.at("plain_length") == 3.5);
  REQUIRE(s.plugins.size() == 2);
  CHECK(s.plugins[0] == std::filesystem::path("/data/here/libmine.so"));
  CHECK(s.plugins[1] == std::filesystem::path("/abs/libother.so"));

  // The scenario's weight wins over the one the term is added with; an unknown one is refused
  // once the terms are in.
  auto shared = std::make_shared<const Scenario>(s);
  Objective o(shared);
  CHECK_THROWS_AS(require_known_weights(o), InputError);
  o.add_term(std::make_shared<LengthWithoutGradient>(), 1.0);
  CHECK(o.weight("plain_length") == 3.5);
  CHECK_NOTHROW(require_known_weights(o));

  // Exactly one of z and agl.
  doc["start"] = {{"x", 50}, {"y", 60}, {"agl", 40}, {"z", 3}};
  try {
    parse_scenario(doc, ".");
    FAIL("both z and agl were accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "start");
  }
  doc["start"] = {50, 60, 100};
  doc["weights"] = {{"mine", "heavy"}};
  try {
    parse_scenario(doc, ".");
    FAIL("a weight that is not a number was accepted");
  } catch (const InputError& e) {
    CHECK(e.field() == "weights.mine");
  }
}
