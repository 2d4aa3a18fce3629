# Finds every dependency as an installed Debian 12 package. A missing one stops the
# configure step naming the package to install (scripts/install-deps.sh installs all).

function(dta_missing what package)
  message(FATAL_ERROR
    "dta: ${what} not found. Install the Debian package '${package}' "
    "(apt-get install -y ${package}), or run scripts/install-deps.sh as root.")
endfunction()

find_package(PkgConfig)
if(NOT PkgConfig_FOUND)
  dta_missing("pkg-config" "pkg-config")
endif()

find_package(Eigen3 3.4 CONFIG QUIET)
if(NOT Eigen3_FOUND)
  dta_missing("Eigen 3.4" "libeigen3-dev")
endif()

# NLopt: Debian installs two configs under one package name; find the C++ API directly.
find_path(NLOPT_CXX_INCLUDE_DIR nlopt.hpp)
find_library(NLOPT_CXX_LIBRARY nlopt_cxx)
if(NOT NLOPT_CXX_INCLUDE_DIR OR NOT NLOPT_CXX_LIBRARY)
  dta_missing("NLopt C++ API (nlopt.hpp, libnlopt_cxx)" "libnlopt-cxx-dev")
endif()
add_library(dta::nlopt INTERFACE IMPORTED)
target_include_directories(dta::nlopt INTERFACE ${NLOPT_CXX_INCLUDE_DIR})
target_link_libraries(dta::nlopt INTERFACE ${NLOPT_CXX_LIBRARY})

pkg_check_modules(IPOPT QUIET IMPORTED_TARGET ipopt)
if(NOT IPOPT_FOUND)
  dta_missing("Ipopt (pkg-config ipopt)" "coinor-libipopt-dev")
endif()

# Clp: the simplex under the multiple knapsack's column generation (solvers/mkp_dw)
pkg_check_modules(CLP QUIET IMPORTED_TARGET clp)
if(NOT CLP_FOUND)
  dta_missing("Clp (pkg-config clp)" "coinor-libclp-dev")
endif()

# SuiteSparse 5.12 ships no CMake config: find CSparse by header and library.
find_path(CXSPARSE_INCLUDE_DIR cs.h PATH_SUFFIXES suitesparse)
find_library(CXSPARSE_LIBRARY cxsparse)
if(NOT CXSPARSE_INCLUDE_DIR OR NOT CXSPARSE_LIBRARY)
  dta_missing("SuiteSparse CXSparse (suitesparse/cs.h, libcxsparse)" "libsuitesparse-dev")
endif()
add_library(dta::cxsparse INTERFACE IMPORTED)
target_include_directories(dta::cxsparse INTERFACE ${CXSPARSE_INCLUDE_DIR})
target_link_libraries(dta::cxsparse INTERFACE ${CXSPARSE_LIBRARY})

find_package(CLI11 2.1 CONFIG QUIET)
if(NOT CLI11_FOUND)
  dta_missing("CLI11 2.1" "libcli11-dev")
endif()

find_package(TBB CONFIG QUIET)
if(NOT TBB_FOUND)
  dta_missing("oneTBB" "libtbb-dev")
endif()

find_package(nlohmann_json 3 CONFIG QUIET)
if(NOT nlohmann_json_FOUND)
  dta_missing("nlohmann_json" "nlohmann-json3-dev")
endif()

if(DTA_BUILD_TESTS)
  find_package(GTest CONFIG QUIET)
  if(NOT GTest_FOUND)
    dta_missing("GoogleTest" "libgtest-dev libgmock-dev")
  endif()
endif()

if(DTA_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG QUIET)
  if(NOT benchmark_FOUND)
    dta_missing("Google Benchmark" "libbenchmark-dev")
  endif()
endif()
