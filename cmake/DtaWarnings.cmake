# The one place that sets warning, determinism and sanitizer flags for every dta target.
add_library(dta_build_flags INTERFACE)
target_compile_options(dta_build_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  # bit-for-bit determinism: no fused multiply-add contraction
  -ffp-contract=off)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports false -Wrestrict overlaps inside std::string concatenation (GCC bug 105329)
  target_compile_options(dta_build_flags INTERFACE -Wno-restrict)
endif()
if(DTA_WERROR)
  target_compile_options(dta_build_flags INTERFACE -Werror)
endif()
if(DTA_SANITIZE AND DTA_SANITIZE_THREAD)
  message(FATAL_ERROR "dta: DTA_SANITIZE and DTA_SANITIZE_THREAD cannot be combined")
endif()
if(DTA_SANITIZE)
  target_compile_options(dta_build_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(dta_build_flags INTERFACE -fsanitize=address,undefined)
endif()
if(DTA_FUZZ)
  # coverage instrumentation for every library the fuzz targets link (the targets add -fsanitize=fuzzer)
  target_compile_options(dta_build_flags INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_link_options(dta_build_flags INTERFACE -fsanitize=address,undefined)
endif()
if(DTA_SANITIZE_THREAD)
  target_compile_options(dta_build_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(dta_build_flags INTERFACE -fsanitize=thread)
endif()

# dta_add_test(NAME SOURCES... LIBS... [LABELS...]): one GoogleTest executable registered with
# CTest; LABELS go on each of its tests (`threaded`: runs threads, so scripts/sanitize.sh tsan runs it)
function(dta_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock dta_build_flags)
  target_compile_definitions(${name} PRIVATE
    DTA_DATA_DIR="${DTA_DATA_DIR}" DTA_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests")
  set(properties TIMEOUT 600)
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()
