// sprout's path problem as a pagmo UDP: pagmo's own checks, the scoring of infeasible paths, the
// four forms, gradients against finite differences, and concurrent evaluation.
#include <doctest/doctest.h>

#include <pagmo/batch_evaluators/thread_bfe.hpp>
#include <pagmo/problem.hpp>

#include <algorithm>
#include <cmath>
#include <thread>

#include "pagmo_fixtures.hpp"
#include "sprout/objective/gradient_check.hpp"
#include "sprout/pagmo/path_problem.hpp"

using namespace sprout;
using namespace sprout::pagmo_adapter;

namespace {

constexpr Form kForms[] = {Form::penalty, Form::constrained, Form::multi_objective,
                           Form::multi_objective_penalty};

bool all_at_most_zero(const pagmo::vector_double& f, std::size_t first) {
  return std::all_of(f.begin() + static_cast<long>(first), f.end(),
                     [](double g) { return g <= 0; });
}

}  // namespace

TEST_CASE("pagmo problem: every form passes pagmo's checks") {
  const PathProblem base(test::paper_problem());
  const std::size_t n = 3 * (SplineSpec{}.control_points - 2);
  for (Form form : kForms) {
    CAPTURE(to_string(form));
    // pagmo::problem's constructor checks the bounds, the dimensions and the sparsity pattern
    // (in range, no duplicates); its fitness() and gradient() check the returned sizes.
    const pagmo::problem p{base.with_form(form)};
    CHECK(p.get_nx() == n);
    CHECK(p.has_gradient());
    CHECK(p.has_gradient_sparsity());
    CHECK(p.get_thread_safety() == pagmo::thread_safety::constant);
    const bool multi = form == Form::multi_objective || form == Form::multi_objective_penalty;
    CHECK(p.get_nobj() == (multi ? 4u : 1u));
    const bool constrained = form == Form::constrained || form == Form::multi_objective;
    // `paper` has terrain and an absolute band: a row per (threat, segment) and per segment.
    CHECK(p.get_nic() == (constrained ? (4u + 1u) * 99u : 0u));
    const auto x = test::feasible_vectors(base).front();
    CHECK(p.fitness(x).size() == p.get_nf());
    CHECK(p.gradient(x).size() == p.gradient_sparsity().size());
    const auto [lo, hi] = p.get_bounds();
    for (std::size_t i = 2; i < n; i += 3) {  // z narrowed to the absolute band [100, 400]
      CHECK(lo[i] == 100.0);
      CHECK(hi[i] == 400.0);
    }
  }
  // The default UDP (pagmo requires one) is the paper scenario.
  const pagmo::problem p{PathProblem{}};
  CHECK(p.get_nx() == n);
  CHECK(p.get_name().find("penalty") != std::string::npos);
}

TEST_CASE("pagmo problem: a feasible path always scores below an infeasible one") {
  const PathProblem udp(test::paper_problem());
  const Objective& objective = *test::paper_problem().objective;
  double worst_feasible = 0, best_infeasible = std::numeric_limits<double>::infinity();
  std::size_t feasible = 0, infeasible = 0;
  auto xs = test::feasible_vectors(udp);
  for (const auto& x : test::uniform_vectors(udp, 300, 5)) xs.push_back(x);
  xs.push_back(test::straight_vector(udp));
  for (const auto& x : xs) {
    const double f = udp.fitness(x)[0];
    const Evaluation e = objective.evaluate(udp.model().path(x.data()));
    if (e.feasible) {
      ++feasible;
      CHECK(f == doctest::Approx(e.total).epsilon(1e-12));  // exact Z, eq. 12
      worst_feasible = std::max(worst_feasible, f);
    } else {
      ++infeasible;
      CHECK(f > udp.model().total_bound());
      // Offset + surrogate: the score has the surrogate's slope.
      CHECK(f == doctest::Approx(udp.model().total_bound() + 1 +
                                 objective.surrogate(udp.model().path(x.data()), nullptr)));
      best_infeasible = std::min(best_infeasible, f);
    }
  }
  CHECK(feasible >= 3);
  CHECK(infeasible >= 100);
  CHECK(worst_feasible < best_infeasible);
  // The bound really bounds the feasible Z (it is not merely larger than these samples): every
  // feasible Z here is a small fraction of it.
  CHECK(worst_feasible < 0.01 * udp.model().total_bound());
}

