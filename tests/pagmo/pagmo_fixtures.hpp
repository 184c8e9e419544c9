#pragma once
// Problems and decision vectors shared by the pagmo adapter's suites.
#include <pagmo/types.hpp>

#include <memory>
#include <vector>

#include "scenario_fixtures.hpp"
#include "seed_fixtures.hpp"
#include "sprout/base/rng.hpp"
#include "sprout/pagmo/path_problem.hpp"

namespace sprout::test {

// Feasible decision vectors on `paper`: sprout PSO's candidates (a small swarm, fixed seed),
// which it scores from their control points, so the B-spline of each is its feasible path.
// (MSPGPP's candidates carry least-squares control points of their grown paths, whose spline may
// cut a corner into a threat: mspgpp_algorithm.hpp.)
inline std::vector<pagmo::vector_double> feasible_vectors(const pagmo_adapter::PathProblem& udp) {
  static const std::vector<Candidate> candidates = [] {
    const SeederRegistry seeders = builtin_seeder_registry();
    OptionValues o = seeders.default_options("pso");
    o.assign("swarm=40");
    return seeders.create("pso", o)
        ->seed(paper_problem(), SeedRequest{1, Budget{10, 0, 0}, 5})
        .candidates;
  }();
  std::vector<pagmo::vector_double> xs;
  for (const auto& c : candidates) xs.push_back(udp.to_x(c.control_points));
  return xs;
}

// Control points on the straight start-target line: it runs through threat 3 of `paper`.
inline pagmo::vector_double straight_vector(const pagmo_adapter::PathProblem& udp) {
  const Scenario& s = udp.model().problem().scenario();
  const std::size_t m = udp.model().problem().spline.control_points;
  Waypoints c;
  for (std::size_t i = 0; i < m; ++i) {
    c.push_back(s.start + (s.target - s.start) * (static_cast<double>(i) / (m - 1.0)));
  }
  return udp.to_x(c);
}

// Uniform draws over the problem's bounds (deterministic).
inline std::vector<pagmo::vector_double> uniform_vectors(const pagmo_adapter::PathProblem& udp,
                                                         std::size_t count, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<pagmo::vector_double> xs(count);
  for (auto& x : xs) {
    for (std::size_t i = 0; i < udp.model().dimension(); ++i) {
      x.push_back(rng.uniform(udp.model().lower()[i], udp.model().upper()[i]));
    }
  }
  return xs;
}

}  // namespace sprout::test
