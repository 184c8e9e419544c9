// The `sprout` Python module: load a scenario, evaluate paths, the smooth objective and its
// gradient over the flat control-point vector for any Python optimizer, and the planning
// pipeline of `sprout plan`. See docs/python.md.
#include <pybind11/pybind11.h>

#include "bindings.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/base/version.hpp"

PYBIND11_MODULE(sprout, m) {
  namespace py = pybind11;
  m.doc() = "sprout: 3-D UAV path planning over terrain through threat zones";
  m.attr("__version__") = sprout::kVersion;
  // Bad input names its field, as on the command line; a ValueError, so `except ValueError` works.
  py::register_exception<sprout::InputError>(m, "InputError", PyExc_ValueError);
  sprout::python::bind_scenario(m);
  sprout::python::bind_objective(m);
  sprout::python::bind_flat_objective(m);
  sprout::python::bind_plan(m);
  sprout::python::bind_scene(m);
}
