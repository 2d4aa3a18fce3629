// Linear assignment (rectangular, with forbidden pairs, minimise or maximise).
//
// Problem: a rows x cols cost matrix c with some pairs forbidden. If rows <= cols, assign every
// row to a distinct column (some columns stay free); otherwise assign every column to a distinct
// row. Minimise (or maximise) the sum of the costs of the assigned pairs; forbidden pairs are
// never used. If forbidden pairs leave no complete assignment the status is Infeasible.
//
// Method: shortest augmenting paths with dual potentials in the style of Jonker & Volgenant:
// column reduction with reduction transfer (square matrices), two passes of augmenting row
// reduction, then for each row still free a Dijkstra-like search for the shortest augmenting
// path over reduced costs c_ij - v_j, with the potentials updated after each augmentation.
// A wider matrix is solved directly (free columns keep potential 0); a taller one is transposed.
// Complexity: O(n^2 m) time in the worst case for n = min(rows, cols), m = max(rows, cols)
// (O(n^3) square), O(n m) memory beyond the matrix.
//
// Duals: on an optimal minimisation, u_i + v_j <= c_ij on every allowed pair, = c_ij on every
// assigned pair; on the larger side, the entries left unassigned have dual 0 and the others
// are <= 0. For maximisation the inequalities flip (u_i + v_j >= c_ij, entries >= 0). The
// optimal cost equals sum_i u_i + sum_j v_j.
//
// Certificate: the returned duals satisfy those constraints in exact arithmetic, not only up to
// rounding (each u_i is recomputed from the column duals with every difference rounded down),
// and dual_bound, their sum rounded the safe way, is a bound on the true optimum whatever the
// costs' magnitudes. Where costs lie many magnitudes apart (1 beside 1e100), the solver's own
// potentials cannot carry the optimum's precision; the duals are then recomputed from the
// assignment by shortest paths over its exchange graph. The status is Optimal when the bound
// meets the assignment's cost to within 1e-9 of the sum of the assigned costs' magnitudes, and
// Feasible (an assignment whose optimality is not certified; dual_bound still valid) otherwise.
//
// Usage:
//   dta::solvers::AssignmentInstance lap;
//   lap.rows = 2; lap.cols = 3; lap.cost = {4, 1, 3, 2, 0, 5};
//   auto r = dta::solvers::solve_assignment(lap);   // r.row_to_col = {1, 0}, r.total_cost = 3
//   if (r.status == dta::solvers::SolveStatus::Optimal) use(r.row_to_col);
//
// Reference: R. Jonker and A. Volgenant, "A shortest augmenting path algorithm for dense and
// sparse linear assignment problems", Computing 38 (1987) 325-340.
#pragma once

#include <vector>

#include "solvers/problems.h"

namespace dta::solvers {

struct AssignmentOptions {
  // initialise square problems by column reduction and reduction transfer (JV phase 1);
  // rectangular problems always start from zero column potentials
  bool column_reduction = true;
  // passes of augmenting row reduction before the shortest-path phase (0 to 10)
  int row_reduction_passes = 2;
  // throws dta::Error naming the bad field
  void validate() const;
};

struct AssignmentResult {
  SolveStatus status = SolveStatus::Optimal;  // Optimal, Feasible (not certified) or Infeasible
  // row -> column, -1 for a row left unassigned (only when rows > cols); valid unless Infeasible
  std::vector<int> row_to_col;
  // column -> row, -1 for a column left unassigned (only when cols > rows); valid unless Infeasible
  std::vector<int> col_to_row;
  // sum of the costs of the assigned pairs (in the instance's sense); valid unless Infeasible
  double total_cost = 0.0;
  // a lower bound on the minimum (upper on the maximum) that holds in exact arithmetic: the
  // dual objective of row_duals and col_duals; valid unless Infeasible
  double dual_bound = 0.0;
  // dual values: one per row and one per column (see the header comment); valid unless Infeasible
  std::vector<double> row_duals;
  std::vector<double> col_duals;
  // wall time of the solve, seconds
  double seconds = 0.0;
};

// Solves the instance exactly. Throws dta::Error on a malformed instance (sizes that do not
// match, a cost that is not finite on an allowed pair).
AssignmentResult solve_assignment(const AssignmentInstance& instance, const AssignmentOptions& options = {});

}  // namespace dta::solvers
