# end-to-end tests: the real `dta` binary on real files
add_library(dta_e2e_support STATIC e2e/run_dta.cc)
target_include_directories(dta_e2e_support PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(dta_e2e_support PUBLIC DTA_BINARY="$<TARGET_FILE:dta>")
target_link_libraries(dta_e2e_support PUBLIC GTest::gtest PRIVATE dta_build_flags)

dta_add_test(e2e_test
  SOURCES e2e/scenario_cli_test.cc e2e/solve_cli_test.cc e2e/solve_lap_cli_test.cc e2e/bench_cli_test.cc e2e/bench_grid_cli_test.cc e2e/run_cli_test.cc e2e/tune_cli_test.cc e2e/oracle_cli_test.cc e2e/bad_input_test.cc
          e2e/replay_cli_test.cc e2e/allocator_flags_cli_test.cc e2e/allocator_registry_cli_test.cc e2e/ids_cli_test.cc
           e2e/setting_cli_test.cc e2e/schema_cli_test.cc e2e/progress_cli_test.cc e2e/mpi_cli_test.cc
  LIBS dta_e2e_support dta_model dta_solvers dta_sim dta_benchmarks nlohmann_json::nlohmann_json
  LABELS threaded)  # bench, tune, run and gap with --threads 2
add_dependencies(e2e_test dta robot_api_example)

# the kill-and-resume tests' shim (harness/kill_at.cc), preloaded into dta to kill it at a
# chosen write or rename; built without the sanitizer flags, so that it loads into any build
add_library(dta_kill_at MODULE harness/kill_at.cc)
target_compile_options(dta_kill_at PRIVATE -Wall -Wextra $<$<BOOL:${DTA_WERROR}>:-Werror>)
target_link_libraries(dta_kill_at PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(e2e_test dta_kill_at)
target_compile_definitions(e2e_test PRIVATE DTA_KILL_AT="$<TARGET_FILE:dta_kill_at>")

# MPI (docs/model.md#distributed-runs): mpirun and the plugin, when they are there; the tests
# that need them skip, saying which is missing, when they are not
find_program(DTA_MPIRUN_PROGRAM mpirun)
set(dta_mpirun "")
if(DTA_MPIRUN_PROGRAM)
  set(dta_mpirun "${DTA_MPIRUN_PROGRAM}")
endif()
set(dta_mpi_plugin "")
if(TARGET dta_mpi)
  set(dta_mpi_plugin "$<TARGET_FILE:dta_mpi>")
  add_dependencies(e2e_test dta_mpi)
endif()
target_compile_definitions(e2e_test PRIVATE DTA_MPIRUN="${dta_mpirun}" DTA_MPI_PLUGIN_FILE="${dta_mpi_plugin}")
# a rank of an MPI bench job SIGKILLed (twice, a worker and rank 0): the job fails with a clear
# message and no output file, and resuming with another number of ranks, then with one process,
# ends with the bytes of an uninterrupted run; skipped (77) without mpirun or the plugin
add_test(NAME mpi_kill_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/mpi_kill_resume.sh $<TARGET_FILE:dta> "${dta_mpirun}"
          ${CMAKE_CURRENT_BINARY_DIR}/mpi_kill_resume)
set_tests_properties(mpi_kill_resume PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS threaded)
# examples/slurm/ without Slurm: the array tasks with Slurm's variables set, the merge, the
# submission against a stand-in sbatch, the MPI job through a stand-in srun (with mpirun)
add_test(NAME slurm_examples
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/slurm_examples.sh $<TARGET_FILE:dta> ${PROJECT_SOURCE_DIR}/examples/slurm
          ${CMAKE_CURRENT_BINARY_DIR}/slurm_examples "${dta_mpirun}")
set_tests_properties(slurm_examples PROPERTIES TIMEOUT 300 LABELS threaded)

# crash safety: `dta bench` (a reduced suite, 1 and 2 threads) and `dta tune` (tiny budget)
# SIGKILLed 50 times each at progress points (after k log rows, some with a torn row, or before
# a final file's rename) and restarted end with the bytes of an uninterrupted run; in the
# sanitizer builds, 10 kills each (the program is 2-10x slower there)
set(dta_kills 50)
if(DTA_SANITIZE OR DTA_SANITIZE_THREAD)
  set(dta_kills 10)
endif()
add_test(NAME bench_tune_kill_resume
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/kill_bench_tune.sh $<TARGET_FILE:dta> $<TARGET_FILE:dta_kill_at>
          ${CMAKE_CURRENT_BINARY_DIR}/kill_bench_tune ${dta_kills})
set_tests_properties(bench_tune_kill_resume PROPERTIES TIMEOUT 600 LABELS threaded)
# the same script's self-test: its checker sees duplicated and torn rows, faults a correct
# repair undoes leave it passing, and a planted repair that keeps a torn row makes it fail
add_test(NAME bench_tune_kill_resume_selftest
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/kill_bench_tune.sh $<TARGET_FILE:dta> $<TARGET_FILE:dta_kill_at>
          ${CMAKE_CURRENT_BINARY_DIR}/kill_bench_tune_selftest 6 selftest)
set_tests_properties(bench_tune_kill_resume_selftest PROPERTIES TIMEOUT 600 LABELS threaded)

# determinism: the golden hashes of tests/golden/hashes.txt (runs of every allocator, a bench on
# 1 and 2 threads, each repeated); scripts/determinism.sh checks them on Release and Debug
add_test(NAME golden_hashes
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_hashes.sh $<TARGET_FILE:dta> ${CMAKE_CURRENT_BINARY_DIR}/golden_hashes)
set_tests_properties(golden_hashes PROPERTIES TIMEOUT 300 LABELS threaded)

# references: every section of docs/model.md that code, data and documents cite exists, nothing
# cites the workspace SPEC, no comment names an issue or a session (and the checker can fail)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME doc_references
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_references.py ${PROJECT_SOURCE_DIR})
add_test(NAME doc_references_self_test
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_references.py ${PROJECT_SOURCE_DIR} --self-test)

# the irace example (examples/irace/) end to end: irace tunes with the shipped scenario in a
# folder of the build tree, the target runner passes dta's exit status and messages on, and
# nothing is written into the source tree. Needs irace (Debian: r-cran-irace, which
# scripts/install-deps.sh installs). Debian keeps the irace launcher in the R package's bin/
# folder, off the PATH, so when it is not on the PATH R is asked where the package is.
find_program(DTA_IRACE_ON_PATH irace)
set(dta_irace "${DTA_IRACE_ON_PATH}")
if(NOT DTA_IRACE_ON_PATH)
  set(dta_irace "")
  find_program(DTA_RSCRIPT Rscript)
  if(DTA_RSCRIPT)
    execute_process(
      COMMAND ${DTA_RSCRIPT} -e "cat(system.file('bin', 'irace', package = 'irace'))"
      OUTPUT_VARIABLE dta_irace_found RESULT_VARIABLE dta_rscript_status ERROR_QUIET)
    if(dta_rscript_status EQUAL 0 AND dta_irace_found AND EXISTS "${dta_irace_found}")
      set(dta_irace "${dta_irace_found}")
    endif()
  endif()
endif()
if(dta_irace)
  message(STATUS "irace: ${dta_irace} (the irace_example test runs it)")
  add_test(NAME irace_example
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/harness/irace_example.sh $<TARGET_FILE:dta> ${dta_irace}
            ${PROJECT_SOURCE_DIR}/examples/irace ${CMAKE_CURRENT_BINARY_DIR}/irace_example)
  set_tests_properties(irace_example PROPERTIES TIMEOUT 300)
else()
  message(STATUS "irace not found (neither on the PATH nor as R's irace package): the irace_example "
                 "test is skipped; install r-cran-irace to run it")
endif()
