# The Python module `tvsolve` (pybind11 2.10, Debian's pybind11-dev and python3-dev), built into
# build/python/tvsolve/ (importable with PYTHONPATH=build/python) and installed under
# TVSOLVE_PYTHON_INSTALL_DIR. docs/python.md is its guide; python/tests/ its pytest suite.

# The interpreter the module is built for and the tests run with must import numpy: the first
# python3 on PATH that does, else Debian's /usr/bin/python3. -DPython3_EXECUTABLE=… picks one.
if(NOT Python3_EXECUTABLE)
  find_program(TVSOLVE_PATH_PYTHON3 python3)
  foreach(candidate ${TVSOLVE_PATH_PYTHON3} /usr/bin/python3)
    if(EXISTS "${candidate}")
      execute_process(COMMAND "${candidate}" -c "import numpy" RESULT_VARIABLE no_numpy
                      OUTPUT_QUIET ERROR_QUIET)
      if(no_numpy EQUAL 0)
        set(Python3_EXECUTABLE "${candidate}" CACHE FILEPATH "The Python the module is built for")
        break()
      endif()
    endif()
  endforeach()
endif()
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module QUIET)
if(Python3_FOUND)
  find_package(pybind11 2.10 CONFIG QUIET)
endif()
set(found OFF)
if(Python3_FOUND AND pybind11_FOUND)
  set(found ON)
endif()
option(TVSOLVE_PYTHON "Build the Python module (default: on when Python 3 and pybind11 are found)"
       ${found})
tvsolve_feature(python "${TVSOLVE_PYTHON}")
if(NOT TVSOLVE_PYTHON)
  return()
endif()
if(NOT found)
  message(FATAL_ERROR "TVSOLVE_PYTHON=ON needs Python 3 with its headers (python3-dev) and pybind11 "
                      "(pybind11-dev)")
endif()
message(STATUS "tvsolve: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

set(package_dir ${PROJECT_BINARY_DIR}/python/tvsolve)
# NO_EXTRAS: no link-time optimization (the layers are not built for it) and no stripping.
pybind11_add_module(tvsolve_python MODULE NO_EXTRAS
  src/module.cpp
  src/convert.cpp
  src/function_problem.cpp
  src/bind_plugins.cpp
  src/bind_run.cpp
  src/bind_experiments.cpp
  src/bind_reproductions.cpp
  src/bind_urdf.cpp)
target_link_libraries(tvsolve_python PRIVATE tvsolve tvsolve_warnings)
tvsolve_plugin_host(tvsolve_python)  # tvsolve.load_plugin: the plugins use the module's tvsolve
set_target_properties(tvsolve_python PROPERTIES OUTPUT_NAME _tvsolve
                      LIBRARY_OUTPUT_DIRECTORY ${package_dir})
foreach(file __init__.py numpy_problems.py one_line_errors.py)
  configure_file(tvsolve/${file} ${package_dir}/${file} COPYONLY)
endforeach()

set(TVSOLVE_PYTHON_INSTALL_DIR
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages"
    CACHE STRING "Where `tvsolve` is installed for Python, under the prefix")
message(STATUS "tvsolve: the Python module installs into PREFIX/${TVSOLVE_PYTHON_INSTALL_DIR}")
# With shared layers, the module finds them in the prefix's library folder.
file(RELATIVE_PATH to_libdir "/${TVSOLVE_PYTHON_INSTALL_DIR}/tvsolve" "/${CMAKE_INSTALL_LIBDIR}")
set_target_properties(tvsolve_python PROPERTIES INSTALL_RPATH "$ORIGIN/${to_libdir}")
install(TARGETS tvsolve_python LIBRARY DESTINATION ${TVSOLVE_PYTHON_INSTALL_DIR}/tvsolve)
install(FILES tvsolve/__init__.py tvsolve/numpy_problems.py tvsolve/one_line_errors.py
        DESTINATION ${TVSOLVE_PYTHON_INSTALL_DIR}/tvsolve)

# `tvsolve-python`: the interpreter the module is built for, with the module on its path — the
# build tree's in build/, the install's in PREFIX/bin (the folder found from the script's own
# place), so that no document names a Python version or a site-packages folder.
set(TVSOLVE_PYTHON_MODULE_DIR "${PROJECT_BINARY_DIR}/python")
configure_file(launcher/tvsolve-python.in ${PROJECT_BINARY_DIR}/tvsolve-python @ONLY
               FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                WORLD_READ WORLD_EXECUTE)
file(RELATIVE_PATH bin_to_module "/${CMAKE_INSTALL_BINDIR}" "/${TVSOLVE_PYTHON_INSTALL_DIR}")
set(TVSOLVE_PYTHON_MODULE_DIR "$here/${bin_to_module}")
configure_file(launcher/tvsolve-python.in ${PROJECT_BINARY_DIR}/python/install/tvsolve-python @ONLY)
install(PROGRAMS ${PROJECT_BINARY_DIR}/python/install/tvsolve-python DESTINATION ${CMAKE_INSTALL_BINDIR})

# The pytest suite and the Python examples, run by CTest (so by scripts/test.sh and CI).
if(TVSOLVE_BUILD_TESTS)
  execute_process(COMMAND "${Python3_EXECUTABLE}" -c "import pytest, matplotlib"
                  RESULT_VARIABLE no_pytest OUTPUT_QUIET ERROR_QUIET)
  if(NOT no_pytest EQUAL 0)
    message(WARNING "tvsolve: ${Python3_EXECUTABLE} lacks pytest or matplotlib "
                    "(python3-pytest, python3-matplotlib): the Python tests are not added")
    return()
  endif()
  set(environment "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "TVSOLVE_CLI=$<TARGET_FILE:tvsolve_cli>"
                  "MPLBACKEND=Agg" "PYTHONDONTWRITEBYTECODE=1"
                  # The plugins python/tests/test_plugins.py loads.
                  "TVSOLVE_EXAMPLE_PLUGIN=$<TARGET_FILE:tvsolve_example_plugin>"
                  "TVSOLVE_TEST_KINDS_PLUGIN=$<TARGET_FILE:tvsolve_test_kinds_plugin>"
                  "TVSOLVE_TEST_OTHER_VERSION_PLUGIN=$<TARGET_FILE:tvsolve_test_other_version_plugin>"
                  "TVSOLVE_TEST_NOT_A_PLUGIN=$<TARGET_FILE:tvsolve_test_not_a_plugin>")
  add_test(NAME "python: pytest"
           COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  add_test(NAME "example: first_run.py"  # through the launcher, as README.md shows it
           COMMAND ${PROJECT_BINARY_DIR}/tvsolve-python ${PROJECT_SOURCE_DIR}/examples/first_run.py)
  add_test(NAME "example: table1_row.py"
           COMMAND "${Python3_EXECUTABLE}" ${PROJECT_SOURCE_DIR}/examples/table1_row.py
                   --out ${PROJECT_BINARY_DIR}/python/table1_row.png)
  add_test(NAME "example plugin: python"
           COMMAND "${Python3_EXECUTABLE}" ${PROJECT_SOURCE_DIR}/examples/plugin/run_plugin.py
                   $<TARGET_FILE:tvsolve_example_plugin>)
  set_tests_properties("python: pytest" "example: first_run.py" "example: table1_row.py"
                       "example plugin: python"
                       PROPERTIES ENVIRONMENT "${environment}")
endif()
