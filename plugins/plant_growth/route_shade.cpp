#include "plant_growth/route_shade.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sprout::plant_growth {
namespace {

constexpr double kMaxCells = 4194304.0;  // 2^22: 4 MiB of flags at most

}  // namespace

RouteShade::RouteShade(const Scenario& scenario, double width)
    : origin_(scenario.bounds.min),
      start_(scenario.start),
      target_(scenario.target),
      width_(width),
      cell_(width / 2) {
  if (!(std::isfinite(width) && width > 0)) {
    throw std::invalid_argument("route shade: width must be > 0");
  }
  const Vec3 extent = (scenario.bounds.max - scenario.bounds.min).cwiseMax(Vec3::Constant(1e-9));
  const double cells = (extent / cell_).array().ceil().prod();
  if (cells > kMaxCells) cell_ *= std::cbrt(cells / kMaxCells) * 1.01;
  nx_ = static_cast<std::int64_t>(std::ceil(extent.x() / cell_)) + 1;
  ny_ = static_cast<std::int64_t>(std::ceil(extent.y() / cell_)) + 1;
  nz_ = static_cast<std::int64_t>(std::ceil(extent.z() / cell_)) + 1;
  shaded_.assign(static_cast<std::size_t>(nx_ * ny_ * nz_), 0);
}

void RouteShade::clear() {
  for (std::size_t i : marked_) shaded_[i] = 0;
  marked_.clear();
}

// Every cell whose centre lies within width of p (and farther than 2 * width from the ends).
void RouteShade::mark_around(const Vec3& p) {
  const auto reach = static_cast<std::int64_t>(std::ceil(width_ / cell_));
  const Vec3 q = (p - origin_) / cell_;
  const auto cx = static_cast<std::int64_t>(std::floor(q.x()));
  const auto cy = static_cast<std::int64_t>(std::floor(q.y()));
  const auto cz = static_cast<std::int64_t>(std::floor(q.z()));
  const double keep_clear = width_;
  for (std::int64_t z = std::max<std::int64_t>(0, cz - reach); z <= std::min(nz_ - 1, cz + reach);
       ++z) {
    for (std::int64_t y = std::max<std::int64_t>(0, cy - reach); y <= std::min(ny_ - 1, cy + reach);
         ++y) {
      for (std::int64_t x = std::max<std::int64_t>(0, cx - reach);
           x <= std::min(nx_ - 1, cx + reach); ++x) {
        const Vec3 centre =
            origin_ + cell_ * Vec3(static_cast<double>(x) + 0.5, static_cast<double>(y) + 0.5,
                                   static_cast<double>(z) + 0.5);
        if ((centre - p).norm() > width_) continue;
        if ((centre - start_).norm() < keep_clear || (centre - target_).norm() < keep_clear) {
          continue;
        }
        const auto i = static_cast<std::size_t>((z * ny_ + y) * nx_ + x);
        if (!shaded_[i]) {
          shaded_[i] = 1;
          marked_.push_back(i);
        }
      }
    }
  }
}

void RouteShade::add(const Waypoints& path) {
  // Samples no farther apart than half a cell, so that the marked balls overlap into a tube.
  for (std::size_t j = 0; j + 1 < path.size(); ++j) {
    const double length = (path[j + 1] - path[j]).norm();
    const auto steps = static_cast<std::size_t>(std::ceil(length / (cell_ / 2)));
    for (std::size_t k = 0; k < std::max<std::size_t>(1, steps); ++k) {
      const double t =
          static_cast<double>(k) / static_cast<double>(std::max<std::size_t>(1, steps));
      mark_around(path[j] + t * (path[j + 1] - path[j]));
    }
  }
  if (!path.empty()) mark_around(path.back());
}

}  // namespace sprout::plant_growth
