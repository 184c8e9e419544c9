// sprout.Objective: the exact Z with its breakdown, the smooth surrogate with its gradient over
// the waypoints, and the weights b_i.
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "convert.hpp"
#include "evaluation_dict.hpp"
#include "pickle_state.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/path_io.hpp"

namespace sprout::python {
namespace {

// A path checked as `sprout eval --path` checks it, by the same library functions and so in the
// same words: from the start to the target, and a bounded number of check nodes.
Waypoints path_argument(const Objective& objective, const Array& path) {
  Waypoints p = to_waypoints(path, "path");
  if (p.size() < 2) throw InputError("path", "needs at least 2 waypoints");
  require_endpoints(objective.scenario(), p);
  require_check_node_budget(objective.scenario(), p);
  return p;
}

PyObjective make(const PyScenario& scenario, std::optional<py::dict> weights) {
  module_plugins().load_for(*scenario.scenario);
  PyObjective o{std::make_shared<Objective>(scenario.scenario)};
  module_plugins().add_terms_to(*o.objective);
  if (weights) {
    for (const auto& [name, weight] : *weights) {
      o.objective->set_weight(py::cast<std::string>(name), py::cast<double>(weight));
    }
  }
  return o;
}

py::dict weights(const Objective& objective) {
  py::dict d;
  for (const auto& t : objective.terms()) d[py::str(t.term->name())] = t.weight;
  return d;
}

}  // namespace

void bind_objective(py::module_& m) {
  py::class_<PyObjective>(m, "Objective",
                          "Z = sum of b_i Z_i over the scenario's cost terms (paper eq. 12)")
      .def(py::init(&make), py::arg("scenario"), py::arg("weights") = py::none(),
           "Z1..Z4 with the scenario's weights (and the terms of loaded plugins); weights: "
           "{name: b} to change some")
      .def(
          "evaluate",
          [](const PyObjective& o, const Array& path) {
            return evaluation_dict(o.objective->evaluate(path_argument(*o.objective, path)));
          },
          py::arg("path"),
          "The exact evaluation of an (n, 3) path: total (inf when infeasible), feasible, terms, "
          "weights, cost, safety, infeasible (as `sprout eval` reports it). A path that does not "
          "run from the start to the target is refused (InputError), as by `sprout eval`")
      .def(
          "total",
          [](const PyObjective& o, const Array& path) {
            return o.objective->total(path_argument(*o.objective, path));
          },
          py::arg("path"), "The exact Z alone (inf when infeasible)")
      .def(
          "surrogate",
          [](const PyObjective& o, const Array& path) {
            Waypoints grad;
            const double z = o.objective->surrogate(path_argument(*o.objective, path), &grad);
            return py::make_tuple(z, to_array(grad));
          },
          py::arg("path"),
          "(value, gradient): the smooth surrogate and its (n, 3) gradient in the waypoints")
      .def(
          "set_weight",
          [](PyObjective& o, const std::string& name, double w) {
            o.objective->set_weight(name, w);
          },
          py::arg("name"), py::arg("weight"))
      .def(
          "weight",
          [](const PyObjective& o, const std::string& name) { return o.objective->weight(name); },
          py::arg("name"))
      .def_property_readonly("weights", [](const PyObjective& o) { return weights(*o.objective); })
      .def_property_readonly("term_names",
                             [](const PyObjective& o) {
                               std::vector<std::string> names;
                               for (const auto& t : o.objective->terms())
                                 names.push_back(t.term->name());
                               return names;
                             })
      .def_property_readonly(
          "scenario", [](const PyObjective& o) { return PyScenario{o.objective->scenario_ptr()}; })
      .def(py::pickle(&objective_state, &objective_from_state))
      .def("__repr__", [](const PyObjective& o) {
        return "<sprout.Objective on '" + o.objective->scenario().name + "', " +
               std::to_string(o.objective->terms().size()) + " terms>";
      });
}

}  // namespace sprout::python
