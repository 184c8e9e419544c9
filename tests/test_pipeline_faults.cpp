// Faults inside the planning pipeline: a cost term that throws or returns NaN, a refiner or a
// seeder that throws, a seeder that finds nothing. Each ends in a clear status, keeps the best
// feasible path found so far, and never escapes as an exception.
#include <doctest/doctest.h>

#include <algorithm>

#include <atomic>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>

#include "conformance_registry.hpp"
#include "seed_fixtures.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"

using namespace sprout;

namespace {

// A term worth nothing that starts failing after `healthy_calls` calls: by throwing, or by
// returning NaN.
class FailingTerm final : public CostTerm {
 public:
  enum class Mode { throws, nan };
  FailingTerm(Mode mode, long healthy_calls) : mode_(mode), left_(healthy_calls) {}
  long left() const { return left_.load(); }
  std::string name() const override { return "failing"; }
  bool has_gradient() const override { return true; }
  double value(const Scenario&, const Waypoints&) const override { return next(); }
  double surrogate(const Scenario&, const Waypoints&, Waypoints*) const override { return next(); }
  // Its healthy value is 0 on every path: pagmo's seeders take it with that bound.
  std::optional<double> feasible_bound(const Scenario&) const override { return 0.0; }

 private:
  double next() const {
    if (left_.fetch_sub(1) > 0) return 0.0;
    if (mode_ == Mode::throws) throw std::runtime_error("injected fault");
    return std::numeric_limits<double>::quiet_NaN();
  }
  Mode mode_;
  mutable std::atomic<long> left_;
};

// A refiner of the user's own that throws for the candidates of one cost (every one when
// `refused` is NaN) and leaves the others to SLSQP: what it throws is one of `Fault`.
class ThrowingRefiner final : public Refiner {
 public:
  enum class Fault { runtime_error, input_error, not_std };
  explicit ThrowingRefiner(Fault fault = Fault::runtime_error,
                           double refused = std::numeric_limits<double>::quiet_NaN())
      : fault_(fault),
        refused_(refused),
        slsqp_(builtin_refiner_registry().create(
            "nlopt:LD_SLSQP", builtin_refiner_registry().default_options("nlopt:LD_SLSQP"))) {}
  RefineProposal propose(const Problem& problem, const Candidate& seed,
                         const RefineBudget& budget) const override {
    if (std::isnan(refused_) || seed.evaluation.total == refused_) {
      if (fault_ == Fault::input_error) throw InputError("--set", "injected bad option");
      if (fault_ == Fault::not_std) throw 42;
      throw std::runtime_error("injected refiner fault");
    }
    return slsqp_->propose(problem, seed, budget);
  }

 private:
  Fault fault_;
  double refused_;
  std::unique_ptr<Refiner> slsqp_;
};

class ThrowingSeeder final : public Seeder {
 public:
  SeedResult seed(const Problem&, const SeedRequest&) const override {
    throw std::runtime_error("injected seeder fault");
  }
};

Problem problem_with(std::shared_ptr<const CostTerm> term) {
  auto objective = std::make_shared<Objective>(test::paper());
  if (term) objective->add_term(std::move(term), 1.0);
  return Problem{objective, SplineSpec{}};
}

PlanRequest small_request() {
  PlanRequest r;
  r.seeding = {1, {20, 0, 0}, 3};
  r.refine_budget = {300, 0, 0};
  // The refiners' faults are judged against the seeds themselves, with no shortcut between.
  r.shortcut_evaluations = 0;
  return r;
}

}  // namespace

