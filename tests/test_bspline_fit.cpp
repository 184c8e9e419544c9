// fit_to_samples: the fit that makes a candidate's control points reproduce its path.
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

#include "sprout/path/bspline.hpp"

using namespace sprout;

TEST_CASE("fit_to_samples: with one control point per sample the spline interpolates") {
  Waypoints samples;
  for (int i = 0; i < 40; ++i) {
    const double t = i / 39.0;
    samples.emplace_back(100 * t, 30 * std::sin(7 * t), (i % 5 == 0) ? 20.0 : 10.0);  // corners
  }
  const Waypoints c = fit_to_samples(samples, samples.size(), 3);
  const Waypoints back = BSplineBasis(c.size(), 3, samples.size()).evaluate(c);
  for (std::size_t i = 0; i < samples.size(); ++i) CHECK((back[i] - samples[i]).norm() < 1e-9);
}

TEST_CASE("fit_to_samples: a sampled spline's own samples give its control points back") {
  const Waypoints control = {{0, 0, 0},   {10, 40, 5}, {30, -20, 10},
                             {60, 35, 0}, {80, 0, 20}, {100, 10, 10}};
  const Waypoints samples = BSplineBasis(control.size(), 3, 100).evaluate(control);
  const Waypoints fitted = fit_to_samples(samples, control.size(), 3);
  for (std::size_t i = 0; i < control.size(); ++i) CHECK((fitted[i] - control[i]).norm() < 1e-8);
  CHECK_THROWS_AS(fit_to_samples(samples, 101, 3), std::invalid_argument);
}
