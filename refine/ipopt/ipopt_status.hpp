#pragma once
// Ipopt's outcomes as the lower-case status words of RefineReport ("success", "max_iter", ...).
#include "ipopt/ipopt_include.hpp"

namespace sprout::ipopt {

// What the algorithm concluded (passed to TNLP::finalize_solution).
const char* status_word(Ipopt::SolverReturn status);
// What the application returned; used when the algorithm never finished (bad problem, options).
const char* status_word(Ipopt::ApplicationReturnStatus status);

}  // namespace sprout::ipopt
