// Embedding the objective in an optimizer of your own: the flat-vector form f(x, grad) over the
// interior B-spline control points, started from an MSPGPP seed, handed to NLopt directly and to
// a plain hand-written gradient descent. Built as build/bin/example_own_optimizer; the test suite
// runs it, and it exits 1 when either optimizer fails to improve the seed.
#include <nlopt.hpp>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/plugins/builtin_seeders.hpp"

namespace {

// An optimizer sees only the smooth surrogate. sprout's rule is that a refined path counts only
// when it is feasible and better by the EXACT Z (cost-model.md); the simplest way to keep it is
// to score every point the optimizer visits exactly (about 17 µs) and keep the best feasible one
// that beats the seed.
class BestFeasible {
 public:
  BestFeasible(const sprout::FlatObjective& f, double z_seed) : f_(f), z_(z_seed) {}
  void offer(const double* x) {
    const sprout::Evaluation e = f_.evaluate(x);
    if (e.feasible && e.total < z_) {
      z_ = e.total;
      x_.assign(x, x + f_.dimension());
    }
  }
  double z() const { return z_; }
  const std::vector<double>& x() const { return x_; }  // empty while nothing beat the seed

 private:
  const sprout::FlatObjective& f_;
  std::vector<double> x_;
  double z_;
};

struct NloptData {
  const sprout::FlatObjective* f;
  BestFeasible* best;
};

// NLopt's callback: the surrogate and its gradient (NLopt passes an empty grad when it needs
// none), and the exact bookkeeping.
double nlopt_objective(const std::vector<double>& x, std::vector<double>& grad, void* data) {
  auto* d = static_cast<NloptData*>(data);
  d->best->offer(x.data());
  return (*d->f)(x.data(), grad.empty() ? nullptr : grad.data());
}

double with_nlopt(const sprout::FlatObjective& f, const std::vector<double>& x0, double z_seed) {
  BestFeasible best(f, z_seed);
  NloptData data{&f, &best};
  nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(f.dimension()));
  opt.set_lower_bounds(f.lower_bounds());
  opt.set_upper_bounds(f.upper_bounds());
  opt.set_min_objective(nlopt_objective, &data);
  opt.set_maxeval(400);
  opt.set_xtol_rel(1e-8);
  std::vector<double> x = x0;
  double value = 0;
  try {
    opt.optimize(x, value);
  } catch (const std::exception& e) {  // e.g. nlopt::roundoff_limited: the visited points stand
    std::printf("  (NLopt stopped: %s)\n", e.what());
  }
  return best.z();
}

// Projected gradient descent with a backtracking (Armijo) line search: about the simplest
// optimizer that works, to show that nothing else is needed than f, its gradient and the bounds.
double with_gradient_descent(const sprout::FlatObjective& f, const std::vector<double>& x0,
                             double z_seed) {
  BestFeasible best(f, z_seed);
  const std::vector<double> lo = f.lower_bounds(), hi = f.upper_bounds();
  const std::size_t n = f.dimension();
  std::vector<double> x = x0, g(n), trial(n);
  double fx = f(x.data(), g.data());
  double step = 1.0;  // m per unit of gradient; adapted below
  for (int iteration = 0; iteration < 300; ++iteration) {
    bool moved = false;
    for (int halving = 0; halving < 30 && !moved; ++halving) {
      double decrease = 0;
      for (std::size_t i = 0; i < n; ++i) {
        trial[i] = std::clamp(x[i] - step * g[i], lo[i], hi[i]);
        decrease += g[i] * (x[i] - trial[i]);
      }
      if (decrease > 0 && f(trial.data(), nullptr) <= fx - 1e-4 * decrease) {
        x = trial;
        fx = f(x.data(), g.data());
        best.offer(x.data());
        moved = true;
      } else {
        step *= 0.5;
      }
    }
    if (!moved) break;
    step *= 2;  // bolder again after a success
  }
  return best.z();
}

}  // namespace

int main() {
  auto scenario = std::make_shared<const sprout::Scenario>(sprout::resolve_scenario("paper"));
  auto objective = std::make_shared<const sprout::Objective>(scenario);

  // The seed: MSPGPP's best candidate, as the control points of a 12-point cubic B-spline.
  const sprout::SeederRegistry seeders = sprout::builtin_seeder_registry();
  const sprout::Problem problem{objective, sprout::SplineSpec{12, 3}};
  const sprout::SeedResult seeded =
      seeders.create("mspgpp", seeders.default_options("mspgpp"))
          ->seed(problem, sprout::SeedRequest{/*seed=*/1, sprout::Budget{100, 0, 0}, 1});
  if (!seeded.found()) return 1;

  // x0: the seed's control points. A candidate carries its own spline, with as many control
  // points as its path needs (12 or more): the spline of x0 is the seed's path.
  const sprout::Candidate& seed = seeded.candidates.front();
  const double z_seed = seed.evaluation.total;
  const sprout::FlatObjective f(objective, seed.control_points.size(), problem.spline.degree);
  const std::vector<double> x0 = f.to_vector(seed.control_points);
  const sprout::Evaluation start = f.evaluate(x0.data());
  std::printf("MSPGPP seed: exact Z = %.2f; its B-spline (x0, %zu coordinates): %s, Z = %.2f\n",
              z_seed, f.dimension(), start.feasible ? "feasible" : "not feasible", start.total);

  const double z_nlopt = with_nlopt(f, x0, z_seed);
  std::printf("NLopt LD_LBFGS: best feasible exact Z = %.2f (%.1f %% lower)\n", z_nlopt,
              100 * (1 - z_nlopt / z_seed));
  const double z_descent = with_gradient_descent(f, x0, z_seed);
  std::printf("gradient descent: best feasible exact Z = %.2f (%.1f %% lower)\n", z_descent,
              100 * (1 - z_descent / z_seed));
  if (!(z_nlopt < z_seed && z_descent < z_seed)) return 1;
  std::printf("OK: both optimizers found a feasible path with a lower exact Z than the seed\n");
  return 0;
}
