#pragma once
// The alpha, beta and delta wolves: the three best positions the pack has held so far.
#include <algorithm>
#include <array>
#include <cstddef>

#include "wolf_pack.hpp"

namespace sprout::gwo {

// How good a position is. Exact Z orders the feasible ones; an infeasible position (Z = +inf)
// carries its feasibility penalty instead, so that leaders can still be ranked while the whole
// pack is infeasible. Every feasible position beats every infeasible one.
struct Fitness {
  bool feasible = false;
  double value = 0;  // Z when feasible, the feasibility penalty otherwise
};
bool better(const Fitness& a, const Fitness& b);

// The three best positions seen, best first. They persist across iterations (as in Mirjalili's
// reference code), so the pack never forgets a leader; a new best demotes the old alpha to beta
// and beta to delta.
class Leaders {
 public:
  void consider(const Position& position, const Fitness& fitness);
  std::size_t count() const { return count_; }
  // Leader 0 is alpha, 1 beta, 2 delta; with fewer than three known, the best known stands in.
  // Requires count() > 0.
  const Position& leader(std::size_t rank) const { return positions_[std::min(rank, count_ - 1)]; }
  const Fitness& fitness(std::size_t rank) const { return fitnesses_[std::min(rank, count_ - 1)]; }

 private:
  std::array<Position, 3> positions_;
  std::array<Fitness, 3> fitnesses_;
  std::size_t count_ = 0;
};

}  // namespace sprout::gwo
