// Shared pieces of the `dta` Python module (docs/python.md): the scenario handle, the capability
// data every run and generator reads, and the numpy conversions of the bindings.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/capability_data.h"
#include "model/scenario.h"
#include "sim/run.h"

namespace dta::python {

namespace py = pybind11;

// A scenario as Python holds it: the immutable value, shared by every run that reads it, and its
// name (the file as given, or the file name `dta generate` gives it): the `scenario` column of a
// run (docs/model.md#result-schema).
struct PyScenario {
  std::shared_ptr<const Scenario> scenario;
  std::string name;
};

// dta.Options: the simulator's options, validated once (python/run_bindings.cc)
struct PyOptions {
  SimOptions options;
};

// The survey and suitability data of default_data_dir() (DTA_DATA_DIR overrides it), loaded once.
const CapabilityData& capability_data();

// A read-only one-dimensional numpy array holding a copy of `values`.
template <typename T>
py::array_t<T> readonly_array(const std::vector<T>& values) {
  py::array_t<T> out(static_cast<py::ssize_t>(values.size()));
  std::copy(values.begin(), values.end(), out.mutable_data());
  out.attr("setflags")(py::arg("write") = false);
  return out;
}

// The one numpy array `object` is (numpy.asarray), checked to have `ndim` dimensions and a
// dtype whose kind is one of `kinds` ("iu": integers, "fiu": numbers, "b": booleans); `what`
// names the argument in the messages (TypeError for the dtype, ValueError for the shape). An
// empty array of any numeric dtype passes (numpy.asarray([]) is float64).
py::array checked_array(const py::handle& object, int ndim, const std::string& kinds, const std::string& what);

// a one-dimensional array of integers as int64 values
std::vector<std::int64_t> int64_vector(const py::handle& object, const std::string& what);

// one run in the result schema of `dta run` (docs/model.md#result-schema), `label` in its
// allocator column
py::dict result_dict(const PyScenario& ps, const std::string& label, std::uint64_t seed,
                     const RunResult& r);

// dta.run with a dta.Allocator instance (docs/python.md#writing-an-allocator-in-python), the GIL
// held
py::dict run_python_allocator(const PyScenario& scenario, const py::object& allocator,
                              const PyOptions& options, std::uint64_t seed);

void bind_scenarios(py::module_& m);
void bind_allocators(py::module_& m);
void bind_runs(py::module_& m);
void bind_solvers(py::module_& m);

}  // namespace dta::python
