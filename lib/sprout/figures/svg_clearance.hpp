#pragma once
// Where a path crosses a threat's disk in the top view without entering the threat: it flies
// under or over the zone. Seen from above such a path looks as if it went through the threat,
// so the top view draws those stretches lighter and says how the path clears (cost-model §2: a
// cylinder's zone ends at z_min and z_max, a sphere's section is a chord).
#include <cstddef>
#include <string>
#include <vector>

#include "sprout/figures/svg_section.hpp"
#include "sprout/figures/svg_style.hpp"

namespace sprout::svg {

struct ClearStretch {
  enum class Side { under, over };
  Side side = Side::under;
  std::size_t zone = 0;             // index into the zones given
  std::size_t first = 0, last = 0;  // stations [first, last], at least two
  double gap = 0;                   // least vertical gap between the path and the zone, m
};

// The crossings of the zones' danger disks (seen from above) by the stations of one path that
// stay under, or over, the danger zone all along: one stretch per such crossing. A crossing that
// enters the zone anywhere is not one (the profile shows it). The gap is measured straight up
// (under) or down (over) to the zone's surface.
std::vector<ClearStretch> clear_stretches(const std::vector<ThreatZone>& zones,
                                          const std::vector<Station>& along);

// True when the path has some such stretch (a figure's legend then explains the lighter line).
bool clears_some_disk(const std::vector<ThreatZone>& zones, const Waypoints& path);

// The legend line for those stretches.
LegendEntry clear_stretch_legend();

// "passes 120 m under" / "passes 35.5 m over".
std::string clearance_label(const ClearStretch& stretch);

}  // namespace sprout::svg
