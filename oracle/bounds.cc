#include "oracle/bounds.h"

#include <algorithm>
#include <cmath>
#include <mutex>

#include "model/error.h"
#include "solvers/assignment.h"
#include "solvers/matching.h"

namespace dta {

namespace {

std::size_t sz(int v) { return static_cast<std::size_t>(v); }

// Ipopt's linear solver (MUMPS) is not reentrant: concurrent solves from several threads
// crash it, so the LP bounds of parallel studies take turns
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

}  // namespace

void BoundOptions::validate() const {
  oracle.validate();
  mkp.validate();
}

std::int64_t BoundReport::best() const {
  std::int64_t b = std::min(eligible, mkp);
  if (matching) b = std::min(b, *matching);
  if (lp) b = std::min(b, static_cast<std::int64_t>(std::floor(*lp + 1e-7)));
  if (route) b = std::min(b, *route);
  return b;
}

const char* BoundReport::best_name() const {
  const std::int64_t b = best();
  if (route && *route == b) return "route";
  if (mkp == b) return "mkp";
  if (matching && *matching == b) return "matching";
  if (lp && static_cast<std::int64_t>(std::floor(*lp + 1e-7)) == b) return "lp";
  return "eligible";
}

std::int64_t matching_bound(const solvers::MkpInstance& mkp) {
  const int n = mkp.items(), m = mkp.knapsacks();
  // k_j: the most items allowed in j whose smallest weights fit its capacity
  std::vector<int> copies(sz(m), 0);
  for (int j = 0; j < m; ++j) {
    std::vector<std::int64_t> w;
    for (int i = 0; i < n; ++i) {
      if (mkp.may_assign(i, j) && mkp.profits[sz(i)] > 0) w.push_back(mkp.weights[sz(i)]);
    }
    std::sort(w.begin(), w.end());
    std::int64_t used = 0;
    for (std::int64_t x : w) {
      if (used + x > mkp.capacities[sz(j)]) break;
      used += x;
      ++copies[sz(j)];
    }
  }
  // columns: the copies of every robot
  std::vector<int> col_robot;
  for (int j = 0; j < m; ++j) col_robot.insert(col_robot.end(), sz(copies[sz(j)]), j);
  const int cols = static_cast<int>(col_robot.size());
  if (n == 0 || cols == 0) return 0;
  auto compatible = [&](int i, int c) {
    const int j = col_robot[sz(c)];
    return mkp.may_assign(i, j) && mkp.profits[sz(i)] > 0 && mkp.weights[sz(i)] <= mkp.capacities[sz(j)];
  };
  bool equal = true;
  for (std::int64_t p : mkp.profits) equal = equal && (p == mkp.profits.front());
  if (equal) {
    // every task worth the same: the size of a maximum matching, times the profit
    std::vector<std::pair<int, int>> pairs;
    for (int i = 0; i < n; ++i) {
      for (int c = 0; c < cols; ++c) {
        if (compatible(i, c)) pairs.emplace_back(i, c);
      }
    }
    const solvers::MatchingResult r = solvers::maximum_matching(solvers::compatibility_matrix(n, cols, pairs));
    return static_cast<std::int64_t>(r.size) * mkp.profits.front();
  }
  // weighted: tasks x (copies + one private "left out" column per task), maximise the profit
  solvers::AssignmentInstance a;
  a.rows = n;
  a.cols = cols + n;
  a.maximize = true;
  a.cost.assign(sz(a.rows) * sz(a.cols), 0.0);
  a.forbidden.assign(a.cost.size(), true);
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < cols; ++c) {
      if (!compatible(i, c)) continue;
      a.forbidden[sz(i) * sz(a.cols) + sz(c)] = false;
      a.cost[sz(i) * sz(a.cols) + sz(c)] = static_cast<double>(mkp.profits[sz(i)]);
    }
    a.forbidden[sz(i) * sz(a.cols) + sz(cols + i)] = false;
  }
  const solvers::AssignmentResult r = solvers::solve_assignment(a);
  if (r.status == solvers::SolveStatus::Infeasible) throw Error("matching bound: the assignment solve failed");
  // profits are integers; the sum of doubles is exact below 2^53. An uncertified assignment
  // bounds nothing: its certified dual bound, rounded down to an integer, does
  if (r.status == solvers::SolveStatus::Optimal) return static_cast<std::int64_t>(std::llround(r.total_cost));
  return static_cast<std::int64_t>(std::floor(r.dual_bound));
}

BoundReport compute_bounds(const Scenario& scenario, const UtilityFunction& utility, const BoundOptions& options) {
  options.validate();
  BoundReport b;
  const solvers::MkpInstance mkp = bound_model_mkp(scenario, utility, options.oracle.model);

  // eligible: tasks some robot suits
  for (int i = 0; i < mkp.items(); ++i) {
    bool some = false;
    for (int j = 0; j < mkp.knapsacks() && !some; ++j) some = mkp.may_assign(i, j);
    if (some) b.eligible += mkp.profits[sz(i)];
  }

  const solvers::MkpResult r = solvers::solve_mkp(mkp, options.mkp);
  b.mkp = r.upper_bound;
  b.mkp_value = r.value;
  b.mkp_proven = r.status == solvers::SolveStatus::Optimal;
  b.mkp_nodes = r.nodes;

  if (options.matching) b.matching = matching_bound(mkp);

  if (options.lp) {
    bool any_pair = false;
    for (int i = 0; i < mkp.items() && !any_pair; ++i) {
      for (int j = 0; j < mkp.knapsacks() && !any_pair; ++j) {
        any_pair = mkp.may_assign(i, j) && mkp.profits[sz(i)] > 0 && mkp.weights[sz(i)] <= mkp.capacities[sz(j)];
      }
    }
    if (!any_pair) {
      b.lp = 0.0;
    } else {
      solvers::MkpLpOptions lo;
      lo.drop_oversized_pairs = true;
      const std::lock_guard<std::mutex> lock(ipopt_mutex());
      b.lp = solvers::mkp_lp_bound(mkp, lo).bound;
    }
  }

  if (options.route && route_oracle_applies(scenario, options.oracle.route)) {
    b.route = route_bound(scenario, utility, options.oracle);
  }
  return b;
}

}  // namespace dta
