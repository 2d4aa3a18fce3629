# python: the `dta` Python module (pybind11), a thin layer over the libraries: scenarios, runs
# and the exact solvers on numpy arrays (docs/python.md). `import dta` from the build tree
# with PYTHONPATH=build/python; `cmake --install` puts it in python3's dist-packages.
# Debian's python3: the one its packages (python3-numpy, python3-pytest) are installed for; a
# python3 found first on the PATH (pyenv, a virtual environment) may lack them.
# -DPython3_EXECUTABLE=... chooses another.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python3_Development.Module_FOUND)
  dta_missing("Python 3 headers" "python3-dev")
endif()
find_package(pybind11 2.10 CONFIG QUIET)
if(NOT pybind11_FOUND)
  dta_missing("pybind11 (CMake config)" "pybind11-dev")
endif()

# NO_EXTRAS: no link-time optimisation of the module (the libraries are not built for it)
pybind11_add_module(dta_python MODULE NO_EXTRAS
  module.cc
  scenario_bindings.cc
  run_bindings.cc
  allocator_bindings.cc
  solver_bindings.cc
)
set_target_properties(dta_python PROPERTIES
  OUTPUT_NAME dta
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
target_compile_definitions(dta_python PRIVATE DTA_VERSION="${PROJECT_VERSION}")
target_link_libraries(dta_python PRIVATE dta_benchmarks dta_sim dta_solvers dta_model dta_build_flags)

# where `cmake --install` puts the module: python3's platform-specific site folder (Debian:
# /usr/lib/python3/dist-packages)
set(DTA_PYTHON_INSTALL_DIR "${Python3_SITEARCH}" CACHE PATH "install folder of the dta Python module")
install(TARGETS dta_python LIBRARY DESTINATION "${DTA_PYTHON_INSTALL_DIR}")
# the type stubs beside the module, in the build tree and installed (PEP 561: dta.pyi next to
# dta.cpython-*.so is what editors and type checkers read)
# (configure_file copies it again whenever it changes)
configure_file(dta.pyi ${CMAKE_CURRENT_BINARY_DIR}/dta.pyi COPYONLY)
install(FILES dta.pyi DESTINATION "${DTA_PYTHON_INSTALL_DIR}")

if(DTA_BUILD_TESTS)
  # the module against the `dta` program on the same inputs (python/tests/)
  add_test(NAME python_test
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_test PROPERTIES
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};DTA_BINARY=$<TARGET_FILE:dta>;DTA_TEST_DATA=${PROJECT_SOURCE_DIR}/data;DTA_TEST_TMP=${CMAKE_CURRENT_BINARY_DIR}/test_tmp"
    TIMEOUT 600 LABELS threaded)
  add_dependencies(dta_python dta)  # the tests call the program
  # the per-decision benchmark of Python allocators, on a tiny grid: it runs and prints its table
  add_test(NAME python_bench_allocators
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bench_allocators.py --tasks 5 --robots 2 --count 1 --repeat 1)
  set_tests_properties(python_bench_allocators PROPERTIES
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}"
    PASS_REGULAR_EXPRESSION "nearest \\(Python\\) +[0-9]+ +[0-9.]+ +[0-9]+")
endif()
