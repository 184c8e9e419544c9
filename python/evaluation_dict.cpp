#include "evaluation_dict.hpp"

#include "convert.hpp"
#include "sprout/io/evaluation_json.hpp"

namespace sprout::python {

pybind11::dict evaluation_dict(const Evaluation& e) {
  pybind11::dict d(to_python(evaluation_to_json(e)));
  d["total"] = e.total;
  pybind11::dict terms;
  for (const auto& t : e.terms) terms[pybind11::str(t.name)] = t.value;
  d["terms"] = terms;
  return d;
}

}  // namespace sprout::python
