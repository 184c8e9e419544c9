#include "convert.hpp"

#include <string>

#include "sprout/base/input_error.hpp"

namespace sprout::python {
namespace {

std::string shape_of(const Array& a) {
  std::string s = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) s += (i ? ", " : "") + std::to_string(a.shape(i));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

}  // namespace

Waypoints to_waypoints(const Array& points, const char* what) {
  if (points.ndim() != 2 || points.shape(1) != 3) {
    throw InputError(what,
                     "must be an (n, 3) array of x, y, z rows, got shape " + shape_of(points));
  }
  const auto view = points.unchecked<2>();
  Waypoints out(static_cast<std::size_t>(points.shape(0)));
  for (py::ssize_t i = 0; i < points.shape(0); ++i) {
    out[static_cast<std::size_t>(i)] = Vec3(view(i, 0), view(i, 1), view(i, 2));
  }
  return out;
}

py::array_t<double> to_array(const Waypoints& points) {
  py::array_t<double> out({static_cast<py::ssize_t>(points.size()), py::ssize_t{3}});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int k = 0; k < 3; ++k) view(static_cast<py::ssize_t>(i), k) = points[i][k];
  }
  return out;
}

std::vector<double> to_vector(const Array& x, std::size_t size, const char* what) {
  if (x.ndim() != 1 || static_cast<std::size_t>(x.shape(0)) != size) {
    throw InputError(what, "must be a 1-D array of " + std::to_string(size) +
                               " values (the interior control points, x y z each), got shape " +
                               shape_of(x));
  }
  return std::vector<double>(x.data(), x.data() + size);
}

py::array_t<double> to_array(const std::vector<double>& x) {
  py::array_t<double> out(static_cast<py::ssize_t>(x.size()));
  std::copy(x.begin(), x.end(), out.mutable_data());
  return out;
}

py::object to_python(const nlohmann::json& value) {
  using nlohmann::json;
  switch (value.type()) {
    case json::value_t::null:
      return py::none();
    case json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case json::value_t::number_integer:
      return py::int_(value.get<long long>());
    case json::value_t::number_unsigned:
      return py::int_(value.get<unsigned long long>());
    case json::value_t::number_float:
      return py::float_(value.get<double>());
    case json::value_t::string:
      return py::str(value.get<std::string>());
    case json::value_t::array: {
      py::list list;
      for (const auto& item : value) list.append(to_python(item));
      return list;
    }
    case json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = to_python(item);
      return dict;
    }
    default:
      return py::none();  // binary and discarded values never occur in sprout's documents
  }
}

nlohmann::json to_json(const py::handle& value) {
  const std::string text = py::module_::import("json").attr("dumps")(value).cast<std::string>();
  return nlohmann::json::parse(text);
}

}  // namespace sprout::python
