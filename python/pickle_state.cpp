#include "pickle_state.hpp"

#include <pybind11/stl.h>

#include <filesystem>
#include <string>

#include "convert.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/scenario_io.hpp"

namespace sprout::python {
namespace {

// The layout of the states below; a state of another layout is refused, not misread.
constexpr int kStateVersion = 1;

// Files are named relative to the folder the scenario was loaded from; written absolute, they are
// found by a process in any folder.
std::string absolute_file(const std::string& file) {
  return std::filesystem::absolute(file).lexically_normal().string();
}

void check_state(const py::tuple& state, std::size_t size, const char* what) {
  const bool versioned = state.size() == size && py::isinstance<py::int_>(state[0]);
  if (!versioned || py::cast<int>(state[0]) != kStateVersion) {
    throw InputError(
        "pickle", std::string("not the state of a ") + what + " pickled by this version of sprout");
  }
}

const LoadedPlugin* plugin_of_term(const std::string& term) {
  for (const auto& plugin : module_plugins().plugins()) {
    for (const auto& name : plugin.terms) {
      if (name == term) return &plugin;
    }
  }
  return nullptr;
}

bool is_standard_term(const std::string& name) {
  for (const char* standard : {"length", "altitude", "threat", "maneuver"}) {
    if (name == standard) return true;
  }
  return false;
}

std::shared_ptr<const CostTerm> loaded_term(const std::string& name) {
  for (const auto& t : module_plugins().terms()) {
    if (t.term->name() == name) return t.term;
  }
  throw InputError("pickle", "the cost term '" + name + "' came from a plugin, but none loaded");
}

}  // namespace

py::tuple scenario_state(const PyScenario& s) {
  nlohmann::json document = scenario_to_json(*s.scenario);
  if (document.contains("terrain") && document["terrain"].value("type", "") == "dem") {
    document["terrain"]["file"] = absolute_file(document["terrain"]["file"].get<std::string>());
  }
  if (document.contains("plugins")) {
    for (auto& file : document["plugins"]) file = absolute_file(file.get<std::string>());
  }
  return py::make_tuple(kStateVersion, document.dump());
}

PyScenario scenario_from_state(const py::tuple& state) {
  check_state(state, 2, "sprout.Scenario");
  const auto document = nlohmann::json::parse(py::cast<std::string>(state[1]));
  return {std::make_shared<const Scenario>(parse_scenario(document, "."))};
}

py::tuple objective_state(const PyObjective& o) {
  py::list terms;
  for (const auto& t : o.objective->terms()) {
    const std::string name = t.term->name();
    py::object file = py::none();
    if (!is_standard_term(name)) {
      const LoadedPlugin* plugin = plugin_of_term(name);
      if (!plugin) {
        throw py::type_error("cannot pickle sprout.Objective: its cost term '" + name +
                             "' comes from no plugin file, so another process could not make it");
      }
      const std::string absolute = absolute_file(plugin->file);
      if (!std::filesystem::exists(absolute)) {
        throw py::type_error("cannot pickle sprout.Objective: its cost term '" + name +
                             "' comes from the plugin '" + plugin->file +
                             "', which no longer exists there, so another process could not "
                             "load it");
      }
      file = py::str(absolute);
    }
    terms.append(py::make_tuple(name, t.weight, file));
  }
  return py::make_tuple(kStateVersion, scenario_state(PyScenario{o.objective->scenario_ptr()}),
                        terms);
}

PyObjective objective_from_state(const py::tuple& state) {
  check_state(state, 3, "sprout.Objective");
  const PyScenario scenario = scenario_from_state(state[1].cast<py::tuple>());
  module_plugins().load_for(*scenario.scenario);
  // The terms the pickled objective had, in its order and no others: a plugin this process loaded
  // besides does not change what the objective computes.
  auto objective = std::make_shared<Objective>(scenario.scenario);
  for (const auto& item : state[2]) {
    const auto term = item.cast<py::tuple>();
    const auto name = py::cast<std::string>(term[0]);
    const auto weight = py::cast<double>(term[1]);
    if (!term[2].is_none()) {
      module_plugins().load(py::cast<std::string>(term[2]));
      objective->add_term(loaded_term(name), weight);
    }
    objective->set_weight(name, weight);
  }
  return {objective};
}

}  // namespace sprout::python
