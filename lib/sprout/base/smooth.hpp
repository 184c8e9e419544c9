#pragma once
// Smooth stand-ins for the kinks of the exact cost model, each with its derivative. Each is exact
// away from a band of width e around its kink, so the surrogate equals Z there.
#include <cmath>

namespace sprout::smooth {

// |x| ~ sqrt(x^2 + e^2) - e: exact at 0, within e everywhere, C-infinity.
inline double abs(double x, double e, double& dx) {
  double r = std::sqrt(x * x + e * e);
  dx = x / r;
  return r - e;
}

// max(0, x) with a quadratic blend over [-e, e]: exact outside it, C1, error <= e/4 at 0.
inline double hinge(double x, double e, double& dx) {
  if (x <= -e) {
    dx = 0;
    return 0;
  }
  if (x >= e) {
    dx = 1;
    return x;
  }
  double u = x + e;
  dx = u / (2 * e);
  return u * u / (4 * e);
}

// The step x > 0 as a cubic smoothstep over [-e, e]: exact outside it, C1.
inline double step(double x, double e, double& dx) {
  if (x <= -e) {
    dx = 0;
    return 0;
  }
  if (x >= e) {
    dx = 0;
    return 1;
  }
  double s = (x + e) / (2 * e);
  dx = 6 * s * (1 - s) / (2 * e);
  return s * s * (3 - 2 * s);
}

}  // namespace sprout::smooth
