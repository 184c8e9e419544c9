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
#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "plant_growth/cube_lattice.hpp"
#include "plant_growth/threat_lookup.hpp"
#include "sprout/base/rng.hpp"
#include "sprout/base/types.hpp"
#include "sprout/path/obstacle_model.hpp"

namespace sprout::plant_growth {

class LightField {
 public:
  // The brightest cubes kept per bud: the growth direction's cube and the fallbacks tried when its
  // growth is blocked.
  static constexpr std::size_t kBrightest = 6;

  // The cubes are the lattice's (eq. 13), which must outlive the field.
  // danger_shadow: cubes inside a threat's danger zone (l < L, eq. 7) are dimmed as well, by
  // shadow_factor^depth with depth = (L - l) / (L - R_hard) (at most 1), so that growth prefers to
  // stay out of the zones that Z3 prices and still passes through them where it must.
  // The threats are looked up in `lookup` (built for this model and the lattice's search radius,
  // with its danger grid when danger_shadow), which must outlive the field; the first form builds
  // its own.
  LightField(const ObstacleModel& model, const CubeLattice& lattice, double shadow_factor,
             bool danger_shadow = false);
  LightField(const ObstacleModel& model, const CubeLattice& lattice, const ThreatLookup& lookup,
             double shadow_factor, bool danger_shadow = false);

  // Lights the cubes around `bud` (eqs. 14-15) as far as the brightest need: a cube's light is
  // at most its unshadowed light K_L |T - b|^2 / |T - x|^2, so a cube whose bound is below the
  // kBrightest-th light found so far is skipped without its shadows or terrain being computed.
  // The cubes are visited in a precomputed order that leads toward the target, so that the
  // bright ones come first. The brightest are exactly those of the complete field. No
  // allocation.
  void illuminate(const Vec3& bud);
  // Lights every cube (light() and total() need it; draw() calls it). No allocation.
  void complete();

  std::size_t size() const { return lattice_->size(); }
  Vec3 centre(std::size_t cube) const { return bud_ + lattice_->offset(cube); }
  double light(std::size_t cube) const { return light_[cube]; }  // after complete()
  // Sum of Lsum over the cubes (the denominator of eq. 16), after complete().
  double total() const { return total_; }
  // The lit cubes, brightest first (ties: lower index first), at most kBrightest of them.
  std::size_t lit_count() const { return brightest_count_; }
  std::size_t brightest(std::size_t rank) const { return brightest_[rank]; }
  // A lit cube drawn with probability Lsum / sum Lsum (eq. 16); nullopt when every cube is dark.
  std::optional<std::size_t> draw(Rng& rng);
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
  LightField(const ObstacleModel& model, const CubeLattice& lattice,
             std::shared_ptr<const ThreatLookup> own, double shadow_factor, bool danger_shadow);
  // The shadow pass of illuminate (light_shadows.cpp): shadow_zones_, all_shadowed_ and
  // last_shadower_ for `bud`.
  void cast_shadows(const Vec3& bud);
  bool sort_shadow(std::size_t zone);
  // A cube's light (eqs. 14-15) in two steps: before the threats' shadows (the box, the band, the
  // solid zones and the danger shadow), then the shadow and the terrain. Each returns 0 when the
  // cube is dark or its light falls below `floor`.
  double cube_light(std::size_t cube, double bound, double floor);
  double light_before_shadow(const Vec3& centre, double bound, double floor) const;
  double light_after_shadow(std::size_t cube, const Vec3& centre, double light, double floor,
                            bool shadowed);
  // Whether a zone of shadow_zones_ blocks the line from `centre` to the target.
  bool shadowed(const Vec3& centre) const;
  double ground_under(std::size_t cube, const Vec3& centre);
  double bound(std::size_t cube) const;
  void keep_brightest(std::uint32_t cube, double light);

  const ObstacleModel* model_;
  const CubeLattice* lattice_;
  double radius_;
  double shadow_factor_;
  double start_norm_;  // |T - S|^2, bud_light's normalisation

  // The field of the last illuminated bud.
  Vec3 bud_ = Vec3::Zero();
  double reach2_ = 0;         // |T - b|^2, eq. 14's numerator
  double terrain_floor_ = 0;  // cubes at or above this cannot touch the terrain
  std::vector<double> light_;
  // The terrain under each column, read once per bud: valid where column_stamp_ == stamp_.
  std::vector<double> column_ground_;
  std::vector<std::uint32_t> column_stamp_;
  std::uint32_t stamp_ = 0;
  // The zones the current bud's shadow pass has sorted: those where zone_stamp_ == stamp_.
  std::vector<std::uint32_t> zone_stamp_;
  bool complete_ = false;
  double total_ = 0;
  std::array<std::uint32_t, kBrightest> brightest_{};
  std::array<double, kBrightest> brightest_light_{};
  std::size_t brightest_count_ = 0;
  std::size_t evaluations_ = 0;
  std::shared_ptr<const ThreatLookup> own_lookup_;  // the first constructor's
  const ThreatLookup* lookup_;
  // Zones that may shadow some cube of the current bud (a bounding test per bud), in any order:
  // one shadow dims once, whichever casts it. Empty when one zone shadows every cube
  // (all_shadowed_).
  std::vector<std::size_t> shadow_zones_;
  bool all_shadowed_ = false;
  // No zone's reach meets the current bud's cubes (ZoneGrid::empty_in): their lists are empty.
  bool no_solid_ = false, no_danger_ = false;
  // A partly shadowed bud's shadowed cubes, lit after the others (illuminate): reserved for every
  // cube.
  struct Deferred {
    std::uint32_t cube;
    double light;        // before the shadow: light_before_shadow's, or the bound
    bool zones_pending;  // the bound: the shadow was tested before the zones
  };
  std::vector<Deferred> deferred_;
  std::size_t last_shadower_ = std::numeric_limits<std::size_t>::max();  // none yet
  bool danger_shadow_ = false;
  // Below ZoneGrid::kMinGridded threats the grids hold every zone in every cell: then the
  // zones that can hold some cube are picked per bud instead, as the plain loop did.
  bool per_bud_ = false;
  std::vector<std::uint32_t> near_zones_, danger_zones_;
};

}  // namespace sprout::plant_growth
