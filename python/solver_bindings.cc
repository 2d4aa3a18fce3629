// dta.knapsack, dta.multiple_knapsack, dta.linear_assignment: the exact solvers of `dta solve
// kp|mkp|lap` (docs/solvers.md) on numpy arrays, their results as the keys of `dta solve
// --format json`.
#include <pybind11/stl.h>

#include "python/bindings.h"
#include "solvers/assignment.h"
#include "solvers/knapsack.h"
#include "solvers/mkp.h"

namespace dta::python {

namespace {

using solvers::to_string;

template <typename T>
py::array_t<std::int64_t> int64_array(const std::vector<T>& values) {
  return readonly_array(std::vector<std::int64_t>(values.begin(), values.end()));
}

// a two-dimensional table of booleans (or integers 0 and 1), row-major, with its shape
std::vector<bool> bool_matrix(const py::handle& object, const std::string& what, py::ssize_t& rows, py::ssize_t& cols) {
  py::array a = checked_array(object, 2, "biu", what);
  rows = a.shape(0);
  cols = a.shape(1);
  const auto values = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!values) throw py::type_error(what + ": cannot convert to booleans");
  std::vector<bool> out(static_cast<std::size_t>(values.size()));
  for (py::ssize_t i = 0; i < values.size(); ++i) {
    const std::int64_t v = values.data()[i];
    if (v != 0 && v != 1) throw py::value_error(what + " must hold booleans (or 0 and 1), found " + std::to_string(v));
    out[static_cast<std::size_t>(i)] = v == 1;
  }
  return out;
}

}  // namespace