TEST_CASE("pagmo problem: deeper into a threat scores worse") {
  const PathProblem udp(test::paper_problem());
  const Scenario& s = udp.model().problem().scenario();
  // Shift the straight line's interior control points sideways away from threat 3: the score
  // falls as the violation shrinks.
  pagmo::vector_double x = test::straight_vector(udp);
  double previous = udp.fitness(x)[0];
  const Vec3 away = Vec3(s.target.y() - s.start.y(), s.start.x() - s.target.x(), 0).normalized();
  for (int k = 1; k <= 3; ++k) {
    pagmo::vector_double y = x;
    for (std::size_t i = 0; i < y.size(); ++i) y[i] += 8.0 * k * away[static_cast<int>(i % 3)];
    const double f = udp.fitness(y)[0];
    REQUIRE(f > udp.model().total_bound());
    CHECK(f < previous);
    previous = f;
  }
}

TEST_CASE("pagmo problem: the gradient is the surrogate's (finite differences)") {
  const PathProblem udp(test::paper_problem());
  constexpr double kStep = 1e-6, kTolerance = 1e-5;
  SUBCASE("penalty form, infeasible: the gradient of the fitness itself") {
    const auto x = test::straight_vector(udp);
    REQUIRE(udp.fitness(x)[0] > udp.model().total_bound());
    const GradientCheck r = check_gradient(
        [&](const double* v, double* g) {
          const pagmo::vector_double y(v, v + x.size());
          if (g) {
            const auto gy = udp.gradient(y);
            std::copy(gy.begin(), gy.end(), g);
          }
          return udp.fitness(y)[0];
        },
        x, kStep);
    CHECK(r.relative_error <= kTolerance);
  }
  SUBCASE("penalty form, feasible: the surrogate's gradient, close to the exact Z's") {
    const auto x = test::feasible_vectors(udp).front();
    const GradientCheck r = check_gradient(
        [&](const double* v, double* g) {
          if (g) {
            const auto gy = udp.gradient(pagmo::vector_double(v, v + x.size()));
            std::copy(gy.begin(), gy.end(), g);
          }
          return udp.model().flat()(v, nullptr);
        },
        x, kStep);
    CHECK(r.relative_error <= kTolerance);
  }
  SUBCASE("constrained and multi-objective forms: every row against its smooth function") {
    for (Form form : {Form::constrained, Form::multi_objective, Form::multi_objective_penalty}) {
      const std::string form_name = to_string(form);
      CAPTURE(form_name);
      const PathProblem p = udp.with_form(form);
      const pagmo::problem pp{p};
      const auto pattern = p.gradient_sparsity();
      for (const auto& x : {test::feasible_vectors(udp)[1], test::straight_vector(udp)}) {
        const bool straight = x == test::straight_vector(udp);
        CAPTURE(straight);
        const auto grad = p.gradient(x);
        const std::size_t rows = pp.get_nf();
        const std::size_t n = x.size();
        // Dense gradient rows from the sparse values.
        std::vector<std::vector<double>> dense(rows, std::vector<double>(n, 0.0));
        for (std::size_t k = 0; k < pattern.size(); ++k) {
          dense[pattern[k].first][pattern[k].second] = grad[k];
        }
        // The smooth function of each row: objectives from the surrogate terms (plus the penalty
        // in the penalised form), constraints as they are.
        auto row_value = [&](std::size_t row, const double* v) {
          const Waypoints path = p.model().path(v);
          const SmoothTerms s = p.model().smooth(path, false);
          const std::size_t nobj = pp.get_nobj();
          if (row < nobj) {
            if (form == Form::constrained) {
              double z = 0;
              for (std::size_t i = 0; i < s.values.size(); ++i) {
                z += p.model().objective().terms()[i].weight * s.values[i];
              }
              return z;
            }
            return s.values[row] + (form == Form::multi_objective_penalty ? s.penalty : 0.0);
          }
          std::vector<double> g(p.model().constraint_count());
          p.model().constraints(v, g.data(), nullptr);
          return g[row - nobj];
        };
        for (std::size_t row = 0; row < rows; row += (row < 4 ? 1 : 41)) {
          CAPTURE(row);
          const GradientCheck r = check_gradient(
              [&](const double* v, double* g) {
                if (g) std::copy(dense[row].begin(), dense[row].end(), g);
                return row_value(row, v);
              },
              // floor: Z1's gradient on the straight line is 0, up to rounding.
              x, kStep, 1e-3);
          CAPTURE(r.worst_index);
          CAPTURE(r.analytic[r.worst_index]);
          CAPTURE(r.numeric[r.worst_index]);
          CHECK(r.relative_error <= kTolerance);
          // Outside the sparsity pattern the numeric gradient vanishes too.
          for (std::size_t c = 0; c < n; ++c) {
            if (dense[row][c] == 0.0) CHECK(std::fabs(r.numeric[c]) < 1e-6);
          }
        }
      }
    }
  }
}

