// Analytic gradients against central finite differences (relative error <= 1e-5): every cost
// term's surrogate (by the cost-term battery's verdict and tolerance, term_verdicts.hpp), the
// feasibility penalty, the constraints, and the chain rule through the B-spline to the flat
// control-point vector.
#include <doctest/doctest.h>

#include <set>

#include "path_fixtures.hpp"
#include "scenario_fixtures.hpp"
#include "sprout/objective/feasibility_penalty.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/objective/gradient_check.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/objective/standard_terms.hpp"
#include "term_verdicts.hpp"

using namespace sprout;

namespace {

constexpr double kTolerance = 1e-5;
constexpr double kStep = 1e-7;

std::vector<double> interior(const Waypoints& path) {
  std::vector<double> x;
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    for (int a = 0; a < 3; ++a) x.push_back(path[i][a]);
  }
  return x;
}

Waypoints with_interior(Waypoints path, const double* x) {
  for (std::size_t i = 1; i + 1 < path.size(); ++i) {
    path[i] = Vec3(x[3 * (i - 1)], x[3 * (i - 1) + 1], x[3 * (i - 1) + 2]);
  }
  return path;
}

// A path into trouble: 10 m from threat 3's centre, 5 m under the highest terrain node, and
// down to z = 80 m, below h_min (a polyline through those points, resampled to N waypoints).
Waypoints troubled_path(const Scenario& s) {
  const HeightField& t = *s.terrain;
  Vec3 peak(0, 0, -1);
  for (std::size_t r = 0; r < t.rows(); ++r) {
    for (std::size_t c = 0; c < t.cols(); ++c) {
      if (t.at(r, c) > peak.z()) {
        peak = Vec3(t.origin_x() + c * t.cell_size(), t.origin_y() + r * t.cell_size(), t.at(r, c));
      }
    }
  }
  const Waypoints corners = {
      s.start, {300, 290, 300}, peak - Vec3(0, 0, 5), {700, 650, 80}, s.target};
  return resample_by_arc_length(corners, s.evaluation.samples);
}

}  // namespace

TEST_CASE("gradient: each standard term's surrogate matches finite differences") {
  const auto s = test::paper();
  for (unsigned seed : {1u, 2u, 3u}) {
    const Waypoints path = test::paper_route(*s, 15.0, seed);
    SurrogateOptions options;
    const LengthTerm length;
    const AltitudeTerm altitude(options);
    const ThreatTerm threat(options);
    const ManeuverTerm maneuver(options);
    for (const CostTerm* term :
         std::vector<const CostTerm*>{&length, &altitude, &threat, &maneuver}) {
      CAPTURE(term->name());
      CAPTURE(seed);
      CHECK(test::term_gradient_verdict(*term, *s, path) == "");
    }
  }
}

TEST_CASE("gradient: the threat surrogate is checked on cylinders too") {
  nlohmann::json threats = nlohmann::json::array({{{"shape", "cylinder"},
                                                   {"center", {0, 0}},
                                                   {"radius", 1},
                                                   {"hard_radius", 1},
                                                   {"danger_radius", 10}}});
  const Scenario s = test::small_scenario(threats);
  const Waypoints path = {{-20, 3, 50}, {-6, 4.5, 52}, {3, 6, 47}, {11, 2, 49}, {20, 3, 50}};
  CHECK(check_term_gradient(ThreatTerm(), s, path, kStep).relative_error <= kTolerance);
}

TEST_CASE("gradient: the feasibility penalty matches finite differences") {
  // Bilinear terrain has kinks on its cell edges, where no derivative exists; a finite
  // difference that straddles one disagrees with any gradient. Coarse 40 m cells make that rare
  // enough for a fixed path (a straddle shows as one outlier component in the report).
  nlohmann::json doc = scenario_to_json(*test::paper());
  doc["terrain"]["cell_size"] = 40;
  const auto s = std::make_shared<const Scenario>(parse_scenario(doc, "."));
  const Waypoints path = troubled_path(*s);
  REQUIRE(feasibility_penalty(*s, path, nullptr) > 0);
  std::set<ViolationKind> kinds;
  for (const auto& v : assess_safety(*s, path).violations) kinds.insert(v.kind);
  CHECK(kinds.count(ViolationKind::threat_collision) == 1);
  CHECK(kinds.count(ViolationKind::terrain_collision) == 1);
  CHECK(kinds.count(ViolationKind::altitude_band) == 1);
  auto f = [&](const double* x, double* grad) {
    const Waypoints p = with_interior(path, x);
    if (!grad) return feasibility_penalty(*s, p, nullptr);
    Waypoints g(p.size(), Vec3::Zero());
    const double v = feasibility_penalty(*s, p, &g);
    const auto flat = interior(g);
    std::copy(flat.begin(), flat.end(), grad);
    return v;
  };
  const GradientCheck r = check_gradient(f, interior(path), kStep);
  CAPTURE(r.worst_index);
  CHECK(r.relative_error <= kTolerance);
}