void bind_solvers(py::module_& m) {
  m.def(
      "knapsack",
      [](const py::object& profits, const py::object& weights, std::int64_t capacity, std::int64_t node_limit,
         double time_limit) {
        solvers::KnapsackInstance kp;
        kp.profits = int64_vector(profits, "profits");
        kp.weights = int64_vector(weights, "weights");
        kp.capacity = capacity;
        solvers::KnapsackOptions options;
        options.node_limit = node_limit;
        options.time_limit_seconds = time_limit;
        solvers::KnapsackResult r;
        {
          py::gil_scoped_release release;
          r = solvers::solve_knapsack(kp, options);
        }
        py::dict d;
        d["problem"] = "kp";
        d["status"] = to_string(r.status);
        d["value"] = r.value;
        d["bound"] = r.upper_bound;
        d["selected"] = int64_array(r.selected);
        d["nodes"] = r.nodes;
        d["seconds"] = r.seconds;
        return d;
      },
      py::arg("profits"), py::arg("weights"), py::arg("capacity"), py::kw_only(), py::arg("node_limit") = 0,
      py::arg("time_limit") = 0.0,
      "The 0-1 knapsack max sum p_i x_i s.t. sum w_i x_i <= capacity, solved as `dta solve kp` solves\n"
      "it (the expanding-core algorithm, docs/solvers.md).\n\n"
      "profits, weights: one-dimensional integer arrays of one length, values >= 0; capacity >= 0.\n"
      "node_limit (states, 0: none) and time_limit (seconds, 0: none) as --node-limit, --time-limit.\n"
      "Returns the keys of `dta solve kp --format json`: problem, status (\"optimal\", or \"feasible\"\n"
      "when a limit stopped it), value, bound (proven upper bound), selected (the chosen item indices,\n"
      "ascending, int64 array), nodes, seconds.");

  m.def(
      "multiple_knapsack",
      [](const py::object& profits, const py::object& weights, const py::object& capacities,
         const py::object& allowed, std::int64_t node_limit, double time_limit) {
        solvers::MkpInstance mkp;
        mkp.profits = int64_vector(profits, "profits");
        mkp.weights = int64_vector(weights, "weights");
        mkp.capacities = int64_vector(capacities, "capacities");
        if (!allowed.is_none()) {
          py::ssize_t rows = 0, cols = 0;
          const std::vector<bool> table = bool_matrix(allowed, "allowed", rows, cols);
          if (rows != static_cast<py::ssize_t>(mkp.profits.size()) || cols != static_cast<py::ssize_t>(mkp.capacities.size())) {
            throw py::value_error("allowed must have shape (items, knapsacks) = (" + std::to_string(mkp.profits.size()) +
                                  ", " + std::to_string(mkp.capacities.size()) + "), got (" + std::to_string(rows) +
                                  ", " + std::to_string(cols) + ")");
          }
          mkp.allowed.assign(static_cast<std::size_t>(rows), std::vector<bool>(static_cast<std::size_t>(cols)));
          for (py::ssize_t i = 0; i < rows; ++i) {
            for (py::ssize_t j = 0; j < cols; ++j) {
              mkp.allowed[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] =
                  table[static_cast<std::size_t>(i * cols + j)];
            }
          }
        }
        solvers::MkpOptions options;
        options.node_limit = node_limit;
        options.time_limit_seconds = time_limit;
        solvers::MkpResult r;
        {
          py::gil_scoped_release release;
          r = solvers::solve_mkp(mkp, options);
        }
        py::dict d;
        d["problem"] = "mkp";
        d["status"] = to_string(r.status);
        d["value"] = r.value;
        d["bound"] = r.upper_bound;
        d["assignment"] = int64_array(r.assignment);
        d["nodes"] = r.nodes;
        d["seconds"] = r.seconds;
        return d;
      },
      py::arg("profits"), py::arg("weights"), py::arg("capacities"), py::arg("allowed") = py::none(), py::kw_only(),
      py::arg("node_limit") = 0, py::arg("time_limit") = 0.0,
      "The 0-1 multiple knapsack with assignment restrictions, solved as `dta solve mkp` solves it\n"
      "(branch and bound, docs/solvers.md).\n\n"
      "profits, weights: integer arrays of the items; capacities: one per knapsack; all >= 0.\n"
      "allowed: None (no restrictions) or a boolean array of shape (items, knapsacks), True where the\n"
      "item may go into the knapsack. node_limit and time_limit (0: none) as in knapsack().\n"
      "Returns the keys of `dta solve mkp --format json`: problem, status, value, bound, assignment\n"
      "(per item its knapsack index, -1 left out; int64 array), nodes, seconds.");

  m.def(
      "linear_assignment",
      [](const py::object& cost, const py::object& forbidden, bool maximize) {
        py::array a = checked_array(cost, 2, "fiu", "cost");
        const auto values = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
        if (!values) throw py::type_error("cost: cannot convert to float64");
        solvers::AssignmentInstance lap;
        lap.rows = static_cast<int>(a.shape(0));
        lap.cols = static_cast<int>(a.shape(1));
        if (a.shape(0) != lap.rows || a.shape(1) != lap.cols) throw py::value_error("cost: too many rows or columns");
        lap.cost.assign(values.data(), values.data() + values.size());
        if (!forbidden.is_none()) {
          py::ssize_t rows = 0, cols = 0;
          lap.forbidden = bool_matrix(forbidden, "forbidden", rows, cols);
          if (rows != a.shape(0) || cols != a.shape(1)) {
            throw py::value_error("forbidden must have the shape of cost, (" + std::to_string(lap.rows) + ", " +
                                  std::to_string(lap.cols) + "), got (" + std::to_string(rows) + ", " +
                                  std::to_string(cols) + ")");
          }
        }
        lap.maximize = maximize;
        solvers::AssignmentResult r;
        {
          py::gil_scoped_release release;
          r = solvers::solve_assignment(lap);
        }
        const bool assigned = r.status != solvers::SolveStatus::Infeasible;
        py::dict d;
        d["problem"] = "lap";
        d["status"] = to_string(r.status);
        d["value"] = assigned ? py::object(py::float_(r.total_cost)) : py::object(py::none());
        d["bound"] = assigned ? py::object(py::float_(r.dual_bound)) : py::object(py::none());
        d["assignment"] = int64_array(r.row_to_col);
        d["col_to_row"] = int64_array(r.col_to_row);
        d["seconds"] = r.seconds;
        return d;
      },
      py::arg("cost"), py::arg("forbidden") = py::none(), py::kw_only(), py::arg("maximize") = false,
      "Linear assignment on a rows x cols cost matrix (either may be the larger), solved as `dta solve\n"
      "lap` solves it (Jonker-Volgenant, docs/solvers.md): every row to a distinct column if rows <=\n"
      "cols, else every column to a distinct row, minimising (maximize=True: maximising) the total.\n\n"
      "cost: a two-dimensional array of numbers, finite on every allowed pair. forbidden: None or a\n"
      "boolean array of cost's shape, True where the pair may not be used.\n"
      "Returns the keys of `dta solve lap --format json`: problem, status (\"optimal\", \"feasible\": not\n"
      "certified, or \"infeasible\"), value and bound (the certified dual objective; None when\n"
      "infeasible), assignment (row -> column, -1 unassigned; int64 array), seconds; and col_to_row.");
}

}  // namespace dta::python
