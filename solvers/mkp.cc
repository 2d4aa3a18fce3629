// 0-1 multiple knapsack, the public entry points of solvers/mkp.h: validation, solve_mkp (the
// reduced core and its search, mkp_core.h and mkp_search.h) and the subset DP. The bounds on a
// whole instance are in mkp_bounds.cc, the heuristic in mkp_heuristics.cc.
#include "solvers/mkp.h"

#include <cmath>
#include <string>

#include "model/error.h"
#include "solvers/mkp_core.h"
#include "solvers/mkp_search.h"

namespace dta::solvers {

namespace {

using mkp_internal::build_core;
using mkp_internal::Clock;
using mkp_internal::Core;
using mkp_internal::kInf;
using mkp_internal::Search;
using mkp_internal::seconds_since;
using mkp_internal::sz;
using mkp_internal::to_original;

std::string field(const char* name, int index) {
  return std::string(name) + "[" + std::to_string(index) + "]";
}

}  // namespace

void MkpOptions::validate() const {
  if (node_limit < 0)
    throw Error("MkpOptions.node_limit must be >= 0 (0: no limit), got " +
                std::to_string(node_limit));
  if (!(time_limit_seconds >= 0.0) || std::isinf(time_limit_seconds)) {
    throw Error("MkpOptions.time_limit_seconds must be a finite number >= 0 (0: no limit), got " +
                std::to_string(time_limit_seconds));
  }
  if (lagrangian_root_iterations < 0) {
    throw Error("MkpOptions.lagrangian_root_iterations must be >= 0, got " +
                std::to_string(lagrangian_root_iterations));
  }
  if (lagrangian_node_iterations < 0) {
    throw Error("MkpOptions.lagrangian_node_iterations must be >= 0, got " +
                std::to_string(lagrangian_node_iterations));
  }
  if (lagrangian_max_items < 0) {
    throw Error("MkpOptions.lagrangian_max_items must be >= 0, got " +
                std::to_string(lagrangian_max_items));
  }
  if (dw_root_rounds < 0) {
    throw Error("MkpOptions.dw_root_rounds must be >= 0, got " + std::to_string(dw_root_rounds));
  }
  if (lagrangian_node_iterations_dw < 0) {
    throw Error("MkpOptions.lagrangian_node_iterations_dw must be >= 0, got " +
                std::to_string(lagrangian_node_iterations_dw));
  }
}

void validate(const MkpInstance& in) {
  const std::size_t n = in.profits.size();
  if (in.weights.size() != n) {
    throw Error("mkp instance: " + std::to_string(n) + " profits but " +
                std::to_string(in.weights.size()) + " weights");
  }
  std::int64_t ps = 0, ws = 0, cs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const int ii = static_cast<int>(i);
    if (in.profits[i] < 0)
      throw Error("mkp instance: " + field("profits", ii) + " is negative (" +
                  std::to_string(in.profits[i]) + ")");
    if (in.weights[i] < 0)
      throw Error("mkp instance: " + field("weights", ii) + " is negative (" +
                  std::to_string(in.weights[i]) + ")");
    if (in.profits[i] > kInf - ps)
      throw Error("mkp instance: the sum of the profits overflows 64-bit integers");
    if (in.weights[i] > kInf - ws)
      throw Error("mkp instance: the sum of the weights overflows 64-bit integers");
    ps += in.profits[i];
    ws += in.weights[i];
  }
  for (std::size_t j = 0; j < in.capacities.size(); ++j) {
    const std::int64_t c = in.capacities[j];
    if (c < 0)
      throw Error("mkp instance: " + field("capacities", static_cast<int>(j)) + " is negative (" +
                  std::to_string(c) + ")");
    if (c > kInf - cs)
      throw Error("mkp instance: the sum of the capacities overflows 64-bit integers");
    cs += c;
  }
  if (!in.allowed.empty()) {
    if (in.allowed.size() != n) {
      throw Error("mkp instance: allowed has " + std::to_string(in.allowed.size()) + " rows for " +
                  std::to_string(n) + " items");
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (in.allowed[i].size() != in.capacities.size()) {
        throw Error("mkp instance: " + field("allowed", static_cast<int>(i)) + " has " +
                    std::to_string(in.allowed[i].size()) + " entries for " +
                    std::to_string(in.capacities.size()) + " knapsacks");
      }
    }
  }
}

