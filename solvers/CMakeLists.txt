# solvers: pure algorithms (knapsack, multiple knapsack, assignment, matching, LP bounds).
# Knows nothing of robots; may include model's header-only random numbers, never links dta_model.
add_library(dta_solvers STATIC
  knapsack.cc
  knapsack_dp.cc
  knapsack_core.cc
  instance_generator.cc
  instance_io.cc
  assignment.cc
  matching.cc
  lp_bound.cc
  assignment_io.cc
  mkp.cc
  mkp_core.cc
  mkp_fill.cc
  mkp_bounds.cc
  mkp_heuristics.cc
  mkp_search.cc
  mkp_lagrangian.cc
  mkp_knapsack_search.cc
  mkp_bin_completion.cc
  mkp_dw.cc
  lp_engines.cc
  gap.cc
  route_dp.cc
  route_cg.cc
  result_format.cc
)
target_include_directories(dta_solvers PUBLIC ${PROJECT_SOURCE_DIR})
# model: file reading and errors only (solvers know nothing of robots)
target_link_libraries(dta_solvers PUBLIC dta_model PRIVATE dta_build_flags)
# matching: Eigen sparse matrices in the interface, CSparse underneath
target_link_libraries(dta_solvers PUBLIC Eigen3::Eigen PRIVATE dta::cxsparse)

# LP bounds (Ipopt) and the multiple knapsack's column generation (Clp) run in a plugin loaded
# on first use (solvers/lp_engines.h), so that a program maps Ipopt, Clp and their dozen
# dependencies only when it solves an LP (docs/performance.md#start-up). It is written beside
# the dta program; the loader also looks in this build folder, for the tests and the Python
# module.
add_library(dta_lp_engines MODULE lp_engines_plugin.cc)
set_target_properties(dta_lp_engines PROPERTIES
  OUTPUT_NAME dta_lp_engines
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(dta_lp_engines PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(dta_lp_engines PRIVATE PkgConfig::IPOPT PkgConfig::CLP dta_build_flags)
target_link_libraries(dta_solvers PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(dta_solvers PRIVATE DTA_LP_ENGINES_BUILD_DIR="${PROJECT_BINARY_DIR}/app")
# every program linking the solvers finds the plugin built
add_dependencies(dta_solvers dta_lp_engines)
# result_format: the JSON form of a solve result
target_link_libraries(dta_solvers PRIVATE nlohmann_json::nlohmann_json)

# linear assignment, matching and LP bounds (one test program for the four)
if(DTA_BUILD_TESTS)
  dta_add_test(solvers_assignment_test
    SOURCES
      assignment_test.cc
      matching_test.cc
      lp_bound_test.cc
      assignment_io_test.cc
    LIBS dta_solvers)
  # the plugin loader: its own program, since a loaded plugin stays for the process's life
  dta_add_test(lp_engines_test SOURCES lp_engines_test.cc LIBS dta_solvers)
  dta_add_test(mkp_test SOURCES mkp_test.cc mkp_dw_test.cc mkp_dw_fixing_test.cc LIBS dta_solvers)
  dta_add_test(gap_route_test SOURCES gap_test.cc route_dp_test.cc route_cg_test.cc LIBS dta_solvers)
endif()

# 0-1 knapsack, instance files and generator
if(DTA_BUILD_TESTS)
  dta_add_test(solvers_knapsack_test
    SOURCES knapsack_test.cc instance_io_test.cc instance_generator_test.cc
    LIBS dta_solvers)
endif()

# 0-1 knapsack speed (not run by ctest)
if(DTA_BUILD_BENCHMARKS)
  add_executable(knapsack_benchmark knapsack_benchmark.cc)
  target_link_libraries(knapsack_benchmark PRIVATE dta_solvers benchmark::benchmark dta_build_flags)
  add_executable(mkp_benchmark mkp_benchmark.cc)
  target_link_libraries(mkp_benchmark PRIVATE dta_solvers benchmark::benchmark dta_build_flags)
  add_executable(assignment_benchmark assignment_benchmark.cc)
  target_link_libraries(assignment_benchmark PRIVATE dta_solvers benchmark::benchmark dta_build_flags)
  if(DTA_BUILD_TESTS)
    # the table path of mkp_benchmark on one small cell, and its flag check; no wall-time limit,
    # so that "proven optimal" cannot depend on how loaded the machine is
    add_test(NAME mkp_benchmark.GridCell
             COMMAND mkp_benchmark --grid=few --class=unc --cap=sim --n=20 --m=5 --seeds=2 --time-limit=0)
    set_tests_properties(mkp_benchmark.GridCell PROPERTIES
                         PASS_REGULAR_EXPRESSION "all 2 instances: .*not proven optimal: 0")
    add_test(NAME mkp_benchmark.BadFlag COMMAND mkp_benchmark --grid=many --n=abc)
    set_tests_properties(mkp_benchmark.BadFlag PROPERTIES
                         PASS_REGULAR_EXPRESSION "--n must be an integer >= 1, got 'abc'")
  endif()
endif()
