#include "leaders.hpp"

namespace sprout::gwo {

bool better(const Fitness& a, const Fitness& b) {
  if (a.feasible != b.feasible) return a.feasible;
  return a.value < b.value;
}

void Leaders::consider(const Position& position, const Fitness& fitness) {
  std::size_t rank = 0;
  while (rank < count_ && !better(fitness, fitnesses_[rank])) ++rank;
  if (rank >= positions_.size()) return;
  if (count_ < positions_.size()) ++count_;
  for (std::size_t i = count_ - 1; i > rank; --i) {
    positions_[i] = positions_[i - 1];
    fitnesses_[i] = fitnesses_[i - 1];
  }
  positions_[rank] = position;
  fitnesses_[rank] = fitness;
}

}  // namespace sprout::gwo
