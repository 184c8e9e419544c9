#pragma once
// The light around a bud (paper §III-A step 2, eqs. 13-15): the ball of radius d around the bud
// is cut into cubes of side `bond`; each cube is lit by the target (the light source), dark where
// a node could not stand, and dimmed where a threat shadows it from the target.
//
// [decision] Eq. 14 as printed divides by |x - b|^2, the squared distance from the bud, which
// would make the light the same in every direction around the bud and the bud blind to the
// target. The paper's text and Fig. 2 make the target the light source, so the light of a point
// x seen from bud b is
//     L(x) = K_L |T - b|^2 / |T - x|^2,
// with K_L = 1 (it cancels in eq. 16 and in every comparison). The numerator only normalises:
// the cube nearest the target is the brightest, whatever the bud's distance.
//
// One sample per cube: Lsum (eq. 15) of a cube is the light of its centre.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "plant_growth/obstacle_model.hpp"
#include "sprout/rng.hpp"
#include "sprout/types.hpp"

namespace sprout::plant_growth {

class LightField {
 public:
  // The brightest cubes kept per bud: the growth direction's cube and the fallbacks tried when its
  // growth is blocked.
  static constexpr std::size_t kBrightest = 6;

  // Precomputes the cube offsets of eq. 13 once: centres (i+0.5, j+0.5, k+0.5) * bond for i, j, k
  // in [-n, n-1], n = floor(d / bond + 0.5), kept when within d of the bud.
  // danger_shadow: cubes inside a threat's danger zone (l < L, eq. 7) are dimmed by the shadow
  // factor as well, so that growth prefers to stay out of the zones that Z3 prices.
  LightField(const ObstacleModel& model, double search_radius, double bond, double shadow_factor,
             bool danger_shadow = false);

  // Computes the light of every cube around `bud` (eqs. 14-15). No allocation.
  void illuminate(const Vec3& bud);

  std::size_t size() const { return offsets_.size(); }
  Vec3 centre(std::size_t cube) const { return bud_ + offsets_[cube]; }
  double light(std::size_t cube) const { return light_[cube]; }
  // Sum of Lsum over the cubes (the denominator of eq. 16).
  double total() const { return total_; }
  // The lit cubes, brightest first (ties: lower index first), at most kBrightest of them.
  std::size_t lit_count() const { return brightest_count_; }
  std::size_t brightest(std::size_t rank) const { return brightest_[rank]; }
  // A lit cube drawn with probability Lsum / sum Lsum (eq. 16); nullopt when every cube is dark.
  std::optional<std::size_t> draw(Rng& rng) const;
  // The rank (0 = brightest) of one of the `pool` brightest cubes, drawn with probability
  // proportional to its light (eq. 16 over the brightest few); 0 when pool <= 1.
  std::size_t draw_among_brightest(std::size_t pool, Rng& rng) const;

  // The light at a bud's own position, by which buds are ranked (step 3: "select several buds
  // with the largest light intensity"). [decision] With eq. 14's normalisation every bud would
  // see light 1 at its own position; the ranking uses the run's fixed normalisation instead,
  // |T - S|^2 / |T - b|^2 (S the start), dimmed by the shadow factor when a threat shadows b.
  double bud_light(const Vec3& bud) const;

  // Cube lights computed since construction (GrowthOutcome::light_evaluations).
  std::size_t evaluations() const { return evaluations_; }

 private:
  // Cubes sharing (i, j) share the terrain height under them: offsets_ is ordered column by
  // column, so the height is read once per column, and only when a cube is low enough to need it.
  struct Column {
    double dx, dy;
    std::uint32_t begin, end;
  };
  void keep_brightest(std::uint32_t cube, double light);

  const ObstacleModel* model_;
  double radius_;
  double shadow_factor_;
  double start_norm_;  // |T - S|^2, bud_light's normalisation
  std::vector<Vec3> offsets_;
  std::vector<Column> columns_;

  // The field of the last illuminated bud.
  Vec3 bud_ = Vec3::Zero();
  std::vector<double> light_;
  double total_ = 0;
  std::array<std::uint32_t, kBrightest> brightest_{};
  std::array<double, kBrightest> brightest_light_{};
  std::size_t brightest_count_ = 0;
  std::size_t evaluations_ = 0;
  // Zones that may contain or shadow some cube of the current bud (a bounding test per bud).
  std::vector<std::size_t> near_zones_, shadow_zones_, danger_zones_;
  bool danger_shadow_ = false;
};

}  // namespace sprout::plant_growth
