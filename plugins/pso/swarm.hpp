#pragma once
// The particle-swarm mechanics on flat vectors, apart from any path or objective: positions,
// velocities, personal and global bests, and the velocity update with clamping and box walls.
#include <cstddef>
#include <limits>
#include <vector>

#include "sprout/base/rng.hpp"

namespace sprout::pso {

// How a position ranks. The exact Z is +inf for every infeasible path, which would leave a swarm
// with no feasible particle nothing to follow; so feasible positions rank first, by Z, and
// infeasible ones after them, by how deep they violate (the smooth feasibility penalty).
struct Fitness {
  bool feasible = false;
  double value = std::numeric_limits<double>::infinity();  // Z if feasible, else the penalty
  bool better_than(const Fitness& other) const;
};

struct Particle {
  std::vector<double> position, velocity, best_position;
  Fitness best;  // of best_position
};

// Coefficients of one velocity update: v <- w v + c1 r1 (personal best - x) + c2 r2 (global
// best - x), r1 and r2 uniform in [0, 1) per coordinate.
struct Motion {
  double inertia = 1.0;  // w
  double c1 = 1.5;       // pull toward the particle's own best
  double c2 = 1.5;       // pull toward the swarm's best
};

class Swarm {
 public:
  // Particles at `positions` (each inside [lower, upper]) at rest; max_speed[d] bounds |v_d|.
  // Throws std::invalid_argument on mismatched sizes or no particle.
  Swarm(std::vector<std::vector<double>> positions, std::vector<double> lower,
        std::vector<double> upper, std::vector<double> max_speed);

  std::size_t size() const { return particles_.size(); }
  const Particle& particle(std::size_t i) const { return particles_[i]; }
  const std::vector<double>& lower() const { return lower_; }
  const std::vector<double>& upper() const { return upper_; }

  // Records the fitness of particle i at its current position: updates its personal best and,
  // through it, the swarm's best.
  void score(std::size_t i, const Fitness& fitness);
  // The swarm's best personal best (Fitness{} before anything was scored).
  const Fitness& best() const;

  // Moves every particle once. Velocities are clamped to max_speed; a coordinate that reaches or
  // would leave the box stops on the wall and loses its velocity, so that a particle does not
  // keep pushing outward (and a coordinate on a wall is always at rest).
  void move(const Motion& motion, Rng& rng);

 private:
  std::vector<Particle> particles_;
  std::vector<double> lower_, upper_, max_speed_;
  std::size_t best_ = 0;
  bool scored_ = false;
};

}  // namespace sprout::pso
