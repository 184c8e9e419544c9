#pragma once
// The RRT seeder: the paper's comparison planner (§IV-B, step 25 m, 5000 samples). Each
// iteration builds one tree from scratch (rrt_tree.hpp) and scores its path smoothed into a small
// B-spline, as a sampling planner's path usually is before it is flown or refined, or, with
// smoothing off, the raw path resampled to N waypoints: the paper's comparison, which shows
// RRT's zigzags (and whose candidates need up to N control points, so refining them is slow).
#include "rrt/rrt_tree.hpp"
#include "sprout/pipeline/option_table.hpp"
#include "sprout/pipeline/seeder.hpp"
#include "sprout/pipeline/seeder_registry.hpp"

namespace sprout::rrt {

struct RrtSeederParams {
  RrtParams tree;
  bool smoothing = true;  // off: the raw path, as the paper's comparison
};

class RrtSeeder final : public Seeder {
 public:
  explicit RrtSeeder(RrtSeederParams params = {});
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override;

 private:
  RrtSeederParams params_;
};

// The options of "rrt" (step, max_samples, goal_bias, smoothing), on RrtSeederParams.
OptionTable<RrtSeederParams> rrt_options();
// The registry entry "rrt".
SeederInfo rrt_info();

}  // namespace sprout::rrt
