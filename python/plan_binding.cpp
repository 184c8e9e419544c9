// sprout.plan (the pipeline of `sprout plan`: set up by the library's PlanSetup, plan_path, then
// the library's report), the seeder and refiner names, and load_plugin.
#include <pybind11/stl.h>

#include <chrono>
#include <optional>

#include "bindings.hpp"
#include "convert.hpp"
#include "library_words.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/base/run_control.hpp"
#include "sprout/base/watched_work.hpp"
#include "sprout/pipeline/plan_setup.hpp"
#include "sprout/plugins/offered_seeders.hpp"
#include "sprout/refine/builtin_refiners.hpp"
#include "sprout/report/plan_report.hpp"

namespace sprout::python {
namespace {

// {name: value} as option settings of `target`; a bool is on/off, a number its text.
void add_settings(PlanSetup& setup, OptionSetting::Target target,
                  const std::optional<py::dict>& options) {
  if (!options) return;
  for (const auto& [key, value] : *options) {
    std::string text;
    if (py::isinstance<py::bool_>(value)) {
      text = value.cast<bool>() ? "true" : "false";
    } else {
      text = py::cast<std::string>(py::str(value));
    }
    setup.options.push_back({target, py::cast<std::string>(key), text, ""});
  }
}

// As the command line offers them, through the same set-up: sprout's own, pagmo's where built,
// then the plugins'. With `seeder` named, pagmo loads only when it is not one of sprout's own,
// and a pagmo:* seeder in a build without pagmo is refused saying so.
SeederRegistry seeder_registry() {
  return offered_seeders(module_plugins());
}
SeederRegistry seeder_registry(const std::string& seeder) {
  return offered_seeders(module_plugins(), {seeder});
}

py::dict progress_dict(const Progress& p, double elapsed) {
  return py::dict(py::arg("stage") = p.stage, py::arg("step") = p.step, py::arg("steps") = p.steps,
                  py::arg("best") = p.best, py::arg("elapsed") = elapsed);
}

// Runs the plan on a thread of its own while this one, holding the GIL between waits of 0.1 s,
// runs Python's signal handlers (so that Ctrl-C's KeyboardInterrupt asks the plan to stop) and
// calls `progress` with the latest news. A KeyboardInterrupt, from the signal or raised by the
// callback, ends the plan early and the best path so far is returned (marked interrupted); any
// other exception the callback raises stops the plan too and is raised once it has ended.
PlanResult watched_plan(const Problem& problem, const PlanAssembly& built,
                        const std::optional<py::function>& progress) {
  RunControl control;
  PlanRequest request = built.request;
  request.control = &control;
  PlanResult result;
  std::optional<py::error_already_set> callback_error;
  const auto started = std::chrono::steady_clock::now();
  std::size_t reports_seen = 0;
  const auto call_progress = [&] {
    std::size_t reports = 0;
    const Progress p = control.latest(&reports);
    if (!progress || reports == reports_seen || callback_error) return;
    reports_seen = reports;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    try {
      (*progress)(progress_dict(p, elapsed));
    } catch (py::error_already_set& e) {
      control.request_stop();
      if (!e.matches(PyExc_KeyboardInterrupt)) callback_error.emplace(std::move(e));
    }
  };
  WatchedWork running(
      [&] { result = plan_path(problem, *built.seeder, built.refiner.get(), request); });
  for (;;) {
    bool ended = false;
    {
      py::gil_scoped_release release;  // the plan touches no Python object
      ended = running.wait_for(std::chrono::milliseconds(100));
    }
    if (ended) break;
    if (PyErr_CheckSignals() != 0) {  // a handler raised, e.g. KeyboardInterrupt for Ctrl-C
      control.request_stop();
      if (PyErr_ExceptionMatches(PyExc_KeyboardInterrupt)) {
        PyErr_Clear();
      } else if (!callback_error) {
        callback_error.emplace();  // takes the raised exception
      } else {
        PyErr_Clear();
      }
    }
    call_progress();
  }
  call_progress();   // the last news
  running.finish();  // rethrows what the plan threw
  if (callback_error) throw std::move(*callback_error);
  return result;
}

}  // namespace

std::shared_ptr<Objective> objective_of(const py::object& problem) {
  if (py::isinstance<PyObjective>(problem)) return problem.cast<const PyObjective&>().objective;
  if (py::isinstance<PyScenario>(problem)) {
    const auto& scenario = problem.cast<const PyScenario&>().scenario;
    module_plugins().load_for(*scenario);
    auto objective = std::make_shared<Objective>(scenario);
    module_plugins().add_terms_to(*objective);
    return objective;
  }
  throw InputError("problem", "must be a sprout.Scenario or a sprout.Objective");
}

namespace {

py::object plan(const py::object& problem, PlanSetup setup, const std::optional<py::dict>& options,
                const std::optional<py::dict>& refine_options, const std::string& html,
                const std::optional<py::function>& progress) {
  add_settings(setup, OptionSetting::Target::seeder, options);
  add_settings(setup, OptionSetting::Target::refiner, refine_options);
  in_python_words([&] { setup.validate(); });
  if (!html.empty()) check_scene_file(html);
  const PlanAssembly built = in_python_words(
      [&] { return build_plan(setup, seeder_registry(setup.seeder), builtin_refiner_registry()); });

  const Problem p{objective_of(problem), built.spline};
  const PlanResult result = watched_plan(p, built, progress);
  const PlanLabels labels = plan_labels(setup, built, p.scenario().name);
  if (!html.empty()) write_plan_scene(html, *p.objective, result, plan_method(labels));
  return to_python(plan_report_json(result, labels, *p.objective));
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
         std::optional<std::size_t> shortcut_evaluations, const std::optional<py::dict>& options,
         const std::optional<py::dict>& refine_options, std::size_t threads,
         const std::string& html, const std::optional<py::function>& progress, double refine_within,
         std::optional<std::size_t> polish_evaluations) {
        PlanSetup setup;
        setup.seeder = seeder;
        setup.refiner = refiner;
        setup.seed = seed;
        setup.iterations = iterations;
        setup.evaluations = evaluations;
        setup.candidates = candidates;
        setup.control_points = control_points;
        setup.degree = degree;
        setup.time_limit = time_limit;
        setup.refine_evaluations = refine_evaluations;
        setup.refine_time_limit = refine_time_limit;
        setup.shortcut_evaluations = shortcut_evaluations;
        setup.refine_within = refine_within;
        setup.polish_evaluations = polish_evaluations;
        setup.threads = threads;
        return plan(problem, std::move(setup), options, refine_options, html, progress);
      },
      py::arg("problem"), py::arg("seeder") = "mspgpp", py::arg("refiner") = "nlopt",
      py::arg("seed") = 1, py::arg("iterations") = 200, py::arg("evaluations") = 0,
      py::arg("candidates") = 5, py::arg("control_points") = 12, py::arg("degree") = 3,
      py::arg("time_limit") = 0.0, py::arg("refine_evaluations") = 2000,
      py::arg("refine_time_limit") = 0.0, py::arg("shortcut_evaluations") = py::none(),
      py::arg("options") = py::none(), py::arg("refine_options") = py::none(),
      py::arg("threads") = 0, py::arg("html") = "", py::arg("progress") = py::none(),
      py::arg("refine_within") = kDefaultRefineWithin, py::arg("polish_evaluations") = py::none(),
      "Plan as `sprout plan` does (seed, refine, accept by exact Z, one time limit) on a "
      "Scenario or an Objective (for your own weights); returns the result JSON as a dict. "
      "threads: threads of the seeding and candidates refined at once (0: one per core); the "
      "result is the same for any. html: also write the 3-D page of the plan to this file (as "
      "`sprout plan --html`). progress: called about ten times a second with a dict (stage, step, "
      "steps, best, elapsed) while the plan runs. Ctrl-C (KeyboardInterrupt) stops the plan "
      "within a fraction of a second and returns the best path so far, with "
      "result['interrupted'] True");
  m.def(
      "seeders", [] { return seeder_registry().names(); },
      "The seeder names plan() takes (the built-in ones, pagmo's where built, then those of "
      "loaded plugins)");
  m.def(
      "refiners",
      [] {
        std::vector<std::string> names = refiner_aliases();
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
