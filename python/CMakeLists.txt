# The `sprout` Python module (docs/python.md). It is a front end like cli/: it parses Python
# arguments, calls the libraries and converts the answers, and it depends on all three libraries,
# so it sits beside cli/ rather than inside lib/ (which must not depend on plugins/ or refine/).
# Built against Debian's /usr/bin/python3 unless Python3_EXECUTABLE names another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the sprout module is built for")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "sprout: the Python module is not built (it needs python3-dev and pybind11-dev)")
  return()
endif()

file(GLOB SPROUT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# NO_EXTRAS: no link-time optimisation (minutes of linking for nothing measurable here).
pybind11_add_module(sprout_python MODULE NO_EXTRAS ${SPROUT_PYTHON_SOURCES})
set_target_properties(sprout_python PROPERTIES OUTPUT_NAME sprout
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
find_package(Threads REQUIRED)  # plan_binding.cpp: the plan runs on a thread of its own
target_link_libraries(sprout_python PRIVATE sprout::sprout Threads::Threads sprout_warnings)
# pagmo:* seeders (sprout/extension/pagmo_module.hpp): loaded by a shared build, linked by a static.
if(TARGET sprout::pagmo AND BUILD_SHARED_LIBS)
  add_dependencies(sprout_python sprout_pagmo)
elseif(TARGET sprout::pagmo)
  target_link_libraries(sprout_python PRIVATE sprout::pagmo)
endif()
# Where tests find the module (PYTHONPATH) and the interpreter that can import it.
set(SPROUT_PYTHON_MODULE_DIR ${PROJECT_BINARY_DIR}/python PARENT_SCOPE)
set(SPROUT_PYTHON_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)

set(SPROUT_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages
    CACHE PATH "Where `cmake --install` puts the sprout module, relative to the prefix")
file(RELATIVE_PATH SPROUT_PYTHON_TO_LIB ${CMAKE_INSTALL_PREFIX}/${SPROUT_PYTHON_INSTALL_DIR}
     ${CMAKE_INSTALL_FULL_LIBDIR})
set_target_properties(sprout_python PROPERTIES INSTALL_RPATH "$ORIGIN/${SPROUT_PYTHON_TO_LIB}")
install(TARGETS sprout_python LIBRARY DESTINATION ${SPROUT_PYTHON_INSTALL_DIR} COMPONENT python)
