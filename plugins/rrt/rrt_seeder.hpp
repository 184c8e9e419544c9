#pragma once
// The RRT seeder: the paper's comparison planner (§IV-B, step 25 m, 5000 samples). Each
// iteration builds one tree from scratch (rrt_tree.hpp) and scores its path smoothed into a small
// B-spline, as a sampling planner's path usually is before it is flown or refined, or, with
// smoothing off, the raw path resampled to N waypoints: the paper's comparison, which shows
// RRT's zigzags (and whose candidates need up to N control points, so refining them is slow).
#include "rrt/rrt_tree.hpp"
#include "sprout/pipeline/seeder.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout::rrt {

class RrtSeeder final : public Seeder {
 public:
  explicit RrtSeeder(RrtParams params, bool smoothing = true);
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override;

 private:
  RrtParams params_;
  bool smoothing_;
};

// The registry entry "rrt" with options step, max_samples, goal_bias and smoothing.
SeederInfo rrt_info();

}  // namespace sprout::rrt
