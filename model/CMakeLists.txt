# model: capabilities, tasks, robots, scenarios, the utility function, file formats.
add_library(dta_model
  capability.cc
  capability_data.cc
  scenario.cc
  scenario_io.cc
  utility.cc
  config.cc
  config_write.cc
  file_io.cc
  results_log.cc
  generator.cc
  scenario_summary.cc
  lists.cc
  progress.cc
)
target_include_directories(dta_model PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(dta_model PRIVATE DTA_DEFAULT_DATA_DIR="${DTA_DATA_DIR}")
target_link_libraries(dta_model PRIVATE dta_build_flags)

if(DTA_BUILD_TESTS)
  dta_add_test(model_test
    SOURCES capability_test.cc capability_data_test.cc scenario_io_test.cc utility_test.cc config_test.cc config_write_test.cc random_test.cc generator_test.cc file_io_test.cc results_log_test.cc scenario_summary_test.cc lists_test.cc progress_test.cc
    LIBS dta_model)
endif()

# scenario file parser and writer speed (not run by ctest)
if(DTA_BUILD_BENCHMARKS)
  add_executable(scenario_io_benchmark scenario_io_benchmark.cc)
  target_link_libraries(scenario_io_benchmark PRIVATE dta_model benchmark::benchmark dta_build_flags)
endif()