TEST_CASE("faults: a cost term that starts throwing or returning NaN mid-run") {
  const SeederRegistry seeders = test::conformance_registry();
  const RefinerRegistry refiners = builtin_refiner_registry();
  for (const auto mode : {FailingTerm::Mode::throws, FailingTerm::Mode::nan}) {
    for (const auto& seeder_name : seeders.names()) {
      CAPTURE(seeder_name);
      CAPTURE(static_cast<int>(mode));
      const auto seeder = seeders.create(seeder_name, seeders.default_options(seeder_name));
      // How many calls the seeding makes (it is deterministic), from a healthy run.
      auto counting = std::make_shared<FailingTerm>(mode, 1L << 40);
      // pagmo's seeders too: the term gives its bound (CostTerm::feasible_bound).
      REQUIRE_NOTHROW(plan_path(problem_with(counting), *seeder, nullptr, small_request()));
      const long seeding_calls = (1L << 40) - counting->left();

      // Failing half-way through the seeding: what was found before the fault stands.
      PlanResult half;
      REQUIRE_NOTHROW(
          half = plan_path(problem_with(std::make_shared<FailingTerm>(mode, seeding_calls / 2)),
                           *seeder, nullptr, small_request()));
      CAPTURE(half.seed_stage.message);
      CHECK(half.seed_stage.status == "ok");
      for (const auto& c : half.candidates) {
        CHECK(c.evaluation.feasible);
        CHECK(c.evaluation.fault.empty());
      }

      // Failing from the refinement on: every refiner keeps the seeds and says why.
      for (const char* refiner_name : {"nlopt:LD_SLSQP", "nlopt:LD_LBFGS", "ipopt"}) {
        CAPTURE(refiner_name);
        const auto refiner = refiners.create(refiner_name, refiners.default_options(refiner_name));
        PlanResult r;
        REQUIRE_NOTHROW(
            r = plan_path(problem_with(std::make_shared<FailingTerm>(mode, seeding_calls)), *seeder,
                          refiner.get(), small_request()));
        CHECK(r.seed_stage.status == "ok");
        REQUIRE(r.seeding.found());  // every built-in seeder finds one on paper in 20 iterations
        REQUIRE(r.found());
        // The seeds stand, best by Z first (PGPP's own order is by length).
        double best_seed = r.seeding.candidates.front().evaluation.total;
        for (const auto& c : r.seeding.candidates) {
          best_seed = std::min(best_seed, c.evaluation.total);
        }
        CHECK(r.candidates.front().evaluation.total == best_seed);
        REQUIRE(r.refinement.has_value());
        for (const auto& report : r.refinement->reports) {
          CHECK_FALSE(report.accepted);
          CHECK_FALSE(report.message.empty());
        }
      }
    }
  }
}

TEST_CASE("faults: a term that is NaN from the start gives no feasible path, and says why") {
  const SeederRegistry seeders = test::conformance_registry();
  const Problem problem = problem_with(std::make_shared<FailingTerm>(FailingTerm::Mode::nan, 0));
  const auto seeder = seeders.create("mspgpp", seeders.default_options("mspgpp"));
  const PlanResult r = plan_path(problem, *seeder, nullptr, small_request());
  CHECK_FALSE(r.found());
  CHECK(doctest::String(r.failure_reason().c_str()) == doctest::Contains("returned NaN"));
  const Evaluation e = problem.objective->evaluate(straight_path(problem.scenario(), 100));
  CHECK_FALSE(e.feasible);
  CHECK(e.fault == "cost term 'failing' returned NaN");
}

TEST_CASE("faults: a refiner that throws leaves the seeds standing, on any thread") {
  const Problem problem = problem_with(nullptr);
  const SeederRegistry seeders = test::conformance_registry();
  const auto seeder = seeders.create("mspgpp", seeders.default_options("mspgpp"));
  const ThrowingRefiner refiner;
  for (std::size_t threads : {1, 2}) {
    CAPTURE(threads);
    PlanRequest request = small_request();
    request.threads = threads;
    PlanResult r;
    REQUIRE_NOTHROW(r = plan_path(problem, *seeder, &refiner, request));
    REQUIRE(r.found());
    CHECK(r.refine_stage.status == "ok");
    REQUIRE(r.refinement.has_value());
    REQUIRE(r.refinement->reports.size() == r.seeding.candidates.size());
    for (const auto& report : r.refinement->reports) {
      CHECK_FALSE(report.accepted);
      CHECK(report.status == "failure");
      CHECK(doctest::String(report.message.c_str()) == doctest::Contains("injected"));
    }
    CHECK(r.candidates.front().evaluation.total == r.seeding.candidates.front().evaluation.total);
  }
}

