#include "sprout/pagmo/algorithm_catalogue.hpp"

#include <pagmo/algorithms/bee_colony.hpp>
#include <pagmo/algorithms/cmaes.hpp>
#include <pagmo/algorithms/de.hpp>
#include <pagmo/algorithms/de1220.hpp>
#include <pagmo/algorithms/gaco.hpp>
#include <pagmo/algorithms/gwo.hpp>
#include <pagmo/algorithms/pso.hpp>
#include <pagmo/algorithms/sade.hpp>
#include <pagmo/algorithms/sga.hpp>
#include <pagmo/algorithms/xnes.hpp>

#include <limits>

#include "sprout/base/input_error.hpp"

namespace sprout::pagmo_plugin {
namespace {

// Every parameter is pagmo's default except the three step sizes, fractions of the box width:
// sprout starts the population on smooth detours (initial_population.hpp), and a first step of
// half the box (pagmo's CMA-ES and xNES sigma0, PSO's max_vel, which also draws PSO's initial
// velocities) throws that start away. docs/pagmo.md measures both.
//
// pagmo's own stopping tests (population flatness ftol/xtol, GACO's impstop/evalstop) would end a
// one-generation call without evaluating anything, and sprout's budget is the only stop wanted:
// they are switched off.
constexpr double kNoTolerance = 0.0;
constexpr unsigned kNever = std::numeric_limits<unsigned>::max();

unsigned whole(const OptionValues& o, const char* name) {
  return static_cast<unsigned>(o.integer(name));
}

OptionSpec real(const char* name, const char* description, double value, double lo, double hi) {
  return {name, description, OptionKind::real, value, lo, hi};
}
OptionSpec integer(const char* name, const char* description, double value, double lo, double hi) {
  return {name, description, OptionKind::integer, value, lo, hi};
}

AlgorithmEntry cmaes_entry() {
  return {
      "cmaes",
      "pagmo's CMA-ES (Hansen 2006) over the B-spline control points, ranked by Z "
      "(infeasible: offset + surrogate)",
      Form::penalty,
      Stepping::per_generation,
      1,
      5,
      {real("sigma0", "initial step size, fraction of the box width per coordinate (pagmo: 0.5)",
            0.1, 1e-4, 1)},
      [](const OptionValues& o, unsigned gen, unsigned seed) {
        return pagmo::algorithm(pagmo::cmaes(gen, -1, -1, -1, -1, o.real("sigma0"), kNoTolerance,
                                             kNoTolerance, /*memory=*/true,
                                             /*force_bounds=*/true, seed));
      }};
}

AlgorithmEntry xnes_entry() {
  return {
      "xnes",
      "pagmo's exponential natural evolution strategy (Glasmachers 2010), ranked by Z",
      Form::penalty,
      Stepping::per_generation,
      1,
      5,
      {real("sigma0", "initial search width, fraction of the box width per coordinate (pagmo: 0.5)",
            0.01, 1e-4, 1)},
      [](const OptionValues& o, unsigned gen, unsigned seed) {
        return pagmo::algorithm(pagmo::xnes(gen, -1, -1, -1, o.real("sigma0"), kNoTolerance,
                                            kNoTolerance, /*memory=*/true,
                                            /*force_bounds=*/true, seed));
      }};
}

AlgorithmEntry de_entry() {
  return {
      "de",
      "pagmo's differential evolution (Storn & Price 1997), ranked by Z",
      Form::penalty,
      Stepping::per_generation,
      1,
      5,
      {real("F", "weight of the difference vector", 0.8, 0, 2),
       real("CR", "crossover probability", 0.9, 0, 1),
       integer("variant", "mutation variant 1..10 (2: rand/1/exp; pagmo's numbering)", 2, 1, 10)},
      [](const OptionValues& o, unsigned gen, unsigned seed) {
        return pagmo::algorithm(pagmo::de(gen, o.real("F"), o.real("CR"), whole(o, "variant"),
                                          kNoTolerance, kNoTolerance, seed));
      }};
}

AlgorithmEntry sade_entry() {
  return {
      "sade",
      "pagmo's self-adaptive differential evolution (jDE / iDE), ranked by Z",
      Form::penalty,
      Stepping::per_generation,
      1,
      7,
      {integer("variant", "mutation variant 1..18 (2: rand/1/exp; pagmo's numbering)", 2, 1, 18),
       integer("variant_adptv", "adaptation: 1 jDE, 2 iDE", 1, 1, 2)},
      [](const OptionValues& o, unsigned gen, unsigned seed) {
        return pagmo::algorithm(pagmo::sade(gen, whole(o, "variant"), whole(o, "variant_adptv"),
                                            kNoTolerance, kNoTolerance, /*memory=*/true, seed));
      }};
}

AlgorithmEntry de1220_entry() {
  return {"de1220",
          "pagmo's DE 1220: self-adaptive differential evolution that adapts the variant too",
          Form::penalty,
          Stepping::per_generation,
          1,
          7,
          {integer("variant_adptv", "adaptation: 1 jDE, 2 iDE", 1, 1, 2)},
          [](const OptionValues& o, unsigned gen, unsigned seed) {
            return pagmo::algorithm(pagmo::de1220(
                gen, pagmo::de1220_statics<void>::allowed_variants, whole(o, "variant_adptv"),
                kNoTolerance, kNoTolerance, /*memory=*/true, seed));
          }};
}

AlgorithmEntry pso_entry() {
  return {
      "pso",
      "pagmo's particle swarm (canonical, constriction coefficient, ring topology), ranked "
      "by Z",
      Form::penalty,
      Stepping::per_generation,
      1,
      2,
      {real("omega", "constriction coefficient (variant 5) or inertia weight (1-4)", 0.7298, 0, 1),
       real("eta1", "pull toward the particle's own best", 2.05, 0, 4),
       real("eta2", "pull toward the best of its neighbourhood", 2.05, 0, 4),
       real("max_vel",
            "largest step per generation, and initial speed, fraction of the box width (pagmo: "
            "0.5)",
            0.02, 1e-3, 1),
       integer("variant", "velocity rule 1..6 (5: canonical with constriction)", 5, 1, 6),
       integer("neighb_type", "topology: 1 gbest, 2 lbest ring, 3 von Neumann, 4 random", 2, 1, 4),
       integer("neighb_param", "neighbours per particle (lbest, random)", 4, 1, 1000)},
      [](const OptionValues& o, unsigned gen, unsigned seed) {
        return pagmo::algorithm(pagmo::pso(gen, o.real("omega"), o.real("eta1"), o.real("eta2"),
                                           o.real("max_vel"), whole(o, "variant"),
                                           whole(o, "neighb_type"), whole(o, "neighb_param"),
                                           /*memory=*/true, seed));
      }};
}

AlgorithmEntry gwo_entry() {
  return {"gwo",
          "pagmo's Grey Wolf Optimizer (Mirjalili et al. 2014), ranked by Z; a falls from 2 to 0 "
          "over the generations the budget affords",
          Form::penalty,
          Stepping::whole_run,
          1,
          3,
          {},
          [](const OptionValues&, unsigned gen, unsigned seed) {
            return pagmo::algorithm(pagmo::gwo(gen, seed));
          }};
}

AlgorithmEntry abc_entry() {
  return {"abc",
          "pagmo's artificial bee colony (Karaboga & Basturk 2007), ranked by Z; one generation "
          "is 2 x population evaluations",
          Form::penalty,
          Stepping::whole_run,
          2,
          2,
          {integer("limit", "trials without improvement before a food source is abandoned", 20, 1,
                   100000)},
          [](const OptionValues& o, unsigned gen, unsigned seed) {
            return pagmo::algorithm(pagmo::bee_colony(gen, whole(o, "limit"), seed));
          }};
}

AlgorithmEntry sga_entry() {
  return {"sga",
          "pagmo's simple genetic algorithm (exponential crossover, polynomial mutation, "
          "tournament selection), ranked by Z",
          Form::penalty,
          Stepping::per_generation,
          1,
          2,
          {real("cr", "crossover probability", 0.9, 0, 1),
           real("m", "mutation probability per gene", 0.02, 0, 1),
           real("param_m", "distribution index of the polynomial mutation", 1, 0, 100),
           integer("param_s", "tournament size", 2, 1, 1000)},
          [](const OptionValues& o, unsigned gen, unsigned seed) {
            return pagmo::algorithm(pagmo::sga(gen, o.real("cr"), 1.0, o.real("m"),
                                               o.real("param_m"), whole(o, "param_s"),
                                               "exponential", "polynomial", "tournament", seed));
          }};
}

AlgorithmEntry gaco_entry() {
  return {"gaco",
          "pagmo's extended ant colony (GACO) on the CONSTRAINED form: sum b_i Z_i with "
          "threat, terrain and altitude clearance as inequality constraints",
          Form::constrained,
          Stepping::per_generation,
          1,
          2,
          {integer("ker", "solutions kept in the archive (at most the population)", 20, 2, 100000),
           real("q", "convergence speed (larger: more exploitation)", 1.0, 0, 100),
           real("acc", "accuracy parameter of the search widths", 0.01, 0, 1),
           real("focus", "focus on the best (0: none)", 0, 0, 100)},
          [](const OptionValues& o, unsigned gen, unsigned seed) {
            if (o.integer("ker") > o.integer("population")) {
              throw InputError("--set ker", "must not exceed the population");
            }
            return pagmo::algorithm(pagmo::gaco(gen, whole(o, "ker"), o.real("q"), 0.0,
                                                o.real("acc"), 1, 7, kNever, kNever,
                                                o.real("focus"), /*memory=*/true, seed));
          }};
}

}  // namespace

const std::vector<AlgorithmEntry>& algorithm_catalogue() {
  static const std::vector<AlgorithmEntry> entries = {
      cmaes_entry(), xnes_entry(), de_entry(),  sade_entry(), de1220_entry(),
      pso_entry(),   gwo_entry(),  abc_entry(), sga_entry(),  gaco_entry(),
  };
  return entries;
}

}  // namespace sprout::pagmo_plugin
