#pragma once
// One RRT tree build (paper §IV-B's comparison planner): uniform samples in the box and altitude
// band with a goal bias, the nearest node extended by at most one step, an edge kept only when the
// obstacle model finds it clear, until a node reaches the target within one step or the sample
// limit runs out. Scoring and iterations are the seeder's job (rrt_seeder.cpp), not this file's.
#include <cstddef>
#include <optional>
#include <vector>

#include "sprout/base/rng.hpp"
#include "sprout/base/types.hpp"
#include "sprout/path/obstacle_model.hpp"
#include "sprout/scenario/scenario.hpp"
#include "sprout/scenario/scenario_scale.hpp"

namespace sprout::rrt {

// The paper's step for its map, 994 m from start to target (§IV-B).
inline constexpr double kPaperRrtStep = 25.0;

struct RrtParams {
  // Longest edge, m; 0: derived from the scenario, the paper's 25 m scaled by the start-target
  // distance (with_derived_step), so that a tree needs as many edges to cross any map.
  double step = 0;
  std::size_t max_samples = 5000;  // samples drawn before a build gives up (the paper's limit)
  double goal_bias = 0.05;         // chance that a sample is the target itself
};

struct RrtTree {
  Waypoints nodes;                  // nodes[0] is the start; with a path, the last is the target
  std::vector<std::size_t> parent;  // parent[i] < i for i > 0; parent[0] == 0
  std::size_t samples = 0;          // samples drawn (each counts, whether it grew a node or not)
  std::optional<Waypoints> path;    // start ... target along the tree, when it reached the target
};

// Deterministic given the scenario, the parameters and the generator's state. Every edge of the
// tree, the one to the target included, passed obstacles.segment_clear, so it is at most `step`
// long and clear node by node at the scenario's threat_step. Throws std::invalid_argument when
// step is negative or not finite, max_samples is 0, or goal_bias is outside [0, 1].
RrtTree build_tree(const Scenario& scenario, const ObstacleModel& obstacles,
                   const RrtParams& params, Rng& rng);

// params with step filled in when it is 0: 25 m * D / 993.7 m, D the start-target distance
// (sprout/scenario/scenario_scale.hpp); exactly 25 m on the paper's map.
RrtParams with_derived_step(RrtParams params, const Scenario& scenario);

}  // namespace sprout::rrt
