#include "solvers/lp_bound.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <utility>

#include "model/error.h"
#include "solvers/lp_engines.h"

namespace dta::solvers {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
void check_finite(double value, const std::string& what) {
  if (!std::isfinite(value)) throw Error(what + " must be finite, got " + std::to_string(value));
}

}  // namespace

void IpoptOptions::validate() const {
  if (!(tolerance > 0.0)) throw Error("IpoptOptions.tolerance must be > 0, got " + std::to_string(tolerance));
  if (max_iterations < 1) throw Error("IpoptOptions.max_iterations must be >= 1, got " + std::to_string(max_iterations));
  if (!(time_limit > 0.0)) throw Error("IpoptOptions.time_limit must be > 0 seconds, got " + std::to_string(time_limit));
}

void MkpLpOptions::validate() const { ipopt.validate(); }

void SparseLp::validate() const {
  if (cols < 0 || rows < 0) throw Error("SparseLp: cols and rows must be >= 0");
  const auto n = static_cast<std::size_t>(cols);
  const auto m = static_cast<std::size_t>(rows);
  if (objective.size() != n) throw Error("SparseLp.objective must have one entry per column");
  if (col_lower.size() != n || col_upper.size() != n) throw Error("SparseLp.col_lower and col_upper must have one entry per column");
  if (row_lower.size() != m || row_upper.size() != m) throw Error("SparseLp.row_lower and row_upper must have one entry per row");
  for (std::size_t k = 0; k < n; ++k) {
    check_finite(objective[k], "SparseLp.objective[" + std::to_string(k) + "]");
    if (std::isnan(col_lower[k]) || std::isnan(col_upper[k]) || col_lower[k] > col_upper[k] || col_lower[k] == kInf ||
        col_upper[k] == -kInf) {
      throw Error("SparseLp: bounds of column " + std::to_string(k) + " are empty or not numbers");
    }
  }
  for (std::size_t r = 0; r < m; ++r) {
    if (std::isnan(row_lower[r]) || std::isnan(row_upper[r]) || row_lower[r] > row_upper[r] || row_lower[r] == kInf ||
        row_upper[r] == -kInf) {
      throw Error("SparseLp: bounds of row " + std::to_string(r) + " are empty or not numbers");
    }
  }
  std::set<std::pair<int, int>> seen;
  for (const Entry& e : entries) {
    if (e.row < 0 || e.row >= rows || e.col < 0 || e.col >= cols) {
      throw Error("SparseLp.entries: (" + std::to_string(e.row) + ", " + std::to_string(e.col) + ") outside the matrix");
    }
    check_finite(e.value, "SparseLp.entries value");
    if (!seen.insert({e.row, e.col}).second) {
      throw Error("SparseLp.entries: (" + std::to_string(e.row) + ", " + std::to_string(e.col) + ") appears twice");
    }
  }
}

