#pragma once
// Feasibility as smooth inequality constraints g(path) <= 0 with analytic gradients, for refiners
// that take constraints (SLSQP, MMA, Ipopt). Their structure (which constraints exist and which
// waypoints each one touches) is fixed at construction, as Ipopt's sparsity must be.
#include <cstddef>
#include <limits>
#include <vector>

#include "sprout/base/types.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout {

enum class ConstraintKind {
  threat_clearance,   // (R_hard + margin) - distance from segment j to threat o
  threat_group,       // smooth max of threat_clearance over segment j's farther threats (below)
  terrain_clearance,  // smooth max over segment j's check nodes of terrain + R_u + margin - z
  altitude_min,       // h_min - altitude of interior waypoint i
  altitude_max,       // altitude of interior waypoint i - h_max
  max_yaw,            // yaw at interior waypoint i - phi_max (radians); optional
  max_pitch,          // pitch of segment j - theta_max (radians); optional
};
const char* to_string(ConstraintKind kind);

struct ConstraintOptions {
  bool maneuver_limits = false;  // add max_yaw and max_pitch constraints
  double margin = 0.0;           // extra clearance from threats and terrain, m
  // Sharpness rho (1/m) of the log-sum-exp smooth maximum over a segment's terrain nodes: it
  // over-estimates the true maximum by at most ln(nodes)/rho, so it errs on the safe side.
  double terrain_sharpness = 10.0;
  // When not empty: keep only the (threat, segment) pairs whose segment of this path comes within
  // threat_activation metres of the threat's hard radius (the refiners' reduced constraint set).
  Waypoints active_near;
  double threat_activation = 100.0;
  // With active_near: a segment near more threats than threat_rows_per_segment keeps a row of its
  // own for that many, the nearest (by their gap to active_near's segment), and one threat_group
  // row for the others: their log-sum-exp with sharpness group_sharpness (1/m), which
  // over-estimates the largest by at most ln(count) / group_sharpness, erring on the safe side.
  // So the rows grow with the segments, not with the threats around them (SLSQP's subproblem is
  // dense in its rows). 0: a row for every pair.
  std::size_t threat_rows_per_segment = 4;
  double group_sharpness = 10.0;
  // With active_near: keep only the terrain rows of the segments of that path that come within
  // this of terrain + R_u, and the altitude rows of its waypoints within this of h_min / h_max
  // (infinity: every row).
  double bound_activation = std::numeric_limits<double>::infinity();
};

struct ConstraintInfo {
  ConstraintKind kind;
  std::size_t index;           // segment j, or waypoint i
  std::size_t threat;          // threat o (threat_clearance); its group (threat_group)
  std::size_t first_waypoint;  // the gradient block covers waypoints [first, first + count)
  std::size_t waypoint_count;
};

class PathConstraints {
 public:
  // For paths of `waypoints` points whose two ends are fixed (they are never constrained).
  PathConstraints(const Scenario& scenario, std::size_t waypoints, ConstraintOptions options = {});

  std::size_t size() const { return info_.size(); }
  std::size_t waypoints() const { return waypoints_; }
  const std::vector<ConstraintInfo>& info() const { return info_; }
  // The threats a threat_group row covers, in threat order.
  const std::vector<std::size_t>& group_threats(const ConstraintInfo& c) const {
    return groups_.at(c.threat);
  }
  // Offset of constraint c's gradient block (3 * waypoint_count doubles) in the jacobian buffer.
  std::size_t jacobian_offset(std::size_t c) const { return offsets_[c]; }
  std::size_t jacobian_size() const { return offsets_.empty() ? 0 : offsets_.back(); }

  // values: size() doubles. jacobian (may be null): jacobian_size() doubles, constraint c's block
  // holding dg_c/d(waypoint) for its waypoints, x y z each.
  void evaluate(const Waypoints& path, double* values, double* jacobian) const;

 private:
  double threat_clearance(const ConstraintInfo& c, const Waypoints& p, double* g) const;
  double threat_group(const ConstraintInfo& c, const Waypoints& p, double* g) const;
  void add_threat_rows(std::size_t segment, const std::vector<std::size_t>& candidates);
  double terrain_clearance(const ConstraintInfo& c, const Waypoints& p, double* g) const;
  double altitude_bound(const ConstraintInfo& c, const Waypoints& p, double* g) const;
  double yaw_limit(const ConstraintInfo& c, const Waypoints& p, double* g) const;
  double pitch_limit(const ConstraintInfo& c, const Waypoints& p, double* g) const;

  const Scenario& scenario_;
  std::size_t waypoints_;
  ConstraintOptions options_;
  std::vector<ConstraintInfo> info_;
  std::vector<std::vector<std::size_t>> groups_;  // the threats of each threat_group row
  std::vector<std::size_t> offsets_;              // size() + 1 entries
};

}  // namespace sprout
