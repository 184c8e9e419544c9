#include "sprout/scenario/scenario_scale.hpp"

#include <algorithm>
#include <limits>

namespace sprout {

ScenarioScale scale_of(const Scenario& s) {
  ScenarioScale out;
  out.distance = (s.target - s.start).norm();
  const double box = s.bounds.max.z() - s.bounds.min.z();
  if (s.altitude.reference == AltitudeReference::absolute) {
    out.band =
        std::min(s.altitude.max, s.bounds.max.z()) - std::max(s.altitude.min, s.bounds.min.z());
  } else {
    out.band = std::min(s.altitude.max - s.altitude.min, box);
  }
  out.smallest_hard_radius = std::numeric_limits<double>::infinity();
  for (const ThreatZone& z : s.zones) {
    out.smallest_hard_radius = std::min(out.smallest_hard_radius, z.radii.hard);
  }
  return out;
}

double paper_distance() {
  // Computed as scale_of computes a distance, so that the paper's endpoints give exactly 1.
  const Scenario paper;
  return (paper.target - paper.start).norm();
}

double scaled_from_paper(double paper_length, const ScenarioScale& scale) {
  return paper_length * (scale.distance / paper_distance());
}

}  // namespace sprout
