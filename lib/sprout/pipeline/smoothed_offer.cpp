#include "sprout/pipeline/smoothed_offer.hpp"

#include <cmath>

#include "sprout/path/bspline.hpp"
#include "sprout/path/clearance_push.hpp"

namespace sprout {
namespace {

// Points of the path that a pushed fit matches (fit_control_points' default).
constexpr std::size_t kFitSamples = 200;

}  // namespace

double offer_smoothed(SeedRecorder& recorder, const Waypoints& path) {
  const SplineSpec& spline = recorder.problem().spline;
  const Scenario& s = recorder.problem().scenario();
  double z =
      recorder.offer_controls(fit_control_points(path, spline.control_points, spline.degree));
  const Waypoints dense = resample_by_arc_length(path, kFitSamples);
  for (double margin = s.uav.safe_radius; !std::isfinite(z) && margin <= 4 * s.uav.safe_radius;
       margin *= 2) {
    z = recorder.offer_controls(
        fit_to_samples(push_clear(s, dense, margin), spline.control_points, spline.degree));
  }
  return z;
}

}  // namespace sprout
