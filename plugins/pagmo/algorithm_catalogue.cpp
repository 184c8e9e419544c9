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
#include "sprout/pipeline/option_table.hpp"

namespace sprout::pagmo_adapter {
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

// An entry whose options are declared on P: the options are the table's, and make() builds the
// algorithm from the P they set.
template <class P>
AlgorithmEntry declared(AlgorithmEntry entry, const OptionTable<P>& table,
                        pagmo::algorithm (*make)(const P&, const AlgorithmRun&)) {
  entry.options = table.specs();
  entry.make = [table, make](const OptionValues& o, const AlgorithmRun& run) {
    return make(table.apply(o), run);
  };
  return entry;
}

struct CmaesParams {
  double sigma0 = 0.1;
};

AlgorithmEntry cmaes_entry() {
  return declared<CmaesParams>(
      {"cmaes",
       "pagmo's CMA-ES (Hansen 2006) over the B-spline control points, ranked by Z "
       "(infeasible: offset + surrogate)",
       Form::penalty,
       Stepping::per_generation,
       1,
       5,
       {},
       {}},
      OptionTable<CmaesParams>().real(
          "sigma0", &CmaesParams::sigma0, 1e-4, 1,
          "initial step size, fraction of the box width per coordinate (pagmo: 0.5)"),
      [](const CmaesParams& p, const AlgorithmRun& run) {
        return pagmo::algorithm(pagmo::cmaes(run.generations, -1, -1, -1, -1, p.sigma0,
                                             kNoTolerance, kNoTolerance, /*memory=*/true,
                                             /*force_bounds=*/true, run.seed));
      });
}

struct XnesParams {
  double sigma0 = 0.01;
};

AlgorithmEntry xnes_entry() {
  return declared<XnesParams>(
      {"xnes",
       "pagmo's exponential natural evolution strategy (Glasmachers 2010), ranked by Z",
       Form::penalty,
       Stepping::per_generation,
       1,
       5,
       {},
       {}},
      OptionTable<XnesParams>().real(
          "sigma0", &XnesParams::sigma0, 1e-4, 1,
          "initial search width, fraction of the box width per coordinate (pagmo: 0.5)"),
      [](const XnesParams& p, const AlgorithmRun& run) {
        return pagmo::algorithm(pagmo::xnes(run.generations, -1, -1, -1, p.sigma0, kNoTolerance,
                                            kNoTolerance, /*memory=*/true,
                                            /*force_bounds=*/true, run.seed));
      });
}

struct DeParams {
  double F = 0.8, CR = 0.9;
  unsigned variant = 2;
};

AlgorithmEntry de_entry() {
  return declared<DeParams>(
      {"de",
       "pagmo's differential evolution (Storn & Price 1997), ranked by Z",
       Form::penalty,
       Stepping::per_generation,
       1,
       5,
       {},
       {}},
      OptionTable<DeParams>()
          .real("F", &DeParams::F, 0, 2, "weight of the difference vector")
          .real("CR", &DeParams::CR, 0, 1, "crossover probability")
          .integer("variant", &DeParams::variant, 1, 10,
                   "mutation variant 1..10 (2: rand/1/exp; pagmo's numbering)"),
      [](const DeParams& p, const AlgorithmRun& run) {
        return pagmo::algorithm(
            pagmo::de(run.generations, p.F, p.CR, p.variant, kNoTolerance, kNoTolerance, run.seed));
      });
}

struct SadeParams {
  unsigned variant = 2, variant_adptv = 1;
};

AlgorithmEntry sade_entry() {
  return declared<SadeParams>(
      {"sade",
       "pagmo's self-adaptive differential evolution (jDE / iDE), ranked by Z",
       Form::penalty,
       Stepping::per_generation,
       1,
       7,
       {},
       {}},
      OptionTable<SadeParams>()
          .integer("variant", &SadeParams::variant, 1, 18,
                   "mutation variant 1..18 (2: rand/1/exp; pagmo's numbering)")
          .integer("variant_adptv", &SadeParams::variant_adptv, 1, 2, "adaptation: 1 jDE, 2 iDE"),
      [](const SadeParams& p, const AlgorithmRun& run) {
        return pagmo::algorithm(pagmo::sade(run.generations, p.variant, p.variant_adptv,
                                            kNoTolerance, kNoTolerance, /*memory=*/true, run.seed));
      });
}

struct De1220Params {
  unsigned variant_adptv = 1;
};

AlgorithmEntry de1220_entry() {
  return declared<De1220Params>(
      {"de1220",
       "pagmo's DE 1220: self-adaptive differential evolution that adapts the variant too",
       Form::penalty,
       Stepping::per_generation,
       1,
       7,
       {},
       {}},
      OptionTable<De1220Params>().integer("variant_adptv", &De1220Params::variant_adptv, 1, 2,
                                          "adaptation: 1 jDE, 2 iDE"),
      [](const De1220Params& p, const AlgorithmRun& run) {
        return pagmo::algorithm(
            pagmo::de1220(run.generations, pagmo::de1220_statics<void>::allowed_variants,
                          p.variant_adptv, kNoTolerance, kNoTolerance, /*memory=*/true, run.seed));
      });
}

struct PsoParams {
  double omega = 0.7298, eta1 = 2.05, eta2 = 2.05;
  double max_vel = 0.02;
  unsigned variant = 5, neighb_type = 2, neighb_param = 4;
};

AlgorithmEntry pso_entry() {
  using P = PsoParams;
  return declared<P>(
      {"pso",
       "pagmo's particle swarm (canonical, constriction coefficient, ring topology), ranked "
       "by Z",
       Form::penalty,
       Stepping::per_generation,
       1,
       2,
       {},
       {}},
      OptionTable<P>()
          .real("omega", &P::omega, 0, 1,
                "constriction coefficient (variant 5) or inertia weight (1-4)")
          .real("eta1", &P::eta1, 0, 4, "pull toward the particle's own best")
          .real("eta2", &P::eta2, 0, 4, "pull toward the best of its neighbourhood")
          .real("max_vel", &P::max_vel, 1e-3, 1,
                "largest step per generation, and initial speed, fraction of the box width "
                "(pagmo: 0.5)")
          .integer("variant", &P::variant, 1, 6,
                   "velocity rule 1..6 (5: canonical with constriction)")
          .integer("neighb_type", &P::neighb_type, 1, 4,
                   "topology: 1 gbest, 2 lbest ring, 3 von Neumann, 4 random")
          .integer("neighb_param", &P::neighb_param, 1, 1000,
                   "neighbours per particle (lbest, random)"),
      [](const P& p, const AlgorithmRun& run) {
        return pagmo::algorithm(pagmo::pso(run.generations, p.omega, p.eta1, p.eta2, p.max_vel,
                                           p.variant, p.neighb_type, p.neighb_param,
                                           /*memory=*/true, run.seed));
      });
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
          [](const OptionValues&, const AlgorithmRun& run) {
            return pagmo::algorithm(pagmo::gwo(run.generations, run.seed));
          }};
}

