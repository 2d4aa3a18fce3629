# the `dta` program: parses flags, calls the layers, prints.
add_executable(dta
  main.cc
  cli_util.cc
  allocator_flags.cc
  sim_flags.cc
  cmd_scenario.cc
  cmd_solve.cc
  cmd_bench.cc
  cmd_tune.cc
  cmd_run.cc
  cmd_oracle.cc
  cmd_plot.cc
  cmd_replay.cc
)
target_link_libraries(dta PRIVATE dta_model CLI11::CLI11 dta_build_flags)
target_compile_definitions(dta PRIVATE DTA_VERSION="${PROJECT_VERSION}")
target_link_libraries(dta PRIVATE dta_benchmarks)  # generate, bench, merge
target_link_libraries(dta PRIVATE dta_solvers)  # solve, instance generate
target_link_libraries(dta PRIVATE dta_sim)  # run, verify, utility
target_link_libraries(dta PRIVATE dta_oracle)  # oracle, gap, hardness
target_link_libraries(dta PRIVATE dta_tuning)  # tune, eval
target_link_libraries(dta PRIVATE dta_plots)  # plot, bench --plots, replay
if(TARGET dta_mpi)
  add_dependencies(dta dta_mpi)  # the MPI plugin, loaded from the program's folder
endif()
