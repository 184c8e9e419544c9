#pragma once
// Where PSO's particles and pagmo's populations start: smooth detours around the straight
// start-target line, spread over the whole box, so that the first iteration already sees routes
// on every side of every threat.
#include <vector>

#include "sprout/base/rng.hpp"
#include "sprout/objective/flat_objective.hpp"

namespace sprout {

// `count` decision vectors in FlatObjective's layout (the interior control points). Control point
// i at u = i/(M-1) sits on the start-target line, pushed sideways and up or down by
// sin(pi u) times the particle's detour: its apex drawn uniformly across the box (sideways: the
// horizontal normal of the line; vertically: the box clipped to an absolute altitude band), plus
// a normal jitter of `jitter` times the box extent per axis and point. Clamped to the box.
std::vector<std::vector<double>> initial_detours(const FlatObjective& flat, std::size_t count,
                                                 double jitter, Rng& rng);

}  // namespace sprout
