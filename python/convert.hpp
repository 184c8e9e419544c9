#pragma once
// Conversions between NumPy / Python values and sprout's: paths as (n, 3) float arrays, flat
// vectors as 1-D arrays, JSON documents as dicts and lists. Bad shapes are InputErrors naming the
// argument, which the module raises as sprout.InputError (a ValueError).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <nlohmann/json.hpp>

#include <vector>

#include "sprout/base/types.hpp"

namespace sprout::python {

namespace py = pybind11;
using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// An (n, 3) array (or anything NumPy turns into one) as waypoints. Throws InputError(what, ...)
// for another shape.
Waypoints to_waypoints(const Array& points, const char* what);
py::array_t<double> to_array(const Waypoints& points);

// A 1-D array of exactly `size` values. Throws InputError(what, ...) otherwise.
std::vector<double> to_vector(const Array& x, std::size_t size, const char* what);
py::array_t<double> to_array(const std::vector<double>& x);

// JSON to Python: null -> None, numbers, strings, arrays -> lists, objects -> dicts.
py::object to_python(const nlohmann::json& value);
// Python to JSON, through the json module (so anything json.dumps takes).
nlohmann::json to_json(const py::handle& value);

}  // namespace sprout::python
