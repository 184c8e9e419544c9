#pragma once
// The pieces of the `sprout` module, one file each, and the handles Python holds: a scenario is
// shared and immutable, an objective shared and mutable (its weights), so that a FlatObjective
// or a plan sees the weights the user set last.
#include <pybind11/pybind11.h>

#include <memory>

#include "sprout/extension/plugin_set.hpp"
#include "sprout/objective/objective.hpp"
#include "sprout/pipeline/planner.hpp"

namespace sprout::python {

namespace py = pybind11;

struct PyScenario {
  std::shared_ptr<const Scenario> scenario;
};

struct PyObjective {
  std::shared_ptr<Objective> objective;
};

// The plugins load_plugin() loaded in this process; objectives made afterwards get their terms,
// plan() their seeders.
PluginSet& module_plugins();

void bind_scenario(py::module_& m);
void bind_objective(py::module_& m);
void bind_flat_objective(py::module_& m);
void bind_plan(py::module_& m);
void bind_scene(py::module_& m);

// A Scenario (with the loaded plugins' terms) or an Objective, as plan() takes either.
std::shared_ptr<Objective> objective_of(const py::object& problem);
// Refuses, before any work, a page whose folder does not exist (InputError "html").
void check_scene_file(const std::string& file);
// plan(html=FILE): the page `sprout plan --html` writes, written whole or not at all.
void write_plan_scene(const std::string& file, const Objective& objective, const PlanResult& result,
                      const std::string& method);

}  // namespace sprout::python
