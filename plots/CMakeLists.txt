# plots: the study's charts from the harness's results and the charts of `dta gap`, `dta hardness
# growth` and `dta tune`, drawn by gnuplot (generated scripts); the replay page of a run.
add_library(dta_plots
  figures.cc
  gnuplot.cc
  plots.cc
  replay.cc
)
target_include_directories(dta_plots PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dta_plots PUBLIC dta_benchmarks PRIVATE nlohmann_json::nlohmann_json dta_build_flags)

if(DTA_BUILD_TESTS)
  dta_add_test(plots_test SOURCES plots_test.cc LIBS dta_plots dta_benchmarks)
  # the gap, growth and tuning charts (a cheap tuning run made by the tuner itself)
  dta_add_test(figures_test SOURCES figures_test.cc LIBS dta_plots dta_tuning)
endif()
if(DTA_BUILD_TESTS)
  # the replay page rendered by headless Chromium (skipped when chromium is not installed)
  dta_add_test(replay_test SOURCES replay_test.cc LIBS dta_plots)
endif()
