# tuning: searches over the simulator's utility parameters with NLopt.
add_library(dta_tuning
  params.cc
  search.cc
  paired_stats.cc
  tuner.cc
  tune_study.cc
)
target_include_directories(dta_tuning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dta_tuning PUBLIC dta_sim dta_model PRIVATE dta::nlopt nlohmann_json::nlohmann_json dta_build_flags)

if(DTA_BUILD_TESTS)
  dta_add_test(tuning_test
    SOURCES params_test.cc search_test.cc paired_stats_test.cc tuner_test.cc tune_study_test.cc
    LIBS dta_tuning nlohmann_json::nlohmann_json
    LABELS threaded)  # the pool evaluator on 2 threads
endif()
