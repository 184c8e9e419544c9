#pragma once
// What pickle stores of a Scenario, an Objective and a FlatObjective, so that they reach other
// processes (multiprocessing, SciPy's workers): a scenario as its complete JSON document (the
// terrain is built again from it, a DEM read again), an objective as its scenario plus each cost
// term's name, weight and, for a plugin's term, the plugin file that another process loads.
#include "bindings.hpp"

namespace sprout::python {

py::tuple scenario_state(const PyScenario& scenario);
PyScenario scenario_from_state(const py::tuple& state);

// Throws py::type_error ("cannot pickle ...") for a plugin term whose file another process could
// not load (it no longer exists where it was loaded from).
py::tuple objective_state(const PyObjective& objective);
PyObjective objective_from_state(const py::tuple& state);

}  // namespace sprout::python
