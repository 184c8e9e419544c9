#pragma once
// An exact evaluation as a dict: `sprout eval`'s report (feasible, infeasible, cost, weights,
// safety) plus "total" as a float (inf when infeasible, where the JSON has null) and "terms",
// {name: unweighted Z_i}.
#include <pybind11/pybind11.h>

#include "sprout/objective/objective.hpp"

namespace sprout::python {

pybind11::dict evaluation_dict(const Evaluation& evaluation);

}  // namespace sprout::python
