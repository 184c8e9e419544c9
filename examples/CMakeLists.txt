# Small programs that embed the library the way users will (docs/embedding.md). Each is run by a
# CTest test; each prints a last line starting "OK:" only when its own checks passed, and the
# test requires that line, so a failed check fails the test.
set(SPROUT_EXAMPLES evaluate_path custom_cost_term own_optimizer custom_seeder plan_by_names)
foreach(example ${SPROUT_EXAMPLES})
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE sprout::sprout sprout_warnings)
endforeach()
target_link_libraries(example_own_optimizer PRIVATE NLopt::nlopt_cxx)

# The plugin: the climb-energy term and the detour seeder, for `sprout plan --plugin FILE`.
add_library(sprout_example_plugin MODULE example_plugin.cpp)
target_link_libraries(sprout_example_plugin PRIVATE sprout::pipeline sprout_warnings)

# SPSO's cost model (spso_cost.hpp), for examples/scenarios/spso.json (docs/embedding.md).
add_library(sprout_spso_plugin MODULE spso_plugin.cpp)
target_link_libraries(sprout_spso_plugin PRIVATE sprout::pipeline sprout_warnings)

if(SPROUT_BUILD_TESTS)
  foreach(example ${SPROUT_EXAMPLES})
    add_test(NAME example.${example} COMMAND example_${example})
  endforeach()
  set_tests_properties(example.evaluate_path PROPERTIES PASS_REGULAR_EXPRESSION
    "paper weights: .* ranks first.*\nOK: the ranking flips")
  set_tests_properties(example.custom_cost_term PROPERTIES PASS_REGULAR_EXPRESSION
    "gradient check: relative error [0-9.e+-]+.*plan with cruise_altitude: +Z = [0-9.]+.*\nOK: ")
  set_tests_properties(example.own_optimizer PROPERTIES PASS_REGULAR_EXPRESSION
    "NLopt LD_LBFGS: best feasible exact Z = [0-9.]+.*gradient descent: .*\nOK: ")
  set_tests_properties(example.custom_seeder PROPERTIES PASS_REGULAR_EXPRESSION
    "detour seeder: [0-9]+ iterations.*after refinement.*feasible yes.*\nOK: ")
  set_tests_properties(example.plan_by_names PROPERTIES PASS_REGULAR_EXPRESSION
    "mspgpp \\+ nlopt:LD_SLSQP on 'paper' \\(seed 3\\): feasible.*refused: iterations: .*\nOK: ")
endif()

# With pagmo2: sprout's problem and MSPGPP inside pagmo (docs/pagmo.md).
if(TARGET sprout::pagmo)
  add_executable(example_pagmo_chain pagmo_chain.cpp)
  target_link_libraries(example_pagmo_chain PRIVATE sprout::pagmo sprout_warnings)
  if(SPROUT_BUILD_TESTS)
    add_test(NAME example.pagmo_chain COMMAND example_pagmo_chain)
    set_tests_properties(example.pagmo_chain PROPERTIES
      PASS_REGULAR_EXPRESSION "after SLSQP: +best Z [0-9.]+\n.*island champion")
  endif()
endif()
