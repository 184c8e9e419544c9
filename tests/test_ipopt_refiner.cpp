// The Ipopt refiner (refine/ipopt/ipopt_refiner.hpp): on MSPGPP seeds of the paper scenario it
// returns a feasible best cheaper than the seeds, deterministically and silently (stdout carries
// JSON), within a time budget, with a faulty objective (throwing, NaN) ending in the seed kept, and
// from two threads at once (Ipopt's MUMPS is not reentrant: the refiner serialises solves).
#include <doctest/doctest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "faulty_term.hpp"
#include "ipopt/ipopt_formulation.hpp"
#include "ipopt/ipopt_jacobian.hpp"
#include "scenario_fixtures.hpp"
#include "seed_fixtures.hpp"
#include "sprout/io/scenario_io.hpp"
#include "sprout/objective/flat_objective.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "test_support.hpp"

using namespace sprout;
using test::mspgpp_seeds;
using test::paper_seeds;
using test::Seeds;

namespace {

RefineResult refine(const Problem& problem, const std::vector<Candidate>& seeds,
                    const RefineBudget& budget = {},
                    const std::map<std::string, std::string>& settings = {}) {
  const RefinerRegistry registry = builtin_refiner_registry();
  OptionValues options = registry.default_options("ipopt");
  for (const auto& [option, value] : settings) options.set(option, value);
  return registry.create("ipopt", options)->refine(problem, seeds, budget);
}

double best_z(const std::vector<Candidate>& candidates) {
  double z = std::numeric_limits<double>::infinity();
  for (const auto& c : candidates) z = std::min(z, c.evaluation.total);
  return z;
}

// What a call writes to file descriptor 1 (printf, std::cout and Fortran alike). A file, not a
// pipe, so that a chatty library cannot fill the pipe and block.
std::string captured_stdout(const std::function<void()>& body) {
  test::TempDir dir;
  const auto path = dir.file("stdout.txt");
  std::cout.flush();
  std::fflush(stdout);
  const int saved = dup(1);
  REQUIRE(saved >= 0);
  std::FILE* sink = std::fopen(path.c_str(), "w");
  REQUIRE(sink);
  dup2(fileno(sink), 1);
  body();
  std::cout.flush();
  std::fflush(stdout);
  dup2(saved, 1);
  close(saved);
  std::fclose(sink);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

using test::with_faulty_term;

void check_seed_kept(const RefineResult& r, const Candidate& seed) {
  REQUIRE(r.candidates.size() == 1);
  REQUIRE(r.reports.size() == 1);
  const RefineReport& report = r.reports[0];
  CAPTURE(report.status);
  CAPTURE(report.message);
  CHECK_FALSE(report.accepted);
  CHECK(report.status == "failure");
  CHECK(report.message.find("seed kept") != std::string::npos);
  CHECK(report.after == seed.evaluation.total);
  CHECK(r.candidates[0].control_points == seed.control_points);
}

}  // namespace

TEST_CASE("ipopt refiner: is registered with its capabilities and options") {
  const RefinerRegistry registry = builtin_refiner_registry();
  const RefinerInfo& info = registry.info("ipopt");
  CHECK(info.capabilities == std::vector<std::string>{"gradient", "constraints"});
  const OptionValues defaults = registry.default_options("ipopt");
  CHECK(defaults.real("tol") == 1e-6);
  CHECK(defaults.real("margin") == 0.5);
  CHECK(defaults.real("threat_activation") == 60);
  CHECK_FALSE(defaults.flag("maneuver_limits"));
  CHECK(defaults.integer("stall_iterations") == 6);
}

TEST_CASE("ipopt refiner: the sparse constraint Jacobian equals the dense chain rule") {
  const Seeds& seeds = paper_seeds();
  REQUIRE_FALSE(seeds.candidates.empty());
  const Candidate& seed = seeds.candidates.front();
  const Scenario& s = seeds.problem.scenario();
  const FlatObjective flat(seeds.problem.objective, seed.control_points.size());
  for (const bool maneuver : {false, true}) {
    CAPTURE(maneuver);
    ConstraintOptions options;
    options.active_near = seed.path;
    options.threat_activation = 60;
    options.maneuver_limits = maneuver;
    const PathConstraints constraints(s, s.evaluation.samples, options);
    std::vector<std::size_t> all(constraints.size());
    for (std::size_t c = 0; c < all.size(); ++c) all[c] = c;
    const ipopt::SparseConstraintJacobian sparse(constraints, flat.basis(), all);
    const std::vector<double> x = flat.to_vector(seed.control_points);
    const std::size_t n = flat.dimension();

    std::vector<double> values(constraints.size()), dense(constraints.size() * n);
    flat.constraints(constraints, x.data(), values.data(), dense.data());
    std::vector<double> blocks(constraints.jacobian_size());
    constraints.evaluate(flat.path(x.data()), values.data(), blocks.data());
    std::vector<double> nonzeros(sparse.nonzeros());
    sparse.values(blocks.data(), nonzeros.data());

    // Scatter the triplets; every dense non-zero must lie in the pattern (else it would be lost).
    std::vector<double> rebuilt(dense.size(), 0.0);
    std::vector<bool> in_pattern(dense.size(), false);
    for (std::size_t k = 0; k < sparse.nonzeros(); ++k) {
      const auto at = static_cast<std::size_t>(sparse.row_indices()[k]) * n +
                      static_cast<std::size_t>(sparse.column_indices()[k]);
      REQUIRE_FALSE(in_pattern[at]);  // no duplicate entries
      in_pattern[at] = true;
      rebuilt[at] = nonzeros[k];
    }
    std::size_t mismatches = 0;
    for (std::size_t i = 0; i < dense.size(); ++i) {
      if (std::fabs(rebuilt[i] - dense[i]) > 1e-12 * (1 + std::fabs(dense[i]))) ++mismatches;
    }
    CHECK(mismatches == 0);
    // Sparse indeed: a waypoint depends on 4 of the 10 interior control points.
    CHECK(sparse.nonzeros() < dense.size() / 2);

    // A subset of the rows: row r of the matrix is constraint rows[r].
    const std::vector<std::size_t> rows{1, 5, constraints.size() - 1};
    const ipopt::SparseConstraintJacobian part(constraints, flat.basis(), rows);
    std::vector<double> part_values(part.nonzeros());
    part.values(blocks.data(), part_values.data());
    for (std::size_t k = 0; k < part.nonzeros(); ++k) {
      const auto row = rows[static_cast<std::size_t>(part.row_indices()[k])];
      const auto col = static_cast<std::size_t>(part.column_indices()[k]);
      CHECK(part_values[k] == doctest::Approx(dense[row * n + col]).epsilon(1e-12));
    }
  }
}

TEST_CASE("ipopt refiner: an absolute altitude band becomes bounds on the control points' z") {
  const Seeds& seeds = paper_seeds();
  const Candidate& seed = seeds.candidates.front();
  const FlatObjective flat(seeds.problem.objective, seed.control_points.size());
  const Scenario& s = seeds.problem.scenario();
  REQUIRE(s.altitude.reference == AltitudeReference::absolute);
  const PathConstraints constraints(s, s.evaluation.samples);
  const ipopt::Formulation f = ipopt::formulate(flat, constraints);
  std::size_t band_rows = 0;
  for (const auto& c : constraints.info()) {
    band_rows += c.kind == ConstraintKind::altitude_min || c.kind == ConstraintKind::altitude_max;
  }
  CHECK(band_rows == 2 * (s.evaluation.samples - 2));
  CHECK(f.rows.size() == constraints.size() - band_rows);
  for (const std::size_t c : f.rows) {
    CHECK(constraints.info()[c].kind != ConstraintKind::altitude_min);
    CHECK(constraints.info()[c].kind != ConstraintKind::altitude_max);
  }
  REQUIRE(f.lower.size() == flat.dimension());
  for (std::size_t i = 0; i < f.lower.size(); ++i) {
    const int axis = static_cast<int>(i % 3);
    CAPTURE(i);
    CHECK(f.lower[i] == (axis == 2 ? s.altitude.min : s.bounds.min[axis]));
    CHECK(f.upper[i] ==
          (axis == 2 ? std::min(s.altitude.max, s.bounds.max.z()) : s.bounds.max[axis]));
  }

  // Above the terrain the band is not linear in the control points: it stays as rows.
  nlohmann::json doc = builtin_scenario_document("paper");
  doc["altitude"]["reference"] = "terrain";
  doc["altitude"]["min"] = 0;
  const auto above = std::make_shared<const Scenario>(parse_scenario(doc, "."));
  const FlatObjective flat_above(std::make_shared<const Objective>(above),
                                 seed.control_points.size());
  const PathConstraints constraints_above(*above, above->evaluation.samples);
  const ipopt::Formulation g = ipopt::formulate(flat_above, constraints_above);
  CHECK(g.rows.size() == constraints_above.size());
  CHECK(g.lower == flat_above.lower_bounds());
  CHECK(g.upper == flat_above.upper_bounds());
}

TEST_CASE("ipopt refiner: lowers the exact Z of MSPGPP seeds on paper") {
  const Seeds& seeds = paper_seeds();
  REQUIRE(seeds.candidates.size() == 3);
  const RefineResult r = refine(seeds.problem, seeds.candidates);
  REQUIRE(r.candidates.size() == seeds.candidates.size());
  REQUIRE(r.reports.size() == seeds.candidates.size());
  for (std::size_t i = 0; i < r.reports.size(); ++i) {
    const RefineReport& report = r.reports[i];
    CAPTURE(i);
    CAPTURE(report.status);
    CAPTURE(report.message);
    CHECK(report.before == seeds.candidates[i].evaluation.total);
    CHECK(report.after <= report.before);
    // Ipopt seldom meets tol on the piecewise-smooth surrogate: the stall rule ends the run, or
    // the evaluation budget does while it still improves.
    const bool spent = report.status == "stopped_by_callback" &&
                       report.message.find("evaluation budget") != std::string::npos;
    CHECK((report.status == "stalled" || report.status == "success" ||
           report.status == "acceptable" || spent));
    CHECK(report.evaluations > 0);
    CHECK(report.iterations > 0);
    CHECK(report.seconds > 0);
    CHECK_FALSE(report.message.empty());
  }
  for (std::size_t i = 1; i < r.candidates.size(); ++i) {
    CHECK(r.candidates[i - 1].evaluation.total <= r.candidates[i].evaluation.total);
  }
  const Candidate& best = r.candidates.front();
  CHECK(best.evaluation.feasible);
  const double before = best_z(seeds.candidates);
  CHECK(best.evaluation.total < before);
  std::string statuses;
  for (const auto& report : r.reports) statuses += " " + report.status;
  MESSAGE("ipopt on paper: statuses" << statuses);
  MESSAGE("ipopt on paper: best exact Z " << before << " -> " << best.evaluation.total << " ("
                                          << 100 * (before - best.evaluation.total) / before
                                          << " % lower) in " << r.seconds << " s");
}

TEST_CASE("ipopt refiner: the same seeds give the same result") {
  const Seeds& seeds = paper_seeds();
  const RefineResult a = refine(seeds.problem, seeds.candidates);
  const RefineResult b = refine(seeds.problem, seeds.candidates);
  REQUIRE(a.candidates.size() == b.candidates.size());
  for (std::size_t i = 0; i < a.candidates.size(); ++i) {
    CAPTURE(i);
    CHECK(a.candidates[i].control_points == b.candidates[i].control_points);
    CHECK(a.candidates[i].evaluation.total == b.candidates[i].evaluation.total);
    CHECK(a.reports[i].status == b.reports[i].status);
    CHECK(a.reports[i].iterations == b.reports[i].iterations);
    CHECK(a.reports[i].evaluations == b.reports[i].evaluations);
  }
}

TEST_CASE("ipopt refiner: prints nothing on stdout") {
  const Seeds& seeds = paper_seeds();
  RefineResult r;
  const std::string out = captured_stdout([&] { r = refine(seeds.problem, seeds.candidates); });
  CHECK(out.empty());
  if (!out.empty()) MESSAGE("stdout received: " << out.substr(0, 2000));
  CHECK(r.reports.size() == seeds.candidates.size());
  // A failing solve (the objective throws) has its own messages; they stay quiet too.
  const Problem faulty = with_faulty_term(seeds.problem, true);
  const std::string failed = captured_stdout([&] { refine(faulty, {seeds.candidates[0]}); });
  CHECK(failed.empty());
}

TEST_CASE("ipopt refiner: a 0.01 s budget stops early and keeps the seed or a better path") {
  const Seeds& seeds = paper_seeds();
  const RefineResult full = refine(seeds.problem, {seeds.candidates[0]});
  RefineBudget budget;
  budget.seconds = 0.01;
  const RefineResult r = refine(seeds.problem, {seeds.candidates[0]}, budget);
  REQUIRE(r.reports.size() == 1);
  const RefineReport& report = r.reports[0];
  CAPTURE(report.status);
  CAPTURE(report.message);
  CHECK(report.status == "stopped_by_callback");
  CHECK(report.message.find("time budget") != std::string::npos);
  CHECK(report.iterations < full.reports[0].iterations);
  // The status says the clock stopped it; how far past the limit is measured, not asserted.
  const Candidate& kept = r.candidates[0];
  CHECK(kept.evaluation.feasible);
  CHECK(kept.evaluation.total <= seeds.candidates[0].evaluation.total);
  MESSAGE("0.01 s budget: " << report.iterations << " iterations in " << report.seconds << " s, Z "
                            << report.before << " -> " << report.after);
}

TEST_CASE("ipopt refiner: an evaluation budget stops it") {
  const Seeds& seeds = paper_seeds();
  RefineBudget budget;
  budget.evaluations = 10;
  const RefineResult r =
      refine(seeds.problem, {seeds.candidates[0]}, budget, {{"stall_iterations", "0"}});
  const RefineReport& report = r.reports[0];
  CAPTURE(report.message);
  CHECK(report.status == "stopped_by_callback");
  CHECK(report.message.find("evaluation budget") != std::string::npos);
  CHECK(report.evaluations >= 10);
  CHECK(report.evaluations < 40);  // stopped at the first iteration after the budget
  CHECK(r.candidates[0].evaluation.feasible);
}

TEST_CASE("ipopt refiner: an iteration budget ends with max_iter") {
  const Seeds& seeds = paper_seeds();
  RefineBudget budget;
  budget.iterations = 3;
  const RefineResult r = refine(seeds.problem, {seeds.candidates[0]}, budget);
  const RefineReport& report = r.reports[0];
  CAPTURE(report.message);
  CHECK(report.status == "max_iter");
  CHECK(report.iterations == 3);
  CHECK(r.candidates[0].evaluation.feasible);
}

TEST_CASE("ipopt refiner: a surrogate that throws keeps the seed with status failure") {
  const Seeds& seeds = paper_seeds();
  const Problem faulty = with_faulty_term(seeds.problem, true);
  const RefineResult r = refine(faulty, {seeds.candidates[0]});
  check_seed_kept(r, seeds.candidates[0]);
  CHECK(r.reports[0].message.find("faulty term refuses on purpose") != std::string::npos);
}

TEST_CASE("ipopt refiner: a surrogate that returns NaN keeps the seed with status failure") {
  const Seeds& seeds = paper_seeds();
  const Problem faulty = with_faulty_term(seeds.problem, false);
  const RefineResult r = refine(faulty, {seeds.candidates[0]});
  check_seed_kept(r, seeds.candidates[0]);
  CHECK(r.reports[0].message.find("not finite") != std::string::npos);
}

TEST_CASE("ipopt refiner: two threads refining at once do not crash") {
  const Seeds& seeds = paper_seeds();
  const RefineResult alone = refine(seeds.problem, seeds.candidates);
  RefineResult a, b;
  std::thread first([&] { a = refine(seeds.problem, seeds.candidates); });
  std::thread second([&] { b = refine(seeds.problem, seeds.candidates); });
  first.join();
  second.join();
  REQUIRE(a.candidates.size() == alone.candidates.size());
  REQUIRE(b.candidates.size() == alone.candidates.size());
  // Serialised, each solve is the one it would have been alone.
  for (std::size_t i = 0; i < alone.candidates.size(); ++i) {
    CHECK(a.candidates[i].evaluation.total == alone.candidates[i].evaluation.total);
    CHECK(b.candidates[i].evaluation.total == alone.candidates[i].evaluation.total);
  }
}

TEST_CASE("ipopt refiner: lowers the exact Z of MSPGPP seeds on paper-dem") {
  SPROUT_SKIP_WITHOUT_SHARED_DEM(dem);
  const auto file =
      std::filesystem::path(SPROUT_SOURCE_DIR) / "examples" / "scenarios" / "paper-dem.json";
  if (!std::filesystem::exists(file)) {
    MESSAGE("SKIPPED: examples/scenarios/paper-dem.json is absent");
    return;
  }
  const Seeds seeds = mspgpp_seeds(std::make_shared<const Scenario>(load_scenario_file(file)));
  REQUIRE_FALSE(seeds.candidates.empty());
  const RefineResult r = refine(seeds.problem, seeds.candidates);
  REQUIRE(r.reports.size() == seeds.candidates.size());
  for (const auto& report : r.reports) {
    CAPTURE(report.status);
    CAPTURE(report.message);
    CHECK(report.after <= report.before);
  }
  const Candidate& best = r.candidates.front();
  CHECK(best.evaluation.feasible);
  const double before = best_z(seeds.candidates);
  CHECK(best.evaluation.total < before);
  MESSAGE("ipopt on paper-dem: best exact Z " << before << " -> " << best.evaluation.total << " ("
                                              << 100 * (before - best.evaluation.total) / before
                                              << " % lower) in " << r.seconds << " s");
}
