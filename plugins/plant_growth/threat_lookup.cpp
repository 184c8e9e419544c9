#include "plant_growth/threat_lookup.hpp"

#include <vector>

namespace sprout::plant_growth {
namespace {

// A radius squared is widened by this share: far more than the round-off of a squared distance
// and of the exact test's square root, so that a point beyond the square is beyond the radius.
constexpr double kSquarePad = 1e-8;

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

ThreatLookup::ThreatLookup(const ObstacleModel& model, double search_radius, double cell,
                           bool danger)
    : solid(model.scenario(), solid_radii(model), cell),
      sight(model.scenario().zones, widened(solid_radii(model), search_radius)) {
  if (danger) {
    this->danger.emplace(model.scenario(), danger_radii(model.scenario()), cell);
  }
  const auto& zones = model.scenario().zones;
  reach.reserve(zones.size());
  for (std::size_t o = 0; o < zones.size(); ++o) {
    const double r = model.radius(o), l = zones[o].radii.danger;
    reach.push_back({zones[o].center, r * r * (1 + kSquarePad), l * l * (1 + kSquarePad),
                     zones[o].shape == ThreatShape::cylinder});
  }
}

}  // namespace sprout::plant_growth
