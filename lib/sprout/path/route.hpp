#pragma once
// A path's route: how it passes each threat, one symbol per threat (docs/routes.md). Two paths
// with the same route can be deformed into each other without crossing a threat, so a local
// refiner keeps a path in its route; paths on different routes are different candidates.
//
// Per threat, in plan view (x, y), with c the threat's centre or axis:
//   'O' / 'U'  the path passes over / under it: somewhere its plan-view track comes within the
//              hard radius of c, and there it flies above / below the threat (a sphere's centre,
//              a cylinder's z range);
//   'L' / 'R'  otherwise, the path passes to the left / right of c, seen flying from start to
//              target: the sign of its winding angle around c (a 2-D h-signature, Bhattacharya
//              et al. 2010), which every path of one homotopy class shares exactly;
//   '-'        c lies on the start-target line beyond its ends, where no simple path has a side.
// A far threat needs no "near" rule: every path that does not wind around it has the straight
// line's symbol for it.
#include <string>

#include "sprout/base/types.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

// The route of a path from the scenario's start to its target: threats.size() symbols in the
// scenario's threat order (empty without threats). Deterministic; O(waypoints) per threat whose
// centre lies in the path's plan-view bounding box, O(1) for the others.
std::string route_of(const Scenario& scenario, const Waypoints& path);

}  // namespace sprout
