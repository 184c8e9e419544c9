// sprout.plan (the pipeline of `sprout plan`: plan_path, then plan_result_to_json), the seeder and
// refiner names, and load_plugin.
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "convert.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/pipeline/planner.hpp"
#include "sprout/plugins/builtin_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/report/plan_json.hpp"

namespace sprout::python {
namespace {

struct PlanArguments {
  std::string seeder, refiner;
  std::uint64_t seed;
  std::size_t iterations, evaluations, candidates, control_points;
  int degree;
  double time_limit;
  std::size_t refine_evaluations;
  double refine_time_limit;
  std::size_t threads;
};

// The command line's ranges, named by the keyword argument.
void check(const PlanArguments& a) {
  if (a.iterations < 1 || a.iterations > 10000000) {
    throw InputError("iterations", "must be between 1 and 10000000");
  }
  if (a.candidates < 1 || a.candidates > 100) {
    throw InputError("candidates", "must be between 1 and 100");
  }
  if (a.degree < 1 || a.degree > 7) throw InputError("degree", "must be between 1 and 7");
  if (a.control_points < std::max<std::size_t>(3, static_cast<std::size_t>(a.degree) + 1) ||
      a.control_points > 1000) {
    throw InputError("control_points", "must be between max(3, degree + 1) and 1000");
  }
  if (!(a.time_limit >= 0)) throw InputError("time_limit", "must be >= 0 (0: none)");
  if (!(a.refine_time_limit >= 0)) throw InputError("refine_time_limit", "must be >= 0 (0: none)");
  if (a.threads > kMaxRefineThreads) {
    throw InputError("threads", "must be between 0 (one per core) and 256");
  }
}

// {name: value} into a component's named options; a bool is on/off, a number its text.
void assign(OptionValues& values, const std::optional<py::dict>& options, const char* field) {
  if (!options) return;
  for (const auto& [key, value] : *options) {
    const std::string name = py::cast<std::string>(key);
    std::string text;
    if (py::isinstance<py::bool_>(value)) {
      text = value.cast<bool>() ? "true" : "false";
    } else {
      text = py::cast<std::string>(py::str(value));
    }
    try {
      values.set(name, text);
    } catch (const InputError& e) {
      throw InputError(std::string(field) + "." + name, e.problem());
    }
  }
}

SeederRegistry seeder_registry() {
  SeederRegistry registry = builtin_seeder_registry();
  module_plugins().add_seeders_to(registry);
  return registry;
}

std::shared_ptr<Objective> objective_of(const py::object& problem) {
  if (py::isinstance<PyObjective>(problem)) return problem.cast<const PyObjective&>().objective;
  if (py::isinstance<PyScenario>(problem)) {
    auto objective = std::make_shared<Objective>(problem.cast<const PyScenario&>().scenario);
    module_plugins().add_terms_to(*objective);
    return objective;
  }
  throw InputError("problem", "must be a sprout.Scenario or a sprout.Objective");
}

py::object plan(const py::object& problem, const PlanArguments& a,
                const std::optional<py::dict>& options,
                const std::optional<py::dict>& refine_options) {
  check(a);
  const SeederRegistry seeders = seeder_registry();
  const RefinerRegistry refiners = builtin_refiner_registry();
  OptionValues seeder_options = seeders.default_options(a.seeder);
  assign(seeder_options, options, "options");
  const bool refining = a.refiner != "none";
  const std::string refiner = refiner_name(a.refiner);  // "nlopt" alone is SLSQP, as in the CLI
  OptionValues refiner_options = refining ? refiners.default_options(refiner) : OptionValues{};
  if (!refining && refine_options && !refine_options->empty()) {
    throw InputError("refine_options", "need a refiner (refiner is 'none')");
  }
  assign(refiner_options, refine_options, "refine_options");

  const Problem p{objective_of(problem), {a.control_points, a.degree}};
  const auto seeder = seeders.create(a.seeder, seeder_options);
  const auto refine = refining ? refiners.create(refiner, refiner_options) : nullptr;
  PlanRequest request;
  request.seeding = {a.seed, {a.iterations, a.evaluations, 0}, a.candidates};
  request.refine_budget = {a.refine_evaluations, 0, a.refine_time_limit};
  request.time_limit = a.time_limit;
  request.threads = a.threads;
  PlanResult result;
  {
    // Planning takes seconds and touches no Python object: other Python threads may run.
    py::gil_scoped_release release;
    result = plan_path(p, *seeder, refine.get(), request);
  }
  const PlanLabels labels{p.scenario().name,           a.seeder,
                          refining ? refiner : "none", a.seed,
                          seeder_options.to_json(),    refiner_options.to_json()};
  nlohmann::json report = plan_result_to_json(result, labels);
  nlohmann::json weights = nlohmann::json::object();
  for (const auto& t : p.objective->terms()) weights[t.term->name()] = t.weight;
  report["weights"] = weights;
  return to_python(report);
}

}  // namespace

PluginSet& module_plugins() {
  static PluginSet plugins;
  return plugins;
}

void bind_plan(py::module_& m) {
  m.def(
      "plan",
      [](const py::object& problem, const std::string& seeder, const std::string& refiner,
         std::uint64_t seed, std::size_t iterations, std::size_t evaluations,
         std::size_t candidates, std::size_t control_points, int degree, double time_limit,
         std::size_t refine_evaluations, double refine_time_limit,
         const std::optional<py::dict>& options, const std::optional<py::dict>& refine_options,
         std::size_t threads) {
        return plan(problem,
                    {seeder, refiner, seed, iterations, evaluations, candidates, control_points,
                     degree, time_limit, refine_evaluations, refine_time_limit, threads},
                    options, refine_options);
      },
      py::arg("problem"), py::arg("seeder") = "mspgpp", py::arg("refiner") = "nlopt",
      py::arg("seed") = 1, py::arg("iterations") = 200, py::arg("evaluations") = 0,
      py::arg("candidates") = 5, py::arg("control_points") = 12, py::arg("degree") = 3,
      py::arg("time_limit") = 0.0, py::arg("refine_evaluations") = 2000,
      py::arg("refine_time_limit") = 0.0, py::arg("options") = py::none(),
      py::arg("refine_options") = py::none(), py::arg("threads") = 0,
      "Plan as `sprout plan` does (seed, refine, accept by exact Z, one time limit) on a "
      "Scenario or an Objective (for your own weights); returns the result JSON as a dict. "
      "threads: threads of the seeding and candidates refined at once (0: one per core); the "
      "result is the same for any");
  m.def(
      "seeders", [] { return seeder_registry().names(); },
      "The seeder names plan() takes (the built-in ones, then those of loaded plugins)");
  m.def(
      "refiners",
      [] {
        std::vector<std::string> names{"none", "nlopt"};
        for (const auto& n : builtin_refiner_registry().names()) names.push_back(n);
        return names;
      },
      "The refiner names plan() takes");
  m.def(
      "load_plugin",
      [](const std::string& file) {
        PluginSet& plugins = module_plugins();
        plugins.load(file);
        for (const auto& p : plugins.plugins()) {
          if (p.file == file) {
            return py::dict(py::arg("file") = p.file, py::arg("name") = p.name,
                            py::arg("cost_terms") = p.terms, py::arg("seeders") = p.seeders);
          }
        }
        // The same library under another name was loaded before: nothing new to report.
        return py::dict(py::arg("file") = file, py::arg("name") = py::none(),
                        py::arg("cost_terms") = py::list(), py::arg("seeders") = py::list());
      },
      py::arg("file"),
      "Load a sprout plugin (shared library): objectives made afterwards get its cost terms, "
      "plan() its seeders");
}

}  // namespace sprout::python
