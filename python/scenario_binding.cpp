// sprout.Scenario, load_scenario, scenario_from_dict, builtin_scenarios.
#include <pybind11/stl.h>

#include <optional>

#include "bindings.hpp"
#include "convert.hpp"
#include "pickle_state.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/io/path_io.hpp"
#include "sprout/io/scenario_io.hpp"

namespace sprout::python {
namespace {

PyScenario with_samples(Scenario s, std::optional<std::size_t> samples) {
  if (samples) override_samples(s, *samples);
  return {std::make_shared<const Scenario>(std::move(s))};
}

using Coordinates = py::array_t<double, py::array::forcecast>;

// ground()'s x or y: a number or anything NumPy makes an array of numbers of.
Coordinates coordinates(const py::object& value, const char* name) {
  try {
    return value.cast<Coordinates>();
  } catch (const std::exception&) {  // NumPy's ValueError, or pybind11's cast_error
    throw InputError(name, "must be a number or an array of numbers, got " +
                               py::cast<std::string>(py::repr(value)));
  }
}

// As NumPy broadcasts them; the message names both shapes (vectorize's own is a RuntimeError).
void require_broadcastable(const Coordinates& x, const Coordinates& y) {
  try {
    py::module_::import("numpy").attr("broadcast_shapes")(x.attr("shape"), y.attr("shape"));
  } catch (const py::error_already_set&) {
    throw InputError("x, y", "shapes " + py::cast<std::string>(py::str(x.attr("shape"))) + " and " +
                                 py::cast<std::string>(py::str(y.attr("shape"))) +
                                 " do not broadcast together");
  }
}

py::array_t<double> point(const Vec3& p) {
  return to_array(std::vector<double>{p.x(), p.y(), p.z()});
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<PyScenario>(m, "Scenario", "A validated planning scenario (docs/scenario-format.md)")
      .def_property_readonly("name", [](const PyScenario& s) { return s.scenario->name; })
      .def_property_readonly("start", [](const PyScenario& s) { return point(s.scenario->start); })
      .def_property_readonly("target",
                             [](const PyScenario& s) { return point(s.scenario->target); })
      .def_property_readonly(
          "bounds",
          [](const PyScenario& s) {
            return py::make_tuple(point(s.scenario->bounds.min), point(s.scenario->bounds.max));
          },
          "(lower, upper) corners of the box, m")
      .def_property_readonly(
          "samples", [](const PyScenario& s) { return s.scenario->evaluation.samples; },
          "waypoints N of a path (evaluation.samples)")
      .def(
          "straight_path",
          [](const PyScenario& s, std::optional<std::size_t> count) {
            return to_array(
                straight_path(*s.scenario, count.value_or(s.scenario->evaluation.samples)));
          },
          py::arg("count") = py::none(), "The straight start-target line as an (n, 3) array")
      .def(
          "ground",
          [](const PyScenario& s, const py::object& x, const py::object& y) {
            // Vectorised: NumPy arrays of x and y (broadcast together) give an array of that
            // shape, scalars a float, so that a whole grid is one call, not a Python loop.
            const Coordinates at_x = coordinates(x, "x"), at_y = coordinates(y, "y");
            require_broadcastable(at_x, at_y);
            const Scenario& scenario = *s.scenario;
            auto height = py::vectorize(
                [&scenario](double east, double north) { return scenario.ground(east, north); });
            return height(at_x, at_y);
          },
          py::arg("x"), py::arg("y"),
          "Terrain height under (x, y), m (0 without terrain); x and y may be NumPy arrays "
          "(broadcast together, the answer of their shape) or scalars (a float)")
      .def(
          "absolute_path",
          [](const PyScenario& s, const Array& path) {
            Waypoints p = to_waypoints(path, "path");
            agl_to_absolute(*s.scenario, p);
            return to_array(p);
          },
          py::arg("path"),
          "An (n, 3) path whose z are heights above the terrain, with z made absolute (z + "
          "ground(x, y), the cost model's terrain lookup; sprout eval --agl)")
      .def(
          "to_dict", [](const PyScenario& s) { return to_python(scenario_to_json(*s.scenario)); },
          "The complete scenario document, defaults written out")
      .def(py::pickle(&scenario_state, &scenario_from_state))
      .def("__repr__", [](const PyScenario& s) {
        return "<sprout.Scenario '" + s.scenario->name + "', " +
               std::to_string(s.scenario->threats.size()) + " threats>";
      });

  m.def(
      "load_scenario",
      [](const std::string& file_or_name, std::optional<std::size_t> samples) {
        return with_samples(resolve_scenario(file_or_name), samples);
      },
      py::arg("file_or_name"), py::arg("samples") = py::none(),
      "A scenario file, or the name of a built-in scenario ('paper'); samples overrides N");
  m.def(
      "scenario_from_dict",
      [](const py::dict& document, const std::string& base_dir,
         std::optional<std::size_t> samples) {
        return with_samples(parse_scenario(to_json(document), base_dir), samples);
      },
      py::arg("document"), py::arg("base_dir") = ".", py::arg("samples") = py::none(),
      "A scenario from its JSON document as a dict; terrain files resolve against base_dir");
  m.def("builtin_scenarios", &builtin_scenario_names, "The names of the built-in scenarios");
}

}  // namespace sprout::python
