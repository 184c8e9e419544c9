#include "plant_growth/threat_lookup.hpp"

#include <vector>

namespace sprout::plant_growth {
namespace {

// A cell half the search radius across: a bud's cubes span four cells a side, and a cell's list
// is not much longer than the zones that can hold its points.
constexpr double kCellsPerRadius = 2;

std::vector<double> solid_radii(const ObstacleModel& model) {
  std::vector<double> r(model.scenario().zones.size());
  for (std::size_t o = 0; o < r.size(); ++o) r[o] = model.radius(o);
  return r;
}

std::vector<double> danger_radii(const Scenario& s) {
  std::vector<double> r;
  r.reserve(s.zones.size());
  for (const ThreatZone& zone : s.zones) r.push_back(zone.radii.danger);
  return r;
}

std::vector<double> widened(std::vector<double> r, double by) {
  for (double& v : r) v += by;
  return r;
}

}  // namespace

ThreatLookup::ThreatLookup(const ObstacleModel& model, double search_radius, bool danger)
    : solid(model.scenario(), solid_radii(model), search_radius / kCellsPerRadius),
      sight(model.scenario().zones, widened(solid_radii(model), search_radius)) {
  if (danger) {
    this->danger.emplace(model.scenario(), danger_radii(model.scenario()),
                         search_radius / kCellsPerRadius);
  }
}

}  // namespace sprout::plant_growth
