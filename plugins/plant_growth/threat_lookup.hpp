#pragma once
// What the growth asks about the threats around a bud, answered from structures built once per
// seeding and shared by all its runs (both legs of a run through a light patch too): which zones
// may hold a cube (the run's solid radius, and the danger radius L), and which may shadow a cube's
// line of sight to the target. Every answer is a superset, in threat order where order decides,
// and the callers keep their exact tests: the growth is the plain loop's, node for node.
#include <optional>
#include <vector>

#include "plant_growth/zone_grid.hpp"
#include "sprout/path/obstacle_model.hpp"
#include "sprout/scenario/threat_index.hpp"

namespace sprout::plant_growth {

struct ThreatLookup {
  // search_radius: the light field's d, how far a cube lies from its bud. cell: the grids' cell
  // side (the cubes' bond: a cell's list is then little longer than the zones that can hold its
  // points). danger: whether the danger grid is needed (the danger shadow, or the avoidance cone,
  // which asks l <= L).
  ThreatLookup(const ObstacleModel& model, double search_radius, double cell, bool danger);

  // Per cell, the zones whose solid radius (ObstacleModel::radius) may reach it.
  ZoneGrid solid;
  // Per cell, the zones whose danger radius L (eq. 19) may reach it; when asked for.
  std::optional<ZoneGrid> danger;
  // A zone's centre and its radii squared, widened for round-off, side by side for the cube loops:
  // a point whose squared distance exceeds the square is outside that radius for the exact test
  // too, which then need not take its square root.
  struct Reach {
    Vec3 centre;
    double solid2, danger2;
    bool horizontal;  // a cylinder: the distance is horizontal
    bool beyond(const Vec3& p, double limit2) const {
      const double dx = p.x() - centre.x(), dy = p.y() - centre.y();
      const double dz = horizontal ? 0.0 : p.z() - centre.z();
      return dx * dx + dy * dy + dz * dz > limit2;
    }
  };
  std::vector<Reach> reach;
  // Boxes reaching radius(o) + search_radius from each centre: a zone whose box the line from a
  // bud to the target misses shadows no cube's line of sight (the line moves by at most d).
  ThreatIndex sight;
};

}  // namespace sprout::plant_growth
