// The `dta` Python module (docs/python.md): scenarios, simulator runs and the exact solvers of
// the dta libraries. Every function calls the library functions the `dta` program calls; bad
// input raises ValueError carrying the library's dta::Error message, or TypeError for an
// argument of the wrong type.
#include <limits>
#include <mutex>
#include <optional>

#include "model/error.h"
#include "python/bindings.h"

namespace dta::python {

const CapabilityData& capability_data() {
  static std::once_flag once;
  static std::optional<CapabilityData> data;
  std::call_once(once, [] { data.emplace(CapabilityData::load(default_data_dir())); });
  return *data;
}

py::array checked_array(const py::handle& object, int ndim, const std::string& kinds, const std::string& what) {
  py::array a = py::module_::import("numpy").attr("asarray")(object);
  if (a.ndim() != ndim) {
    throw py::value_error(what + " must be a " + std::to_string(ndim) + "-dimensional array, got shape " +
                          py::str(py::tuple(a.attr("shape"))).cast<std::string>());
  }
  const char kind = a.dtype().kind();
  const bool numeric_empty = a.size() == 0 && (kind == 'f' || kind == 'i' || kind == 'u' || kind == 'b');
  if (kinds.find(kind) == std::string::npos && !numeric_empty) {
    const std::string expected = kinds == "b" ? "booleans" : kinds == "iu" ? "integers" : "numbers";
    throw py::type_error(what + " must be an array of " + expected + ", not of dtype " +
                         py::str(a.dtype()).cast<std::string>());
  }
  return a;
}

std::vector<std::int64_t> int64_vector(const py::handle& object, const std::string& what) {
  py::array a = checked_array(object, 1, "iu", what);
  if (a.dtype().kind() == 'u' && a.size() > 0) {
    const py::object max = a.attr("max")();
    if (max.cast<unsigned long long>() > static_cast<unsigned long long>(std::numeric_limits<std::int64_t>::max())) {
      throw py::value_error(what + " holds a value above the largest 64-bit signed integer");
    }
  }
  const auto values = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!values) throw py::type_error(what + ": cannot convert to int64");
  return std::vector<std::int64_t>(values.data(), values.data() + values.size());
}

}  // namespace dta::python

PYBIND11_MODULE(dta, m) {
  namespace py = pybind11;
  using namespace dta::python;
  m.doc() =
      "dta: dynamic multi-robot task allocation (docs/python.md).\n\n"
      "Scenarios (Scenario, generate), simulator runs with any allocator of `dta run` (Options, run,\n"
      "run_many, run_columns, allocator_names), allocators written in Python (Allocator, RobotView,\n"
      "ViewTask, ViewMessage, RunInfo, AllocatorError) and the exact solvers of `dta solve` on numpy\n"
      "arrays (knapsack, multiple_knapsack, linear_assignment). Bad input raises ValueError with the\n"
      "message the `dta` program prints, or TypeError for an argument of the wrong type.";
  // dta::Error is bad input: the program's exit code 1, Python's ValueError, same message
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const dta::Error& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def("data_dir", &dta::default_data_dir,
        "The folder of the capability data (uav_survey.csv, suitability.csv) that runs and the generator\n"
        "read: the environment variable DTA_DATA_DIR if set, else the source tree's data/. Read once, at\n"
        "the first run or generation.");
  m.attr("__version__") = DTA_VERSION;
  bind_scenarios(m);
  bind_runs(m);
  bind_allocators(m);
  bind_solvers(m);
}