TEST_CASE("gradient: the flat objective's chain rule through the B-spline") {
  const auto s = test::paper();
  auto objective = std::make_shared<const Objective>(s);
  const FlatObjective flat(objective, 7, 3);
  for (bool troubled : {false, true}) {
    CAPTURE(troubled);
    Waypoints controls = test::paper_route_controls(*s, 10.0, 4);
    if (troubled) controls[3] = Vec3(420, 300, 120);
    const std::vector<double> x = flat.to_vector(controls);
    const GradientCheck r =
        check_gradient([&](const double* v, double* g) { return flat(v, g); }, x, kStep);
    CHECK(r.relative_error <= kTolerance);
  }
}

TEST_CASE("gradient: every constraint's Jacobian block matches finite differences") {
  const auto s = test::paper();
  ConstraintOptions options;
  options.maneuver_limits = true;
  const Waypoints path = test::paper_route(*s, 10.0, 5);
  const PathConstraints constraints(*s, path.size(), options);
  std::vector<double> values(constraints.size()), jac(constraints.jacobian_size());
  constraints.evaluate(path, values.data(), jac.data());
  std::size_t checked = 0;
  for (std::size_t c = 0; c < constraints.size(); c += 7) {  // a spread sample of all kinds
    const ConstraintInfo& k = constraints.info()[c];
    CAPTURE(to_string(k.kind));
    CAPTURE(k.index);
    std::vector<double> x;
    for (std::size_t q = 0; q < k.waypoint_count; ++q) {
      for (int a = 0; a < 3; ++a) x.push_back(path[k.first_waypoint + q][a]);
    }
    auto f = [&](const double* v, double* grad) {
      Waypoints p = path;
      for (std::size_t q = 0; q < k.waypoint_count; ++q) {
        p[k.first_waypoint + q] = Vec3(v[3 * q], v[3 * q + 1], v[3 * q + 2]);
      }
      std::vector<double> vals(constraints.size()), j(constraints.jacobian_size());
      constraints.evaluate(p, vals.data(), grad ? j.data() : nullptr);
      if (grad) {
        std::copy_n(j.begin() + static_cast<long>(constraints.jacobian_offset(c)), x.size(), grad);
      }
      return vals[c];
    };
    const GradientCheck r = check_gradient(f, x, kStep, 1e-6);
    CHECK(r.relative_error <= kTolerance);
    ++checked;
  }
  CHECK(checked > 50);
}

TEST_CASE("gradient: constraint Jacobian in the flat vector (dense chain rule)") {
  const auto s = test::paper();
  auto objective = std::make_shared<const Objective>(s);
  const FlatObjective flat(objective, 8, 3);
  ConstraintOptions options;
  options.maneuver_limits = true;
  const PathConstraints constraints(*s, s->evaluation.samples, options);
  Waypoints controls = test::paper_route_controls(*s, 5.0, 6);  // 7 points; add an 8th
  controls.insert(controls.begin() + 3, Vec3(400, 500, 270));
  const std::vector<double> x = flat.to_vector(controls);
  const std::size_t n = flat.dimension(), m = constraints.size();
  std::vector<double> values(m), jac(m * n);
  flat.constraints(constraints, x.data(), values.data(), jac.data());
  for (std::size_t c = 0; c < m; c += 37) {
    CAPTURE(c);
    auto f = [&](const double* v, double* grad) {
      std::vector<double> vals(m), j(m * n);
      flat.constraints(constraints, v, vals.data(), grad ? j.data() : nullptr);
      if (grad) std::copy_n(j.begin() + static_cast<long>(c * n), n, grad);
      return vals[c];
    };
    CHECK(check_gradient(f, x, kStep, 1e-6).relative_error <= kTolerance);
  }
}

TEST_CASE("gradient: terrain-referenced altitude penalty and constraints follow the terrain") {
  nlohmann::json doc = scenario_to_json(*test::paper());
  doc["altitude"]["reference"] = "terrain";
  // A band whose floor the endpoints just clear, so that the route dips below it over the hills.
  const Scenario paper = *test::paper();
  auto above_ground = [&](const Vec3& p) { return p.z() - paper.ground(p.x(), p.y()); };
  doc["altitude"]["min"] = std::min(above_ground(paper.start), above_ground(paper.target)) - 1.0;
  const Scenario s = parse_scenario(doc, ".");
  const Waypoints path = test::paper_route(s, 10.0, 7);
  auto f = [&](const double* x, double* grad) {
    const Waypoints p = with_interior(path, x);
    if (!grad) return feasibility_penalty(s, p, nullptr);
    Waypoints g(p.size(), Vec3::Zero());
    const double v = feasibility_penalty(s, p, &g);
    const auto flat = interior(g);
    std::copy(flat.begin(), flat.end(), grad);
    return v;
  };
  REQUIRE(feasibility_penalty(s, path, nullptr) > 0);
  CHECK(check_gradient(f, interior(path), kStep).relative_error <= kTolerance);
}
