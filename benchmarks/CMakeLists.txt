# benchmarks: the study layer. The study's experiments as named suites (data), the resumable
# parallel harness and its result files, the runners of `dta gap`, `dta hardness` and `dta run`
# over many files; and Google Benchmark programs.
add_library(dta_benchmarks
  suites.cc
  bench_results.cc
  harness.cc
  gap_runner.cc
  hardness_runner.cc
  run_batch.cc
  result_schema.cc
  reproduction.cc
)
target_include_directories(dta_benchmarks PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dta_benchmarks PUBLIC dta_sim PRIVATE nlohmann_json::nlohmann_json dta_build_flags)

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
