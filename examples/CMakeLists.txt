# Small programs that embed the library the way users will; each is run by a CTest test.
add_executable(example_custom_term custom_term.cpp)
target_link_libraries(example_custom_term PRIVATE sprout::core sprout_warnings)
if(SPROUT_BUILD_TESTS)
  add_test(NAME example.custom_term COMMAND example_custom_term)
  # The example prints the detour's cost with and without the user's term; both must appear.
  set_tests_properties(example.custom_term PROPERTIES
    PASS_REGULAR_EXPRESSION "with climb_energy: Z = [0-9.]+ .*climb_energy = [0-9.]+")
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
