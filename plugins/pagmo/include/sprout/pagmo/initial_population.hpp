#pragma once
// Where a pagmo population starts: pagmo's uniform draw over the box, or the smooth detours
// around the start-target line that sprout's own PSO starts from
// (sprout/pipeline/initial_detours.hpp), so that a comparison of pagmo's algorithms with sprout's
// compares the algorithms, not their starts.
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include <cstdint>

#include "sprout/pagmo/path_problem.hpp"

namespace sprout::pagmo_adapter {

enum class Start { detours, uniform };

// `size` individuals of `problem` (whose decision vectors are `path`'s), evaluated through
// `problem` (size fitness calls), in a population seeded with `seed`. Detours: deterministic in
// `seed` through sprout's Rng, clipped to the problem's bounds.
pagmo::population initial_population(const pagmo::problem& problem, const PathProblem& path,
                                     std::size_t size, Start start, std::uint64_t seed);

// A 32-bit seed for pagmo (whose seeds are unsigned) from a sprout seed and a salt, so that the
// algorithm and the population of one run draw from different streams.
unsigned pagmo_seed(std::uint64_t seed, std::uint64_t salt);

}  // namespace sprout::pagmo_adapter
