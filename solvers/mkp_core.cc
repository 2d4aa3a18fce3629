// The reduced instance of the multiple knapsack solver (see mkp_core.h): items that cannot
// matter left out, items of weight 0 placed, the rest in decreasing efficiency, and the
// classes of interchangeable knapsacks.
#include "solvers/mkp_core.h"

#include <algorithm>
#include <numeric>

namespace dta::solvers::mkp_internal {

Core build_core(const MkpInstance& in) {
  Core core;
  core.m = in.knapsacks();
  core.capacity = in.capacities;
  const int n_all = in.items();
  core.fixed_assignment.assign(sz(n_all), -1);
  std::vector<int> active;
  for (int i = 0; i < n_all; ++i) {
    const std::int64_t p = in.profits[sz(i)];
    const std::int64_t w = in.weights[sz(i)];
    if (p <= 0) continue;
    int first = -1;
    for (int j = 0; j < core.m && first < 0; ++j) {
      if (in.may_assign(i, j) && w <= in.capacities[sz(j)]) first = j;
    }
    if (first < 0) continue;
    if (w == 0) {
      core.fixed_assignment[sz(i)] = first;
      core.fixed_value += p;
      continue;
    }
    active.push_back(i);
  }
  // decreasing efficiency, then decreasing weight, then index (deterministic); the ratio in
  // floating point decides when it is clearly apart, the exact cross product otherwise
  // (the key carries profit and weight so that the comparisons read no other array)
  struct Key {
    double e;
    std::int64_t p;
    std::int64_t w;
    int i;
  };
  std::vector<Key> keys(active.size());
  for (std::size_t q = 0; q < active.size(); ++q) {
    const int i = active[q];
    const std::int64_t p = in.profits[sz(i)], w = in.weights[sz(i)];
    keys[q] = {static_cast<double>(p) / static_cast<double>(w), p, w, i};
  }
  std::sort(keys.begin(), keys.end(), [](const Key& ka, const Key& kb) {
    if (ka.e > kb.e * (1.0 + 1e-9)) return true;
    if (kb.e > ka.e * (1.0 + 1e-9)) return false;
    if (more_efficient(ka.p, ka.w, kb.p, kb.w)) return true;
    if (more_efficient(kb.p, kb.w, ka.p, ka.w)) return false;
    if (ka.w != kb.w) return ka.w > kb.w;
    return ka.i < kb.i;
  });
  for (std::size_t q = 0; q < active.size(); ++q) active[q] = keys[q].i;
  core.n = static_cast<int>(active.size());
  core.original_index = active;
  core.weight.resize(sz(core.n));
  core.profit.resize(sz(core.n));
  core.allowed_table.assign(sz(core.n) * sz(core.m), 0);
  // (fitting[j]: how many items may go into j, counted in the same pass)
  const bool unrestricted = in.allowed.empty();
  std::vector<int> fitting(sz(core.m), 0);
  for (int k = 0; k < core.n; ++k) {
    const Key& key = keys[sz(k)];
    core.weight[sz(k)] = key.w;
    core.profit[sz(k)] = key.p;
    std::uint8_t* row = core.allowed_table.data() + sz(k) * sz(core.m);
    for (int j = 0; j < core.m; ++j) {
      const bool ok =
          (unrestricted || in.allowed[sz(key.i)][sz(j)]) && key.w <= core.capacity[sz(j)];
      row[sz(j)] = ok ? 1 : 0;
      fitting[sz(j)] += ok ? 1 : 0;
    }
  }
  // classes of knapsacks by their allowed columns; capacity does not matter for symmetry,
  // since two knapsacks with equal residual capacity and equal columns are interchangeable
  core.knapsack_class.assign(sz(core.m), -1);
  int classes = 0;
  if (unrestricted) {
    // no restrictions: the items fitting j are those of weight <= c_j, nested sets, so two
    // columns are equal when they hold as many items
    for (int j = 0; j < core.m; ++j) {
      if (core.knapsack_class[sz(j)] >= 0) continue;
      core.knapsack_class[sz(j)] = classes;
      for (int j2 = j + 1; j2 < core.m; ++j2) {
        if (core.knapsack_class[sz(j2)] < 0 && fitting[sz(j2)] == fitting[sz(j)])
          core.knapsack_class[sz(j2)] = classes;
      }
      ++classes;
    }
    return core;
  }
  for (int j = 0; j < core.m; ++j) {
    if (core.knapsack_class[sz(j)] >= 0) continue;
    core.knapsack_class[sz(j)] = classes;
    for (int j2 = j + 1; j2 < core.m; ++j2) {
      if (core.knapsack_class[sz(j2)] >= 0) continue;
      bool same = true;
      for (int k = 0; k < core.n && same; ++k) same = core.allowed(k, j) == core.allowed(k, j2);
      if (same) core.knapsack_class[sz(j2)] = classes;
    }
    ++classes;
  }
  return core;
}

std::vector<int> all_items(const Core& core) {
  std::vector<int> v(sz(core.n));
  std::iota(v.begin(), v.end(), 0);
  return v;
}

std::int64_t core_value(const Core& core, const std::vector<int>& bin) {
  std::int64_t v = 0;
  for (int i = 0; i < core.n; ++i) {
    if (bin[sz(i)] >= 0) v += core.profit[sz(i)];
  }
  return v;
}

std::vector<int> to_original(const Core& core, const std::vector<int>& bin) {
  std::vector<int> a = core.fixed_assignment;
  for (int k = 0; k < core.n; ++k) a[sz(core.original_index[sz(k)])] = bin[sz(k)];
  return a;
}

}  // namespace dta::solvers::mkp_internal
