#pragma once
// Room for the smoothing (sprout's, docs/algorithms.md): a path a seeder found hugs its obstacles,
// so a B-spline fitted through it cuts into them where it bends. Pushing the points that lie within
// a margin of a threat's hard radius out to it (radially: in 3-D from a sphere's centre,
// horizontally from a cylinder's axis), and those below terrain + R_u + margin up to it, gives a
// fit with the same control points the room its corners take.
#include "sprout/base/types.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

// The points, each moved out of every threat's hard radius + margin (in the scenario's order)
// and then above terrain + R_u + margin; the first and last points stay where they are.
Waypoints push_clear(const Scenario& scenario, Waypoints points, double margin);

}  // namespace sprout
