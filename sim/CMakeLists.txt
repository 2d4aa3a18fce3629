# sim: the time-stepped world, the allocators (robot side and coordinators), runs and metrics.
# every allocator's own file, sim/<name>_allocator.cc: adding an allocator adds its file and its
# line in sim/allocator.h, nothing here
file(GLOB DTA_ALLOCATOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_allocator.cc)
add_library(dta_sim
  names.cc
  allocator_registry.cc
  ${DTA_ALLOCATOR_SOURCES}
  agents.cc
  robot_policy.cc
  coordinators.cc
  planner.cc
  ssi.cc
  cbba.cc
  simulation.cc
  run.cc
  verification.cc
  sim_setup.cc
  setting.cc
  utility_table.cc
  stats.cc
)
target_include_directories(dta_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dta_sim PUBLIC dta_oracle dta_solvers dta_model PRIVATE dta_build_flags)
target_link_libraries(dta_sim PUBLIC TBB::tbb)  # sim/parallel.h: the one parallel-for of every study

if(DTA_BUILD_TESTS)
  dta_add_test(sim_test
    SOURCES
      sim_test.cc
      properties_test.cc
      verification_test.cc
      planner_test.cc
      intent_test.cc
      ssi_test.cc
      cbba_test.cc
      range_test.cc
      stats_test.cc
      allocator_registry_test.cc
      relabel_test.cc
      progress_parallel_test.cc
      robot_policy_test.cc
    LIBS dta_sim
    LABELS threaded)  # properties_test: the golden hash on 1 and 2 threads
  # the bound chain against the simulator on thousands of generated scenarios (tests/oracle/),
  # each run's value counted by completed_profit as the gap study counts it
  dta_add_test(oracle_gap_property_test
    SOURCES ${PROJECT_SOURCE_DIR}/tests/oracle/gap_property_test.cc
    LIBS dta_sim)
endif()
