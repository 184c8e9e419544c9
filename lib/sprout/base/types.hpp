#pragma once
// Basic geometric types shared by every sprout module.
#include <Eigen/Core>
#include <vector>

namespace sprout {

using Vec3 = Eigen::Vector3d;
using Vec2 = Eigen::Vector2d;

// A polyline of waypoints P_1..P_n (cost-model §3), or the gradient of a scalar with respect to
// them (one Vec3 per waypoint).
using Waypoints = std::vector<Vec3>;

}  // namespace sprout