struct AbcParams {
  unsigned limit = 20;
};

AlgorithmEntry abc_entry() {
  return declared<AbcParams>(
      {"abc",
       "pagmo's artificial bee colony (Karaboga & Basturk 2007), ranked by Z; one generation "
       "is 2 x population evaluations",
       Form::penalty,
       Stepping::whole_run,
       2,
       2,
       {},
       {}},
      OptionTable<AbcParams>().integer(
          "limit", &AbcParams::limit, 1, 100000,
          "trials without improvement before a food source is abandoned"),
      [](const AbcParams& p, const AlgorithmRun& run) {
        return pagmo::algorithm(pagmo::bee_colony(run.generations, p.limit, run.seed));
      });
}

struct SgaParams {
  double cr = 0.9, m = 0.02, param_m = 1;
  unsigned param_s = 2;
};

AlgorithmEntry sga_entry() {
  using P = SgaParams;
  return declared<P>(
      {"sga",
       "pagmo's simple genetic algorithm (exponential crossover, polynomial mutation, "
       "tournament selection), ranked by Z",
       Form::penalty,
       Stepping::per_generation,
       1,
       2,
       {},
       {}},
      OptionTable<P>()
          .real("cr", &P::cr, 0, 1, "crossover probability")
          .real("m", &P::m, 0, 1, "mutation probability per gene")
          .real("param_m", &P::param_m, 0, 100, "distribution index of the polynomial mutation")
          .integer("param_s", &P::param_s, 1, 1000, "tournament size"),
      [](const P& p, const AlgorithmRun& run) {
        return pagmo::algorithm(pagmo::sga(run.generations, p.cr, 1.0, p.m, p.param_m, p.param_s,
                                           "exponential", "polynomial", "tournament", run.seed));
      });
}

struct GacoParams {
  unsigned ker = 20;
  double q = 1.0, acc = 0.01, focus = 0;
};

AlgorithmEntry gaco_entry() {
  using P = GacoParams;
  return declared<P>(
      {"gaco",
       "pagmo's extended ant colony (GACO) on the CONSTRAINED form: sum b_i Z_i with "
       "threat, terrain and altitude clearance as inequality constraints",
       Form::constrained,
       Stepping::per_generation,
       1,
       2,
       {},
       {}},
      OptionTable<P>()
          .integer("ker", &P::ker, 2, 100000,
                   "solutions kept in the archive (at most the population)")
          .real("q", &P::q, 0, 100, "convergence speed (larger: more exploitation)")
          .real("acc", &P::acc, 0, 1, "accuracy parameter of the search widths")
          .real("focus", &P::focus, 0, 100, "focus on the best (0: none)"),
      [](const P& p, const AlgorithmRun& run) {
        if (p.ker > run.population) {
          throw InputError("options.ker", "must not exceed the population");
        }
        return pagmo::algorithm(pagmo::gaco(run.generations, p.ker, p.q, 0.0, p.acc, 1, 7, kNever,
                                            kNever, p.focus, /*memory=*/true, run.seed));
      });
}

}  // namespace

const std::vector<AlgorithmEntry>& algorithm_catalogue() {
  static const std::vector<AlgorithmEntry> entries = {
      cmaes_entry(), xnes_entry(), de_entry(),  sade_entry(), de1220_entry(),
      pso_entry(),   gwo_entry(),  abc_entry(), sga_entry(),  gaco_entry(),
  };
  return entries;
}

}  // namespace sprout::pagmo_adapter
