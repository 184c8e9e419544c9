// The NLopt refiners (refine/nlopt/nlopt_refiner.hpp): on MSPGPP seeds of the paper scenario each
// one returns a feasible best no worse than the seeds, deterministically, within its budget, and a
// faulty objective (throwing, NaN) ends with the seed kept and a report that says why.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "faulty_term.hpp"
#include "nlopt/nlopt_refiner.hpp"
#include "scenario_fixtures.hpp"
#include "seed_fixtures.hpp"
#include "spec_tolerance.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "test_support.hpp"

using namespace sprout;
using test::mspgpp_seeds;
using test::paper_seeds;
using test::Seeds;

namespace {

RefineResult refine(const std::string& name, const Problem& problem,
                    const std::vector<Candidate>& seeds, const RefineBudget& budget = {},
                    const std::map<std::string, std::string>& settings = {}) {
  const RefinerRegistry registry = builtin_refiner_registry();
  OptionValues options = registry.default_options(name);
  for (const auto& [option, value] : settings) options.set(option, value);
  return registry.create(name, options)->refine(problem, seeds, budget);
}

std::vector<std::string> nlopt_refiner_names() {
  std::vector<std::string> names;
  for (const auto& a : nlopt_algorithm_names()) names.push_back("nlopt:" + a);
  return names;
}

bool has(const std::vector<std::string>& list, const std::string& word) {
  return std::find(list.begin(), list.end(), word) != list.end();
}

using test::with_faulty_term;

void check_seeds_kept(const Problem& problem, const std::vector<Candidate>& seeds,
                      const std::string& why) {
  for (const std::string& name : nlopt_refiner_names()) {
    CAPTURE(name);
    const RefineResult r = refine(name, problem, seeds);
    REQUIRE(r.reports.size() == seeds.size());
    REQUIRE(r.candidates.size() == seeds.size());
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      const RefineReport& report = r.reports[i];
      CAPTURE(report.message);
      CHECK_FALSE(report.accepted);
      CHECK(report.status == "failure");
      CHECK(report.message.find(why) != std::string::npos);
      CHECK(report.after == report.before);
      CHECK(r.candidates[i].control_points == seeds[i].control_points);  // ranked as the seeds
    }
  }
}

}  // namespace

TEST_CASE("nlopt refiner: six algorithms are registered with their capabilities") {
  const RefinerRegistry registry = builtin_refiner_registry();
  for (const std::string& name : nlopt_refiner_names()) {
    CAPTURE(name);
    const RefinerInfo& info = registry.info(name);
    const bool gradient = name.rfind("nlopt:LD_", 0) == 0;
    CHECK(has(info.capabilities, gradient ? "gradient" : "derivative_free"));
    const bool constrained =
        name != "nlopt:LD_LBFGS" && name != "nlopt:LN_BOBYQA";  // these minimise the penalties
    CHECK(has(info.capabilities, "constraints") == constrained);
    const OptionValues options = registry.default_options(name);
    CHECK(options.real("xtol_rel") == 1e-6);
    CHECK(options.real("ftol_rel") == 1e-9);
    if (constrained) {
      CHECK(options.real("margin") == 0.5);
      CHECK(options.real("threat_activation") == 60);
      CHECK_FALSE(options.flag("maneuver_limits"));
    }
  }
  CHECK(nlopt_algorithm_names().size() == 6);
  CHECK_THROWS_AS(nlopt_refiner_info("LD_NOPE"), std::invalid_argument);
}

TEST_CASE("nlopt refiner: each algorithm keeps a feasible best no worse than the seeds") {
  const Seeds& seeds = paper_seeds();
  REQUIRE(seeds.candidates.size() == 3);
  const double best_seed = seeds.candidates.front().evaluation.total;
  for (const std::string& name : nlopt_refiner_names()) {
    CAPTURE(name);
    const RefineResult r = refine(name, seeds.problem, seeds.candidates);
    REQUIRE(r.candidates.size() == seeds.candidates.size());
    REQUIRE(r.reports.size() == seeds.candidates.size());
    const Candidate& best = r.candidates.front();
    CHECK(best.evaluation.feasible);
    CHECK(best.evaluation.total <= best_seed);
    CHECK(best.evaluation.total ==
          test::spec_exact(seeds.problem.objective->evaluate(best.path).total));
    for (std::size_t i = 0; i < r.reports.size(); ++i) {
      const RefineReport& report = r.reports[i];
      CAPTURE(report.message);
      CHECK(report.before == seeds.candidates[i].evaluation.total);
      CHECK(report.after <= report.before);
      CHECK_FALSE(report.status.empty());
      CHECK(report.status != "failure");
      CHECK_FALSE(report.message.empty());
      CHECK(report.evaluations > 0);
    }
    for (std::size_t i = 1; i < r.candidates.size(); ++i) {
      CHECK(r.candidates[i - 1].evaluation.total <= r.candidates[i].evaluation.total);
    }
    const double gain = 1 - best.evaluation.total / best_seed;
    MESSAGE(name << ": best Z " << best_seed << " -> " << best.evaluation.total << " ("
                 << 100 * gain << " % lower), status " << r.reports.front().status << ", "
                 << r.reports.front().evaluations << " evaluations, " << r.seconds << " s");
    if (name == "nlopt:LD_SLSQP" || name == "nlopt:LD_LBFGS") {
      CHECK(best.evaluation.total < best_seed);
    }
  }
}