TEST_CASE("faults: one candidate's refiner fault on a worker thread spares the others") {
  const Problem problem = problem_with(nullptr);
  const SeederRegistry seeders = test::conformance_registry();
  const auto seeder = seeders.create("mspgpp", seeders.default_options("mspgpp"));
  // The seeds plan_path() refines for small_request().
  const auto seeds = seeder->seed(problem, small_request().seeding).candidates;
  REQUIRE(seeds.size() >= 2);
  const auto slsqp = builtin_refiner_registry().create(
      "nlopt:LD_SLSQP", builtin_refiner_registry().default_options("nlopt:LD_SLSQP"));
  const RefineBudget budget{300, 0, 0};
  const RefineResult healthy = slsqp->refine(problem, seeds, budget, 2);
  // The second candidate is refused, while another thread refines the others.
  const ThrowingRefiner refiner(ThrowingRefiner::Fault::runtime_error, seeds[1].evaluation.total);
  RefineResult r;
  REQUIRE_NOTHROW(r = refiner.refine(problem, seeds, budget, 2));
  REQUIRE(r.reports.size() == seeds.size());
  for (std::size_t i = 0; i < seeds.size(); ++i) {
    CAPTURE(i);
    if (i == 1) {
      CHECK(r.reports[i].status == "failure");
      CHECK(r.reports[i].message == "refinement failed: injected refiner fault; seed kept");
      CHECK(r.reports[i].after == seeds[i].evaluation.total);
    } else {
      CHECK(r.reports[i].message == healthy.reports[i].message);
      CHECK(r.reports[i].after == healthy.reports[i].after);
    }
  }
  // A bad request still reaches the caller, after the threads have ended, and so does an
  // exception not derived from std::exception (rather than std::terminate).
  const ThrowingRefiner bad(ThrowingRefiner::Fault::input_error, seeds[1].evaluation.total);
  CHECK_THROWS_AS(bad.refine(problem, seeds, budget, 2), InputError);
  PlanRequest request = small_request();
  request.threads = 2;
  CHECK_THROWS_AS(plan_path(problem, *seeder, &bad, request), InputError);
  const ThrowingRefiner odd(ThrowingRefiner::Fault::not_std, seeds[1].evaluation.total);
  CHECK_THROWS_AS(odd.refine(problem, seeds, budget, 2), int);
}

TEST_CASE("faults: a seeder that throws, and one that finds nothing, end with a reason") {
  const Problem problem = problem_with(nullptr);
  const ThrowingSeeder throwing;
  PlanResult r;
  REQUIRE_NOTHROW(r = plan_path(problem, throwing, nullptr, small_request()));
  CHECK_FALSE(r.found());
  CHECK(r.seed_stage.status == "failed");
  CHECK(doctest::String(r.failure_reason().c_str()) == doctest::Contains("injected seeder"));

  const SeederRegistry seeders = test::conformance_registry();
  const Problem walled{std::make_shared<const Objective>(
                           std::make_shared<const Scenario>(test::walled_in_scenario())),
                       SplineSpec{}};
  const RefinerRegistry refiners = builtin_refiner_registry();
  const auto refiner =
      refiners.create("nlopt:LD_SLSQP", refiners.default_options("nlopt:LD_SLSQP"));
  for (const auto& name : seeders.names()) {
    CAPTURE(name);
    const auto seeder = seeders.create(name, seeders.default_options(name));
    const PlanResult none = plan_path(walled, *seeder, refiner.get(), small_request());
    CHECK_FALSE(none.found());
    CHECK(none.refine_stage.status == "skipped");
    CHECK(doctest::String(none.failure_reason().c_str()) == doctest::Contains("no feasible path"));
  }
}
