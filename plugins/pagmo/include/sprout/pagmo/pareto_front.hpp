#pragma once
// The Pareto front of the cost terms (Z1 length, Z2 altitude, Z3 threat, Z4 maneuver) over
// feasible paths, found by pagmo's NSGA-II or MOEA/D on the multi_objective_penalty form of the
// path problem (path_problem.hpp). `sprout pareto` writes it (docs/pagmo.md). Includes no pagmo
// header, so the command line can call it.
#include <cstdint>
#include <string>
#include <vector>

#include "sprout/base/run_control.hpp"
#include "sprout/pipeline/seeder.hpp"

namespace sprout::pagmo_adapter {

struct ParetoRequest {
  std::string algorithm = "nsga2";  // or "moead"
  std::size_t population = 64;      // NSGA-II: a multiple of 4; both: at least 8
  std::size_t generations = 100;    // each evaluates `population` paths
  std::uint64_t seed = 1;
  bool uniform_init = false;  // pagmo's uniform start instead of sprout's smooth detours
};

struct ParetoMember {
  std::vector<double> objectives;  // Z_1..Z_T, unweighted, exact
  Waypoints path, control_points;
  Evaluation evaluation;  // exact; evaluation.total is Z with the objective's weights
};

struct ParetoResult {
  std::vector<std::string> objective_names;  // the terms, in the objective's order
  std::vector<double> weights;               // b_1..b_T of the objective
  // Feasible by the exact evaluation and non-dominated among the final population's feasible
  // members, duplicates removed, by increasing Z_1.
  std::vector<ParetoMember> front;
  std::size_t weighted_optimum = 0;  // index into front of the least sum b_i Z_i (when not empty)
  std::size_t evaluations = 0;       // fitness evaluations, initial population included
  std::size_t feasible_in_population = 0, population = 0;
  std::size_t generations = 0;  // run: the request's, or fewer when a stop request cut it short
  bool interrupted = false;     // a stop request ended the run; the front is of its last population
  double seconds = 0;
};

// Throws InputError naming --algorithm, --population or --generations when the request is one
// the algorithm refuses.
void check_pareto_request(const ParetoRequest& request);
// check_pareto_request, then the run, one generation at a time: after each, `control` (when given)
// hears stage "pareto", generation g of G and the least Z of the population's feasible members,
// and a stop request ends the run with the front of the population reached. Deterministic in
// (problem, request) for runs that are not stopped.
ParetoResult pareto_front(const Problem& problem, const ParetoRequest& request,
                          RunControl* control = nullptr);
// Index into result.front of the least sum_i weights_i Z_i (weights: one per objective).
std::size_t weighted_optimum(const ParetoResult& result, const std::vector<double>& weights);

}  // namespace sprout::pagmo_adapter