TEST_CASE("nlopt refiner: the same input gives the same output") {
  const Seeds& seeds = paper_seeds();
  for (const std::string name : {"nlopt:LD_SLSQP", "nlopt:LN_COBYLA", "nlopt:LD_LBFGS"}) {
    CAPTURE(name);
    const RefineResult a = refine(name, seeds.problem, seeds.candidates);
    const RefineResult b = refine(name, seeds.problem, seeds.candidates);
    REQUIRE(a.candidates.size() == b.candidates.size());
    for (std::size_t i = 0; i < a.candidates.size(); ++i) {
      CHECK(a.candidates[i].control_points == b.candidates[i].control_points);
      CHECK(a.reports[i].after == b.reports[i].after);
      CHECK(a.reports[i].status == b.reports[i].status);
      CHECK(a.reports[i].evaluations == b.reports[i].evaluations);
    }
  }
}

TEST_CASE("nlopt refiner: the evaluation and iteration budgets are respected") {
  const Seeds& seeds = paper_seeds();
  for (const std::string& name : nlopt_refiner_names()) {
    CAPTURE(name);
    SUBCASE("evaluations") {
      const RefineResult r = refine(name, seeds.problem, seeds.candidates, RefineBudget{25, 0, 0});
      for (const RefineReport& report : r.reports) {
        CAPTURE(report.status);
        CHECK(report.evaluations <= 25);
        CHECK(report.iterations == report.evaluations);
        CHECK(report.after <= report.before);
      }
    }
    SUBCASE("iterations count objective calls") {
      const RefineResult r = refine(name, seeds.problem, seeds.candidates, RefineBudget{0, 15, 0});
      for (const RefineReport& report : r.reports) CHECK(report.evaluations <= 15);
    }
  }
}

TEST_CASE("nlopt refiner: a 0.05 s time budget stops the run") {
  const Seeds& seeds = paper_seeds();
  // Without tolerances or an evaluation budget only the clock can stop these.
  const std::map<std::string, std::string> endless = {{"xtol_rel", "0"}, {"ftol_rel", "0"}};
  for (const std::string name : {"nlopt:LN_COBYLA", "nlopt:LN_BOBYQA", "nlopt:LD_MMA"}) {
    CAPTURE(name);
    const RefineResult r =
        refine(name, seeds.problem, seeds.candidates, RefineBudget{0, 0, 0.05}, endless);
    for (const RefineReport& report : r.reports) {
      CAPTURE(report.message);
      CHECK((report.status == "maxtime" || report.status == "forced_stop"));
      // (How far past the limit it ran is measured by the benchmarks, not asserted here.)
      CHECK(report.after <= report.before);
    }
  }
}

TEST_CASE("nlopt refiner: an objective that throws keeps the seed and says so") {
  const Seeds& seeds = paper_seeds();
  check_seeds_kept(with_faulty_term(seeds.problem, true), seeds.candidates,
                   "the objective threw: faulty term refuses on purpose");
}

TEST_CASE("nlopt refiner: an objective that returns NaN keeps the seed and says so") {
  const Seeds& seeds = paper_seeds();
  check_seeds_kept(with_faulty_term(seeds.problem, false), seeds.candidates, "not finite");
}

TEST_CASE("nlopt refiner: SLSQP improves MSPGPP seeds over the shared DEM") {
  SPROUT_SKIP_WITHOUT_SHARED_DEM(dem);
  const auto file =
      std::filesystem::path(SPROUT_SOURCE_DIR) / "examples" / "scenarios" / "paper-dem.json";
  const Seeds seeds = mspgpp_seeds(std::make_shared<const Scenario>(load_scenario_file(file)));
  REQUIRE_FALSE(seeds.candidates.empty());
  const double best_seed = seeds.candidates.front().evaluation.total;
  const RefineResult r = refine("nlopt:LD_SLSQP", seeds.problem, seeds.candidates);
  const Candidate& best = r.candidates.front();
  CHECK(best.evaluation.feasible);
  CHECK(best.evaluation.total <= best_seed);
  for (const RefineReport& report : r.reports) CHECK(report.status != "failure");
  MESSAGE("DEM, SLSQP: best Z " << best_seed << " -> " << best.evaluation.total << ", status "
                                << r.reports.front().status << ": " << r.reports.front().message);
}
