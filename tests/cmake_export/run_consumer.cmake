# CTest's package.cmake_export: install the build into WORK_DIR/prefix, then configure, build and
# run the consumer project in SOURCE_DIR against that prefix alone, load its plugin into the
# installed `sprout`, and import the installed Python module. Every step must succeed.
foreach(var BUILD_DIR SOURCE_DIR WORK_DIR CXX_COMPILER)
  if(NOT ${var})
    message(FATAL_ERROR "run_consumer.cmake needs -D${var}=...")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${prefix} ${build})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_output "${out}" PARENT_SCOPE)
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# A sanitized sprout (SPROUT_SANITIZE) needs a consumer instrumented alike: its libraries call
# the sanitizers' runtime, which only an instrumented program links.
set(sanitize)
if(SANITIZE_FLAGS)
  set(sanitize "-DCMAKE_CXX_FLAGS=${SANITIZE_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${SANITIZE_FLAGS}"
               "-DCMAKE_MODULE_LINKER_FLAGS=${SANITIZE_FLAGS}")
endif()
# No headers of the source tree or the build tree: only what was installed.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${build} -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DEXAMPLES_DIR=${EXAMPLES_DIR} ${sanitize})
run(${CMAKE_COMMAND} --build ${build} -j2)
run(${build}/consumer)
message(STATUS "${last_output}")
# The installed command loads the plugin built against the installed headers.
run(${prefix}/bin/sprout eval paper --straight --plugin ${build}/libconsumer_plugin.so)
if(NOT last_output MATCHES "\"level_flight\": [0-9]")
  message(FATAL_ERROR "the installed sprout did not use the consumer's plugin:\n${last_output}")
endif()
message(STATUS "the installed sprout loaded the consumer's plugin (level_flight)")
# SPSO's cost model (docs/embedding.md), built from the examples against the installed package.
run(${prefix}/bin/sprout list --json --plugin ${build}/libconsumer_spso.so)
if(NOT last_output MATCHES "\"name\": \"spso\"")
  message(FATAL_ERROR "the installed sprout did not list the spso term:\n${last_output}")
endif()
message(STATUS "the installed sprout loaded SPSO's cost model built from the installed package")
# With pagmo, the installed command loads sprout::pagmo at run time from beside its core.
file(GLOB pagmo_module ${prefix}/lib*/libsprout_pagmo*)
if(pagmo_module)
  run(${prefix}/bin/sprout list)
  if(NOT last_output MATCHES "pagmo:cmaes")
    message(FATAL_ERROR "the installed sprout did not load sprout::pagmo:\n${last_output}")
  endif()
  message(STATUS "the installed sprout loaded sprout::pagmo (pagmo:* seeders listed)")
  # ... and the package exports it with its headers: the consumer linked it and runs.
  if(NOT EXISTS ${build}/consumer_pagmo)
    message(FATAL_ERROR "libsprout_pagmo is installed but the package has no sprout::pagmo "
                        "target: the consumer's consumer_pagmo was not built")
  endif()
  run(${build}/consumer_pagmo)
  if(NOT last_output MATCHES "consumer_pagmo: OK")
    message(FATAL_ERROR "consumer_pagmo failed:\n${last_output}")
  endif()
  message(STATUS "${last_output}")
endif()

# The installed Python module imports from the prefix (its run path finds the libraries there).
file(GLOB modules ${prefix}/lib*/python*/site-packages/sprout*.so)
if(PYTHON AND modules)
  list(GET modules 0 module)
  get_filename_component(site ${module} DIRECTORY)
  # (No semicolons in the program: CMake would split it into list items.)
  run(${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PYTHON} -c
      "import sprout\nprint('python: sprout', sprout.__version__, 'from', sprout.__file__)")
  if(NOT last_output MATCHES "python: sprout [0-9]")
    message(FATAL_ERROR "the installed Python module did not answer: ${last_output}")
  endif()
  message(STATUS "${last_output}")
endif()
