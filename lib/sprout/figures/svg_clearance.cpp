#include "sprout/figures/svg_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "sprout/figures/svg_axes.hpp"

namespace sprout::svg {
namespace {

// Where a station is relative to a zone: outside its disk, inside the zone, or under or over it
// with the vertical gap.
enum class Place { outside, inside, under, over };
struct Relation {
  Place place = Place::outside;
  double gap = 0;
};

Relation relation(const ThreatZone& z, const Station& st) {
  double lo = 0, hi = 0;
  const double d = std::hypot(st.x - z.center.x(), st.y - z.center.y());
  if (!zone_section(z, z.radii.danger, d, lo, hi)) return {};
  if (st.z < lo) return {Place::under, lo - st.z};
  if (st.z > hi) return {Place::over, st.z - hi};
  return {Place::inside, 0};
}

}  // namespace

std::vector<ClearStretch> clear_stretches(const std::vector<ThreatZone>& zones,
                                          const std::vector<Station>& along) {
  std::vector<ClearStretch> out;
  for (std::size_t k = 0; k < zones.size(); ++k) {
    // One crossing of the disk at a time: it is marked when it stays on one side all along; a
    // crossing that enters the zone anywhere is the profile's to show.
    std::optional<ClearStretch> open;
    bool mixed = false;
    auto flush = [&] {
      if (open && !mixed && open->last > open->first) out.push_back(*open);
      open.reset();
      mixed = false;
    };
    for (std::size_t i = 0; i < along.size(); ++i) {
      const Relation r = relation(zones[k], along[i]);
      if (r.place == Place::outside) {
        flush();
        continue;
      }
      const auto side =
          r.place == Place::over ? ClearStretch::Side::over : ClearStretch::Side::under;
      if (!open) open = ClearStretch{side, k, i, i, r.gap};
      mixed = mixed || r.place == Place::inside || side != open->side;
      open->last = i;
      open->gap = std::min(open->gap, r.gap);
    }
    flush();
  }
  return out;
}

bool clears_some_disk(const std::vector<ThreatZone>& zones, const Waypoints& path) {
  if (path.empty()) return false;
  const double step = std::max(1.0, distances(path).back() / 800);
  return !clear_stretches(zones, stations(path, step)).empty();
}

LegendEntry clear_stretch_legend() {
  // Grey for any path's colour: the veil lightens each path alike.
  return {LegendEntry::Symbol::line, "#b0b0b0", "under/over a threat", true, 1.0};
}

std::string clearance_label(const ClearStretch& c) {
  return "passes " + tick_label(c.gap) + " m " +
         (c.side == ClearStretch::Side::under ? "under" : "over");
}

}  // namespace sprout::svg
