// sprout.FlatObjective: the objective as f(x) with its gradient over one flat vector, the
// interior B-spline control points, for scipy.optimize and any other optimizer; the bounds on x;
// the feasibility rules as constraints g(x) <= 0 with their Jacobian.
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "convert.hpp"
#include "evaluation_dict.hpp"
#include "pickle_state.hpp"
#include "sprout/base/input_error.hpp"
#include "sprout/objective/flat_objective.hpp"

namespace sprout::python {
namespace {

class PyFlat {
 public:
  PyFlat(const PyObjective& objective, std::size_t control_points, int degree)
      : source_(objective),
        objective_(objective.objective),
        flat_(objective_, control_points, degree),
        control_points_(control_points),
        degree_(degree) {}

  // What pickle stores: the objective's state and the arguments it was made with.
  py::tuple state() const {
    return py::make_tuple(objective_state(source_), control_points_, degree_);
  }
  static PyFlat from_state(const py::tuple& state) {
    if (state.size() != 3) throw InputError("pickle", "not the state of a sprout.FlatObjective");
    return PyFlat(objective_from_state(state[0].cast<py::tuple>()), py::cast<std::size_t>(state[1]),
                  py::cast<int>(state[2]));
  }

  const FlatObjective& flat() const { return flat_; }
  std::vector<double> x(const Array& x) const { return to_vector(x, flat_.dimension(), "x"); }

  // The rules as PathConstraints builds them (no maneuver limits), with `margin` metres of extra
  // clearance from threats and terrain; rebuilt only when the margin changes.
  const PathConstraints& constraints(double margin) {
    if (!constraints_ || margin != margin_) {
      ConstraintOptions options;
      options.margin = margin;
      constraints_ = std::make_unique<PathConstraints>(
          objective_->scenario(), objective_->scenario().evaluation.samples, options);
      margin_ = margin;
    }
    return *constraints_;
  }

 private:
  PyObjective source_;
  std::shared_ptr<const Objective> objective_;  // keeps the scenario alive for constraints_
  FlatObjective flat_;
  std::size_t control_points_;
  int degree_;
  std::unique_ptr<PathConstraints> constraints_;
  double margin_ = 0;
};

}  // namespace

void bind_flat_objective(py::module_& m) {
  py::class_<PyFlat>(m, "FlatObjective",
                     "The objective as f(x, grad) over the interior control points of a clamped "
                     "B-spline from the start to the target (x, y, z of each, in order)")
      .def(py::init<const PyObjective&, std::size_t, int>(), py::arg("objective"),
           py::arg("control_points") = 12, py::arg("degree") = 3)
      .def(py::pickle([](const PyFlat& f) { return f.state(); }, &PyFlat::from_state))
      .def_property_readonly("dimension", [](const PyFlat& f) { return f.flat().dimension(); })
      .def_property_readonly("control_point_count",
                             [](const PyFlat& f) { return f.flat().basis().control_points(); })
      .def_property_readonly("degree", [](const PyFlat& f) { return f.flat().basis().degree(); })
      .def_property_readonly("samples", [](const PyFlat& f) { return f.flat().basis().samples(); })
      .def(
          "value", [](const PyFlat& f, const Array& x) { return f.flat()(f.x(x).data(), nullptr); },
          py::arg("x"), "The smooth surrogate Z at x")
      .def(
          "__call__",
          [](const PyFlat& f, const Array& x) { return f.flat()(f.x(x).data(), nullptr); },
          py::arg("x"))
      .def(
          "gradient",
          [](const PyFlat& f, const Array& x) {
            std::vector<double> g(f.flat().dimension());
            f.flat()(f.x(x).data(), g.data());
            return to_array(g);
          },
          py::arg("x"), "The surrogate's gradient at x (analytic)")
      .def(
          "value_and_gradient",
          [](const PyFlat& f, const Array& x) {
            std::vector<double> g(f.flat().dimension());
            const double z = f.flat()(f.x(x).data(), g.data());
            return py::make_tuple(z, to_array(g));
          },
          py::arg("x"), "(value, gradient), for minimize(..., jac=True)")
      .def(
          "evaluate",
          [](const PyFlat& f, const Array& x) {
            return evaluation_dict(f.flat().evaluate(f.x(x).data()));
          },
          py::arg("x"), "The exact evaluation of path(x), as Objective.evaluate")
      .def(
          "bounds",
          [](const PyFlat& f) {
            return py::make_tuple(to_array(f.flat().lower_bounds()),
                                  to_array(f.flat().upper_bounds()));
          },
          "(lower, upper): the scenario's box on every coordinate; inside it, so is the path")
      .def(
          "path",
          [](const PyFlat& f, const Array& x) { return to_array(f.flat().path(f.x(x).data())); },
          py::arg("x"), "The (N, 3) waypoints x stands for")
      .def(
          "control_points",
          [](const PyFlat& f, const Array& x) {
            return to_array(f.flat().control_points(f.x(x).data()));
          },
          py::arg("x"), "All control points, the pinned start and target included, (M, 3)")
      .def(
          "to_vector",
          [](const PyFlat& f, const Array& control_points) {
            const Waypoints c = to_waypoints(control_points, "control_points");
            if (c.size() != f.flat().basis().control_points()) {
              throw InputError("control_points",
                               "needs " + std::to_string(f.flat().basis().control_points()) +
                                   " rows (start and target included), got " +
                                   std::to_string(c.size()));
            }
            return to_array(f.flat().to_vector(c));
          },
          py::arg("control_points"), "x from an (M, 3) array of control points")
      .def(
          "constraints",
          [](PyFlat& f, const Array& x, double margin) {
            const std::vector<double> v = f.x(x);
            const PathConstraints& c = f.constraints(margin);
            std::vector<double> values(c.size()), jacobian(c.size() * f.flat().dimension());
            f.flat().constraints(c, v.data(), values.data(), jacobian.data());
            py::array_t<double> j({static_cast<py::ssize_t>(c.size()),
                                   static_cast<py::ssize_t>(f.flat().dimension())});
            std::copy(jacobian.begin(), jacobian.end(), j.mutable_data());
            return py::make_tuple(to_array(values), j);
          },
          py::arg("x"), py::arg("margin") = 0.0,
          "(g, jacobian): feasibility as g(x) <= 0 (threat and terrain clearance, the altitude "
          "band), and dg/dx, (constraints, dimension); margin adds clearance, m");
}

}  // namespace sprout::python
