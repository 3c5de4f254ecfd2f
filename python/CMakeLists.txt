# The Python module `candela` (docs/PYTHON.md): pybind11 (Debian pybind11-dev) over the library,
# built into build/python/, imported with PYTHONPATH=build/python. Debian's interpreter
# (/usr/bin/python3) is the default: numpy, pytest and matplotlib come from Debian's packages
# for it (python3-numpy, python3-pytest, python3-matplotlib); -DPython_EXECUTABLE=... takes
# another one.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(STATUS "candela: no Python module (it needs Debian's pybind11-dev and python3-dev, "
                 "which scripts/setup.sh installs)")
  return()
endif()

# NO_EXTRAS: no link-time optimisation or stripping of its own; the library is built as every
# other target links it.
pybind11_add_module(candela_python MODULE NO_EXTRAS
  src/module.cpp
  src/py_json.cpp
  src/py_image.cpp
  src/py_scene.cpp
  src/py_render.cpp
  src/py_compare.cpp)
set_target_properties(candela_python PROPERTIES
  OUTPUT_NAME candela
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(candela_python PRIVATE candela)

if(CANDELA_BUILD_TESTS)
  # The pytest suites (python/tests), one ctest entry per file so that ctest -j runs them side by
  # side. CANDELA_BIN is the CLI, for the tests that compare the module with it.
  foreach(suite scene render interrupt image compare convergence)
    add_test(NAME python.${suite}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_${suite}.py)
    set_tests_properties(python.${suite} PROPERTIES LABELS python
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CANDELA_BIN=$<TARGET_FILE:candela_cli>;CANDELA_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