TEST_CASE("pagmo problem: the forms agree with the exact evaluation") {
  const PathProblem udp(test::paper_problem());
  const Objective& objective = udp.model().objective();
  const auto feasible = test::feasible_vectors(udp).front();
  const auto straight = test::straight_vector(udp);
  const Evaluation fe = objective.evaluate(udp.model().path(feasible.data()));
  const Evaluation se = objective.evaluate(udp.model().path(straight.data()));
  REQUIRE(fe.feasible);
  REQUIRE_FALSE(se.feasible);
  const std::size_t nic = udp.model().constraint_count();

  const auto mo = udp.with_form(Form::multi_objective).fitness(feasible);
  REQUIRE(mo.size() == 4 + nic);
  for (std::size_t i = 0; i < 4; ++i) CHECK(mo[i] == doctest::Approx(fe.terms[i].value));
  CHECK(all_at_most_zero(mo, 4));  // MSPGPP's seed keeps clear by more than the margin

  const auto con = udp.with_form(Form::constrained).fitness(straight);
  double weighted = 0;
  for (const auto& t : se.terms) weighted += t.weight * t.value;
  CHECK(con[0] == doctest::Approx(weighted));  // finite although infeasible
  CHECK_FALSE(all_at_most_zero(con, 1));       // the threat rows see the collision

  const auto mop = udp.with_form(Form::multi_objective_penalty);
  const auto f_feasible = mop.fitness(feasible), f_straight = mop.fitness(straight);
  for (std::size_t i = 0; i < 4; ++i) {
    CHECK(f_feasible[i] == doctest::Approx(fe.terms[i].value));
    CHECK(f_straight[i] > udp.model().term_bounds()[i]);  // every feasible path dominates it
    CHECK(f_straight[i] > f_feasible[i]);
  }
}

TEST_CASE("pagmo problem: constraints g <= 0 imply exact feasibility") {
  const PathProblem udp(test::paper_problem(), Form::constrained);
  const Objective& objective = udp.model().objective();
  std::size_t satisfied = 0, exact_feasible = 0;
  auto xs = test::uniform_vectors(udp, 200, 11);
  for (const auto& x : test::feasible_vectors(udp)) xs.push_back(x);
  // Small moves around the seeds land on both sides of the clearance limits.
  Rng rng(3);
  for (const auto& x : test::feasible_vectors(udp)) {
    for (int k = 0; k < 40; ++k) {
      auto y = x;
      for (double& v : y) v += 15.0 * rng.normal();
      for (std::size_t i = 0; i < y.size(); ++i) {
        y[i] = std::clamp(y[i], udp.model().lower()[i], udp.model().upper()[i]);
      }
      xs.push_back(y);
    }
  }
  for (const auto& x : xs) {
    const bool feasible = objective.evaluate(udp.model().path(x.data())).feasible;
    exact_feasible += feasible;
    if (all_at_most_zero(udp.fitness(x), 1)) {
      ++satisfied;
      CHECK(feasible);
    }
  }
  CHECK(satisfied >= 20);
  CHECK(exact_feasible >= satisfied);
}

TEST_CASE("pagmo problem: concurrent evaluation of one object equals serial evaluation") {
  const PathProblem udp(test::paper_problem(), Form::multi_objective);
  const auto xs = test::uniform_vectors(udp, 48, 21);
  std::vector<pagmo::vector_double> serial, serial_grad;
  for (const auto& x : xs) {
    serial.push_back(udp.fitness(x));
    serial_grad.push_back(udp.gradient(x));
  }
  std::vector<pagmo::vector_double> parallel(xs.size()), parallel_grad(xs.size());
  std::vector<std::thread> threads;
  for (std::size_t t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (std::size_t i = t; i < xs.size(); i += 4) {
        parallel[i] = udp.fitness(xs[i]);
        parallel_grad[i] = udp.gradient(xs[i]);
      }
    });
  }
  for (auto& t : threads) t.join();
  CHECK(parallel == serial);
  CHECK(parallel_grad == serial_grad);

  // pagmo's own thread-parallel batch evaluator accepts the declared level and agrees.
  const pagmo::problem p{udp.with_form(Form::penalty)};
  pagmo::vector_double batch;
  for (const auto& x : xs) batch.insert(batch.end(), x.begin(), x.end());
  const auto f = pagmo::thread_bfe{}(p, batch);
  REQUIRE(f.size() == xs.size());
  for (std::size_t i = 0; i < xs.size(); ++i) CHECK(f[i] == p.fitness(xs[i])[0]);
}
