#pragma once
// The Grey Wolf Optimizer seeder (Mirjalili, Mirjalili & Lewis 2014), the paper's GWO baseline
// (§IV-B: a pack of 20 wolves, a maximum search step of 30, 50 iterations), searching the interior
// B-spline control points for the least exact Z.
#include <cstddef>
#include <functional>
#include <vector>

#include "sprout/pipeline/option_table.hpp"
#include "sprout/pipeline/seeder.hpp"
#include "sprout/pipeline/seeder_registry.hpp"
#include "wolf_pack.hpp"

namespace sprout::gwo {

struct GwoParams {
  std::size_t pack_size = 20;  // wolves (paper §IV-B: 20)
  // The paper's "maximum search step size of 30", read as a limit on how far a wolf moves in one
  // iteration: each control-point coordinate by at most 30 m (0: unlimited). GWO itself has no
  // step size; its moves are set by a and the leaders, and early ones can span the map, so a
  // limit in the map's metres is the natural reading.
  double max_step = 30;
};

class GwoSeeder final : public Seeder {
 public:
  // Sees the pack at the start of every iteration (1-based), before it is scored: for tests.
  using Observer = std::function<void(std::size_t iteration, const std::vector<Position>& pack)>;

  explicit GwoSeeder(GwoParams params, Observer observer = {});
  SeedResult seed(const Problem& problem, const SeedRequest& request) const override;

 private:
  GwoParams params_;
  Observer observer_;
};

// The options of "gwo", on GwoParams (its defaults are theirs).
OptionTable<GwoParams> gwo_options();
// The registry entry "gwo".
SeederInfo gwo_info();

}  // namespace sprout::gwo
