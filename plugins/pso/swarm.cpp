#include "swarm.hpp"

#include <algorithm>
#include <stdexcept>

namespace sprout::pso {

bool Fitness::better_than(const Fitness& other) const {
  if (feasible != other.feasible) return feasible;
  return value < other.value;
}

Swarm::Swarm(std::vector<std::vector<double>> positions, std::vector<double> lower,
             std::vector<double> upper, std::vector<double> max_speed)
    : lower_(std::move(lower)), upper_(std::move(upper)), max_speed_(std::move(max_speed)) {
  const std::size_t d = lower_.size();
  if (positions.empty() || upper_.size() != d || max_speed_.size() != d) {
    throw std::invalid_argument("Swarm: need particles and bounds of one dimension");
  }
  for (auto& x : positions) {
    if (x.size() != d) throw std::invalid_argument("Swarm: particle of the wrong dimension");
    Particle p;
    p.velocity.assign(d, 0.0);
    p.best_position = x;
    p.position = std::move(x);
    particles_.push_back(std::move(p));
  }
}

void Swarm::score(std::size_t i, const Fitness& fitness) {
  Particle& p = particles_[i];
  if (fitness.better_than(p.best)) {
    p.best = fitness;
    p.best_position = p.position;
  }
  // Ties keep the earlier best, so the result does not depend on anything but the scores.
  if (!scored_ || p.best.better_than(particles_[best_].best)) best_ = i;
  scored_ = true;
}

const Fitness& Swarm::best() const {
  static const Fitness none;
  return scored_ ? particles_[best_].best : none;
}

void Swarm::move(const Motion& motion, Rng& rng) {
  // Bests change only in score(), so every particle of this sweep follows the same global best.
  const std::vector<double>& global = particles_[best_].best_position;
  for (Particle& p : particles_) {
    for (std::size_t d = 0; d < lower_.size(); ++d) {
      double& x = p.position[d];
      double& v = p.velocity[d];
      v = motion.inertia * v + motion.c1 * rng.uniform() * (p.best_position[d] - x) +
          motion.c2 * rng.uniform() * (global[d] - x);
      v = std::clamp(v, -max_speed_[d], max_speed_[d]);
      x += v;
      if (x <= lower_[d] || x >= upper_[d]) {
        x = std::clamp(x, lower_[d], upper_[d]);
        v = 0;
      }
    }
  }
}

}  // namespace sprout::pso
