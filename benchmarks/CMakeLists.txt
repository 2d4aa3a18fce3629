# benchmarks: the study layer. The study's experiments as named suites (data), the resumable
# parallel harness and its result files, the runners of `dta gap`, `dta hardness` and `dta run`
# over many files; and Google Benchmark programs.
add_library(dta_benchmarks
  suites.cc
  bench_results.cc
  harness.cc
  transport.cc
  mpi_transport.cc
  gap_runner.cc
  hardness_runner.cc
  run_batch.cc
  result_schema.cc
  reproduction.cc
)
target_include_directories(dta_benchmarks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dta_benchmarks PUBLIC dta_sim PRIVATE nlohmann_json::nlohmann_json dta_build_flags ${CMAKE_DL_LIBS})

# libdta_mpi.so: every MPI call of dta, in a plugin that `dta` loads only under an MPI launcher
# (docs/model.md#distributed-runs), so the program itself does not link MPI. Built when CMake
# finds MPI (Debian: libopenmpi-dev), next to the `dta` program, where it looks for it.
find_package(MPI COMPONENTS CXX QUIET)
if(MPI_CXX_FOUND)
  message(STATUS "MPI: ${MPI_CXX_LIBRARIES} (libdta_mpi.so is built; mpirun -n N dta bench ...)")
  add_library(dta_mpi MODULE mpi_plugin.cc)
  target_include_directories(dta_mpi PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(dta_mpi PRIVATE MPI::MPI_CXX dta_build_flags)
  set_target_properties(dta_mpi PROPERTIES PREFIX "lib" OUTPUT_NAME dta_mpi
    LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/app)
else()
  message(STATUS "MPI not found: dta runs as one process only (install libopenmpi-dev for mpirun)")
endif()

# Google Benchmark programs (not ctests)
if(DTA_BUILD_BENCHMARKS)
  add_executable(sim_benchmark sim_benchmark.cc)
  target_link_libraries(sim_benchmark PRIVATE dta_sim benchmark::benchmark dta_build_flags)
  # the column generation route bound on the gap study's scenarios (a table, not a ctest)
  add_executable(route_cg_study route_cg_study.cc)
  target_link_libraries(route_cg_study PRIVATE dta_benchmarks dta_build_flags)
  target_compile_definitions(route_cg_study PRIVATE DTA_DATA_DIR="${DTA_DATA_DIR}")
endif()

if(DTA_BUILD_TESTS)
  dta_add_test(benchmarks_test SOURCES suites_test.cc reproduction_test.cc LIBS dta_benchmarks nlohmann_json::nlohmann_json)
  dta_add_test(harness_test SOURCES harness_test.cc LIBS dta_benchmarks nlohmann_json::nlohmann_json
    LABELS threaded)  # the harness on 2 threads
endif()
