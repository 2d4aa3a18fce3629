#!/usr/bin/env bash
# Installs every Debian 12 package dta needs to build, test and benchmark.
# Does nothing when all of them are already present. Run as root.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  libeigen3-dev          # Eigen 3.4
  libnlopt-cxx-dev       # NLopt 2.7, C++ API
  coinor-libipopt-dev    # Ipopt 3.11 (pkg-config ipopt)
  coinor-libclp-dev      # Clp 1.17: the simplex of the multiple knapsack's column generation
  libsuitesparse-dev     # SuiteSparse 5.12 (CSparse maximum transversal)
  libcli11-dev           # CLI11 2.1
  libgtest-dev libgmock-dev
  libbenchmark-dev       # Google Benchmark
  libtbb-dev             # oneTBB
  nlohmann-json3-dev
  python3                # end-to-end test driver
  python3-dev            # the Python module (python/): Python.h and the CMake Development.Module component
  pybind11-dev           # pybind11 2.10: the module's bindings (CMake config pybind11Config)
  python3-numpy          # the module's arrays: robots, tasks, run records, solver inputs and solutions
  python3-pytest         # python/tests: the module against the dta program (ctest python_test)
  gnuplot-nox            # dta plot: the study's charts
  chromium               # replay_test: the replay page in headless Chromium (large, ~100 MB installed)
  clang libclang-rt-14-dev  # scripts/fuzz.sh: the libFuzzer targets (clang 14 and its fuzzer runtime)
  libopenmpi-dev openmpi-bin  # Open MPI 4.1: libdta_mpi.so and mpirun (docs/model.md#distributed-runs)
  r-cran-irace           # irace 3.5, with R's core (~45 MB installed): the irace_example test of examples/irace/
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}" >&2
  echo "install-deps: run as root (or: sudo apt-get install -y ${missing[*]})" >&2
  exit 1
fi

echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
apt-get update
apt-get install -y --no-install-recommends "${missing[@]}"
