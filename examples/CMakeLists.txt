# Small programs that embed the library the way users will; each is run by a CTest test.
add_executable(example_custom_cost_term custom_cost_term.cpp)
target_link_libraries(example_custom_cost_term PRIVATE sprout::core sprout_warnings)
if(SPROUT_BUILD_TESTS)
  add_test(NAME example.custom_cost_term COMMAND example_custom_cost_term)
  # The example prints the detour's cost with and without the user's term; both must appear.
  set_tests_properties(example.custom_cost_term PROPERTIES
    PASS_REGULAR_EXPRESSION "with climb_energy: Z = [0-9.]+ .*climb_energy = [0-9.]+")
endif()