bool mkp_is_feasible(const MkpInstance& in, const std::vector<int>& assignment) {
  if (assignment.size() != in.profits.size()) return false;
  std::vector<std::int64_t> load(in.capacities.size(), 0);
  for (int i = 0; i < in.items(); ++i) {
    const int j = assignment[sz(i)];
    if (j == -1) continue;
    if (j < 0 || j >= in.knapsacks() || !in.may_assign(i, j)) return false;
    load[sz(j)] += in.weights[sz(i)];
    if (load[sz(j)] > in.capacities[sz(j)]) return false;
  }
  return true;
}

std::int64_t mkp_value(const MkpInstance& in, const std::vector<int>& assignment) {
  std::int64_t v = 0;
  for (std::size_t i = 0; i < assignment.size() && i < in.profits.size(); ++i) {
    if (assignment[i] >= 0) v += in.profits[i];
  }
  return v;
}

MkpResult solve_mkp(const MkpInstance& in, const MkpOptions& options) {
  const auto start = Clock::now();
  validate(in);
  options.validate();
  const Core core = build_core(in);
  Search search(core, options, start);
  search.run();
  MkpResult r;
  r.assignment = to_original(core, search.incumbent.bin_of_item);
  r.value = core.fixed_value + search.incumbent.value;
  r.upper_bound = core.fixed_value + search.upper_bound;
  r.status = search.complete ? SolveStatus::Optimal : SolveStatus::Feasible;
  if (r.value == r.upper_bound) r.status = SolveStatus::Optimal;
  r.nodes = search.nodes;
  r.seconds = seconds_since(start);
  return r;
}

MkpResult solve_mkp_dp(const MkpInstance& in) {
  const auto start = Clock::now();
  validate(in);
  const int n = in.items();
  const int m = in.knapsacks();
  if (n > 14)
    throw Error("solve_mkp_dp: " + std::to_string(n) + " items; the subset DP takes at most 14");
  if (m > 32)
    throw Error("solve_mkp_dp: " + std::to_string(m) +
                " knapsacks; the subset DP takes at most 32");
  const std::size_t full = (std::size_t{1} << n) - 1;
  // weight and profit of every subset
  std::vector<std::int64_t> wsum(full + 1, 0), psum(full + 1, 0);
  for (std::size_t s = 1; s <= full; ++s) {
    const int i = __builtin_ctzll(s);
    wsum[s] = wsum[s & (s - 1)] + in.weights[sz(i)];
    psum[s] = psum[s & (s - 1)] + in.profits[sz(i)];
  }
  // f[u]: best profit of the knapsacks done so far using items of u only
  std::vector<std::int64_t> f(full + 1, 0), g(full + 1, 0);
  std::vector<std::vector<std::uint16_t>> choice(sz(m), std::vector<std::uint16_t>(full + 1, 0));
  std::vector<std::uint8_t> fits(full + 1, 0);
  for (int j = 0; j < m; ++j) {
    std::size_t allowed_mask = 0;
    for (int i = 0; i < n; ++i) {
      if (in.may_assign(i, j)) allowed_mask |= std::size_t{1} << i;
    }
    for (std::size_t s = 0; s <= full; ++s) {
      fits[s] = ((s & ~allowed_mask) == 0 && wsum[s] <= in.capacities[sz(j)]) ? 1 : 0;
    }
    for (std::size_t u = 0; u <= full; ++u) {
      std::int64_t best = f[u];
      std::size_t arg = 0;
      for (std::size_t t = u; t != 0; t = (t - 1) & u) {
        if (fits[t] && psum[t] + f[u & ~t] > best) {
          best = psum[t] + f[u & ~t];
          arg = t;
        }
      }
      g[u] = best;
      choice[sz(j)][u] = static_cast<std::uint16_t>(arg);
    }
    std::swap(f, g);
  }
  MkpResult r;
  r.assignment.assign(sz(n), -1);
  std::size_t u = full;
  for (int j = m; j-- > 0;) {
    const std::size_t t = choice[sz(j)][u];
    for (int i = 0; i < n; ++i) {
      if ((t >> i) & 1U) r.assignment[sz(i)] = j;
    }
    u &= ~t;
  }
  r.value = f[full];
  r.upper_bound = r.value;
  r.status = SolveStatus::Optimal;
  r.seconds = seconds_since(start);
  return r;
}

}  // namespace dta::solvers
