#include "sprout/pagmo/initial_population.hpp"

#include <algorithm>

#include "sprout/base/rng.hpp"
#include "sprout/pipeline/initial_detours.hpp"

namespace sprout::pagmo_adapter {
namespace {

// sprout PSO's default noise on each control point, a fraction of the box extent.
constexpr double kDetourJitter = 0.02;

}  // namespace

unsigned pagmo_seed(std::uint64_t seed, std::uint64_t salt) {
  Rng rng(seed ^ (0x9e3779b97f4a7c15ULL * (salt + 1)));
  return static_cast<unsigned>(rng.next() >> 32);
}

pagmo::population initial_population(const pagmo::problem& problem, const PathProblem& path,
                                     std::size_t size, Start start, std::uint64_t seed) {
  if (start == Start::uniform) return pagmo::population(problem, size, pagmo_seed(seed, 2));
  pagmo::population pop(problem, 0, pagmo_seed(seed, 2));
  Rng rng(seed);
  const auto& lo = path.model().lower();
  const auto& hi = path.model().upper();
  for (auto x : initial_detours(path.model().flat(), size, kDetourJitter, rng)) {
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
    pop.push_back(x);
  }
  return pop;
}

}  // namespace sprout::pagmo_adapter
