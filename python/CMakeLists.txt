# python: the `trackcover` Python package (pybind11 from Debian's pybind11-dev; numpy in and
# out). Built beside the C++ into build/python/trackcover/; tools/setup.sh puts build/python
# on Debian's python3 path, so `import trackcover` works from any folder after the set-up.
# Debian's interpreter (with python3-numpy), not another python3 that PATH may put first.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

# NO_EXTRAS: no LTO or strip of the module (link time on 2 cores; the libraries are not LTO).
pybind11_add_module(_trackcover MODULE NO_EXTRAS
  src/module.cpp
  src/scenario_bindings.cpp
  src/simulation_bindings.cpp
  src/montecarlo_bindings.cpp
  src/python_planner.cpp
)
target_include_directories(_trackcover PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(_trackcover PRIVATE trackcover::eval trackcover::planners trackcover::render
                                          trackcover::sim trackcover_warnings)
set(TRACKCOVER_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
set_target_properties(_trackcover PROPERTIES LIBRARY_OUTPUT_DIRECTORY
                                             ${TRACKCOVER_PYTHON_DIR}/trackcover)
# The pure-Python part of the package, copied (and re-copied when it changes) beside the module.
foreach(file __init__.py planner.py)
  configure_file(trackcover/${file} ${TRACKCOVER_PYTHON_DIR}/trackcover/${file} COPYONLY)
endforeach()
set(TRACKCOVER_PYTHON_DIR ${TRACKCOVER_PYTHON_DIR} PARENT_SCOPE)
set(Python3_EXECUTABLE ${Python3_EXECUTABLE} PARENT_SCOPE)