LpSolution solve_lp(const SparseLp& lp, const IpoptOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  lp.validate();
  LpSolution out;
  if (lp.cols == 0) {
    // nothing to choose: feasible exactly when 0 lies within every row's bounds
    out.row_duals.assign(static_cast<std::size_t>(lp.rows), 0.0);
    for (int r = 0; r < lp.rows; ++r) {
      if (lp.row_lower[static_cast<std::size_t>(r)] > 0.0 || lp.row_upper[static_cast<std::size_t>(r)] < 0.0) {
        out.status = SolveStatus::Infeasible;
      }
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  }

  // Ipopt runs in the LP-engines plugin, loaded on first use (solvers/lp_engines.h)
  std::string message;
  switch (lp_plugin::engines().solve_lp(lp, options, out, message)) {
    case lp_plugin::IpoptOutcome::Optimal:
      out.status = SolveStatus::Optimal;
      break;
    case lp_plugin::IpoptOutcome::Infeasible:
      out.status = SolveStatus::Infeasible;
      break;
    case lp_plugin::IpoptOutcome::Feasible:
      out.status = SolveStatus::Feasible;
      break;
    case lp_plugin::IpoptOutcome::Failed:
      throw Error(message);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

MkpLpResult mkp_lp_bound(const MkpInstance& instance, const MkpLpOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  options.validate();
  const int n = instance.items();
  const int m = instance.knapsacks();
  if (instance.weights.size() != static_cast<std::size_t>(n)) throw Error("MkpInstance: profits and weights differ in length");
  for (int i = 0; i < n; ++i) {
    if (instance.profits[static_cast<std::size_t>(i)] < 0 || instance.weights[static_cast<std::size_t>(i)] < 0) {
      throw Error("MkpInstance: item " + std::to_string(i) + " has a negative profit or weight");
    }
  }
  for (int j = 0; j < m; ++j) {
    if (instance.capacities[static_cast<std::size_t>(j)] < 0) {
      throw Error("MkpInstance: knapsack " + std::to_string(j) + " has a negative capacity");
    }
  }
  if (!instance.allowed.empty()) {
    if (instance.allowed.size() != static_cast<std::size_t>(n)) throw Error("MkpInstance.allowed must have one row per item");
    for (const auto& row : instance.allowed) {
      if (row.size() != static_cast<std::size_t>(m)) throw Error("MkpInstance.allowed must have one entry per knapsack");
    }
  }
  auto p = [&](int i) { return static_cast<double>(instance.profits[static_cast<std::size_t>(i)]); };
  auto w = [&](int i) { return static_cast<double>(instance.weights[static_cast<std::size_t>(i)]); };
  auto c = [&](int j) { return static_cast<double>(instance.capacities[static_cast<std::size_t>(j)]); };

  // one variable per usable pair; capacity rows then item rows, only those with a nonzero entry
  std::vector<std::pair<int, int>> pairs;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < m; ++j) {
      if (!instance.may_assign(i, j)) continue;
      if (options.drop_oversized_pairs && w(i) > c(j)) continue;
      pairs.emplace_back(i, j);
    }
  }
  std::vector<int> capacity_row(static_cast<std::size_t>(m), -1);
  std::vector<int> item_row(static_cast<std::size_t>(n), -1);
  SparseLp lp;
  lp.maximize = true;
  lp.cols = static_cast<int>(pairs.size());
  for (const auto& [i, j] : pairs) {
    if (w(i) > 0.0 && capacity_row[static_cast<std::size_t>(j)] < 0) {
      capacity_row[static_cast<std::size_t>(j)] = lp.rows++;
      lp.row_lower.push_back(-kInf);
      lp.row_upper.push_back(c(j));
    }
  }
  for (const auto& [i, j] : pairs) {
    if (item_row[static_cast<std::size_t>(i)] < 0) {
      item_row[static_cast<std::size_t>(i)] = lp.rows++;
      lp.row_lower.push_back(-kInf);
      lp.row_upper.push_back(1.0);
    }
  }
  for (int k = 0; k < lp.cols; ++k) {
    const auto [i, j] = pairs[static_cast<std::size_t>(k)];
    lp.objective.push_back(p(i));
    lp.col_lower.push_back(0.0);
    lp.col_upper.push_back(1.0);
    if (w(i) > 0.0) lp.entries.push_back({capacity_row[static_cast<std::size_t>(j)], k, w(i)});
    lp.entries.push_back({item_row[static_cast<std::size_t>(i)], k, 1.0});
  }

  const LpSolution sol = solve_lp(lp, options.ipopt);

  MkpLpResult result;
  result.status = sol.status;
  result.iterations = sol.iterations;
  // the fractional solution made exactly feasible: clipped to [0, 1], then each overfull
  // knapsack and each item shared beyond 1 scaled down (scaling down never breaks the other
  // constraints); Ipopt leaves violations of the order of its tolerances
  std::vector<double> x(static_cast<std::size_t>(lp.cols));
  for (int k = 0; k < lp.cols; ++k) x[static_cast<std::size_t>(k)] = std::clamp(sol.x[static_cast<std::size_t>(k)], 0.0, 1.0);
  std::vector<double> load(static_cast<std::size_t>(m), 0.0);
  for (int k = 0; k < lp.cols; ++k) load[static_cast<std::size_t>(pairs[static_cast<std::size_t>(k)].second)] += w(pairs[static_cast<std::size_t>(k)].first) * x[static_cast<std::size_t>(k)];
  for (int k = 0; k < lp.cols; ++k) {
    const auto [i, j] = pairs[static_cast<std::size_t>(k)];
    const double l = load[static_cast<std::size_t>(j)];
    if (w(i) > 0.0 && l > c(j)) x[static_cast<std::size_t>(k)] *= c(j) / l;
  }
  std::vector<double> share(static_cast<std::size_t>(n), 0.0);
  for (int k = 0; k < lp.cols; ++k) share[static_cast<std::size_t>(pairs[static_cast<std::size_t>(k)].first)] += x[static_cast<std::size_t>(k)];
  result.fraction.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(m), 0.0);
  double value = 0.0;
  for (int k = 0; k < lp.cols; ++k) {
    const auto [i, j] = pairs[static_cast<std::size_t>(k)];
    double& xk = x[static_cast<std::size_t>(k)];
    if (share[static_cast<std::size_t>(i)] > 1.0) xk /= share[static_cast<std::size_t>(i)];
    result.fraction[static_cast<std::size_t>(i) * static_cast<std::size_t>(m) + static_cast<std::size_t>(j)] = xk;
    value += p(i) * xk;
  }
  result.lp_value = value;

  // the weak-duality certificate: lambda_j >= 0 from Ipopt, mu_i the least value making every
  // dual constraint w_i lambda_j + mu_i >= p_i hold on the pairs of the LP
  result.capacity_duals.assign(static_cast<std::size_t>(m), 0.0);
  for (int j = 0; j < m; ++j) {
    const int r = capacity_row[static_cast<std::size_t>(j)];
    if (r >= 0) result.capacity_duals[static_cast<std::size_t>(j)] = std::max(0.0, sol.row_duals[static_cast<std::size_t>(r)]);
  }
  result.item_duals.assign(static_cast<std::size_t>(n), 0.0);
  for (const auto& [i, j] : pairs) {
    double& mu = result.item_duals[static_cast<std::size_t>(i)];
    mu = std::max(mu, p(i) - w(i) * result.capacity_duals[static_cast<std::size_t>(j)]);
  }
  double bound = 0.0;
  for (int j = 0; j < m; ++j) bound += c(j) * result.capacity_duals[static_cast<std::size_t>(j)];
  for (int i = 0; i < n; ++i) bound += result.item_duals[static_cast<std::size_t>(i)];
  result.bound = bound;
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace dta::solvers
