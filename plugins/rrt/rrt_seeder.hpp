#pragma once
// The RRT seeder: the paper's comparison planner (§IV-B, step 25 m, 5000 samples). Each
// iteration builds one tree from scratch (rrt_tree.hpp) and scores its raw path, resampled to N
// waypoints but deliberately not smoothed: the comparison is meant to show RRT's zigzags.
#include "rrt/rrt_tree.hpp"
#include "sprout/seeder.hpp"
#include "sprout/seeder_registry.hpp"

namespace sprout::rrt {

class RrtSeeder final : public Seeder {
 public:
  explicit RrtSeeder(RrtParams params);
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override;

 private:
  RrtParams params_;
};

// The registry entry "rrt" with options step, max_samples and goal_bias.
SeederInfo rrt_info();

}  // namespace sprout::rrt
