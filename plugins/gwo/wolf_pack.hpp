#pragma once
// The pack of the Grey Wolf Optimizer: where a wolf may stand, how the pack starts, and one move
// of a wolf toward its three leaders (Mirjalili et al. 2014, eqs. 3.1-3.7).
#include <cstddef>
#include <vector>

#include "sprout/base/rng.hpp"
#include "sprout/scenario/scenario.hpp"

namespace sprout::gwo {

// A wolf's position, the decision vector of 3 (M - 2) numbers: the interior control points
// 1 .. M-2 of the clamped B-spline. The start and the target are the first and last control points
// and stay pinned: a clamped B-spline passes through them, so moving them would only make a path
// that misses its endpoints.
using Position = std::vector<Vec3>;

// The axis-aligned region every control point is clamped to: the scenario box, narrowed in z to
// the altitude band when the band is absolute. A B-spline lies in the convex hull of its control
// points, so the sampled path then never leaves the box or the band either.
struct Region {
  Vec3 min, max;
  Vec3 clamp(const Vec3& p) const { return p.cwiseMax(min).cwiseMin(max); }
  bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
};
Region search_region(const Scenario& scenario);

// The full control polygon of a wolf: start, its interior points, target.
Waypoints control_points(const Scenario& scenario, const Position& wolf);

// The first pack: `pack_size` wolves of `interior` points each, around the straight start-target
// line. Each wolf bulges sideways by an amplitude sin(pi u) profile (u along the line), even wolves
// to the left, odd ones to the right, their amplitudes stratified between 0 and the box edge so
// that both ways around whatever sits on the line, narrow and wide, are covered; a random vertical
// bulge spans the region's height; every point gets a jitter of up to a quarter of the control
// spacing. Clamped to the region.
std::vector<Position> initial_pack(const Scenario& scenario, const Region& region,
                                   std::size_t interior, std::size_t pack_size, Rng& rng);

// One GWO move of `wolf`, coordinate by coordinate: X_k = L_k - A_k |C_k L_k - X| for the leaders
// L = alpha, beta, delta, with A_k = 2 a r1 - a and C_k = 2 r2 (r1, r2 uniform in [0, 1)), and the
// new coordinate (X_1 + X_2 + X_3) / 3. The move is then limited to `max_step` per coordinate (0:
// no limit) and the point clamped to the region.
Position move_wolf(const Position& wolf, const Position& alpha, const Position& beta,
                   const Position& delta, double a, double max_step, const Region& region,
                   Rng& rng);

}  // namespace sprout::gwo
