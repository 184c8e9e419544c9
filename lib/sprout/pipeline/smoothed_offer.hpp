#pragma once
// The smoothing a seeder gives a path it found (docs/algorithms.md, *Smoothing*), so that its
// candidate is a small spline: refiners' time grows steeply with the control points (SLSQP on
// `paper`: about 60 ms for a 12-point candidate, seconds for a 48-point one, tens of seconds for
// the up to N points that a raw polyline's spline needs).
#include "sprout/pipeline/seed_recorder.hpp"

namespace sprout {

// Offers SplineSpec's control points fitted to `path`; while that spline is infeasible, the same
// number fitted to the path pushed clear of the threats and the terrain by R_u, 2 R_u and 4 R_u
// (clearance_push.hpp), which gives the corners the room they cut. Each try is one exact
// evaluation. Returns the Z of the first feasible try, or +inf when none is.
double offer_smoothed(SeedRecorder& recorder, const Waypoints& path);

}  // namespace sprout
