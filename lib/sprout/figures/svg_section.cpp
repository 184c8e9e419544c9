#include "sprout/figures/svg_section.hpp"

#include <algorithm>
#include <cmath>

namespace sprout::svg {

std::vector<double> distances(const Waypoints& path) {
  std::vector<double> s(path.size(), 0.0);
  for (std::size_t i = 1; i < path.size(); ++i) {
    s[i] = s[i - 1] + std::hypot(path[i].x() - path[i - 1].x(), path[i].y() - path[i - 1].y());
  }
  return s;
}

std::vector<Station> stations(const Waypoints& path, double step) {
  std::vector<Station> out;
  if (path.empty()) return out;
  const std::vector<double> s = distances(path);
  out.push_back({0, path[0].x(), path[0].y(), path[0].z()});
  for (std::size_t i = 1; i < path.size(); ++i) {
    const double length = s[i] - s[i - 1];
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / step)));
    for (int k = 1; k <= pieces; ++k) {
      const double u = static_cast<double>(k) / pieces;
      const Vec3 p = path[i - 1] + u * (path[i] - path[i - 1]);
      out.push_back({s[i - 1] + u * length, p.x(), p.y(), p.z()});
    }
  }
  return out;
}

bool zone_section(const ThreatZone& z, double r, double d, double& lo, double& hi) {
  if (!(d < r)) return false;
  if (z.shape == ThreatShape::sphere) {
    const double half = std::sqrt(r * r - d * d);
    lo = z.center.z() - half;
    hi = z.center.z() + half;
  } else {
    lo = z.z_min;
    hi = z.z_max;
  }
  return true;
}

}  // namespace sprout::svg
