// The reduced instance of the multiple knapsack solver (see mkp_core.h): items that cannot
// matter left out, items of weight 0 placed, the rest in decreasing efficiency, and the
// classes of interchangeable knapsacks.
#include "solvers/mkp_core.h"

#include <algorithm>
#include <numeric>

namespace dta::solvers::mkp_internal {

Core build_core(const MkpInstance& in) {
  Core c;
  c.m = in.knapsacks();
  c.cap = in.capacities;
  const int n_all = in.items();
  c.fixed.assign(sz(n_all), -1);
  std::vector<int> active;
  for (int i = 0; i < n_all; ++i) {
    const std::int64_t p = in.profits[sz(i)];
    const std::int64_t w = in.weights[sz(i)];
    if (p <= 0) continue;
    int first = -1;
    for (int j = 0; j < c.m && first < 0; ++j) {
      if (in.may_assign(i, j) && w <= in.capacities[sz(j)]) first = j;
    }
    if (first < 0) continue;
    if (w == 0) {
      c.fixed[sz(i)] = first;
      c.fixed_value += p;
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
  c.n = static_cast<int>(active.size());
  c.orig = active;
  c.w.resize(sz(c.n));
  c.p.resize(sz(c.n));
  c.allow.assign(sz(c.n) * sz(c.m), 0);
  // (fitting[j]: how many items may go into j, counted in the same pass)
  const bool unrestricted = in.allowed.empty();
  std::vector<int> fitting(sz(c.m), 0);
  for (int k = 0; k < c.n; ++k) {
    const Key& key = keys[sz(k)];
    c.w[sz(k)] = key.w;
    c.p[sz(k)] = key.p;
    std::uint8_t* row = c.allow.data() + sz(k) * sz(c.m);
    for (int j = 0; j < c.m; ++j) {
      const bool ok = (unrestricted || in.allowed[sz(key.i)][sz(j)]) && key.w <= c.cap[sz(j)];
      row[sz(j)] = ok ? 1 : 0;
      fitting[sz(j)] += ok ? 1 : 0;
    }
  }
  // classes of knapsacks by their allowed columns; capacity does not matter for symmetry,
  // since two knapsacks with equal residual capacity and equal columns are interchangeable
  c.bin_class.assign(sz(c.m), -1);
  int classes = 0;
  if (unrestricted) {
    // no restrictions: the items fitting j are those of weight <= c_j, nested sets, so two
    // columns are equal when they hold as many items
    for (int j = 0; j < c.m; ++j) {
      if (c.bin_class[sz(j)] >= 0) continue;
      c.bin_class[sz(j)] = classes;
      for (int j2 = j + 1; j2 < c.m; ++j2) {
        if (c.bin_class[sz(j2)] < 0 && fitting[sz(j2)] == fitting[sz(j)]) c.bin_class[sz(j2)] = classes;
      }
      ++classes;
    }
    return c;
  }
  for (int j = 0; j < c.m; ++j) {
    if (c.bin_class[sz(j)] >= 0) continue;
    c.bin_class[sz(j)] = classes;
    for (int j2 = j + 1; j2 < c.m; ++j2) {
      if (c.bin_class[sz(j2)] >= 0) continue;
      bool same = true;
      for (int k = 0; k < c.n && same; ++k) same = c.allowed(k, j) == c.allowed(k, j2);
      if (same) c.bin_class[sz(j2)] = classes;
    }
    ++classes;
  }
  return c;
}

std::vector<int> all_items(const Core& c) {
  std::vector<int> v(sz(c.n));
  std::iota(v.begin(), v.end(), 0);
  return v;
}

std::int64_t core_value(const Core& c, const std::vector<int>& bin) {
  std::int64_t v = 0;
  for (int i = 0; i < c.n; ++i) {
    if (bin[sz(i)] >= 0) v += c.p[sz(i)];
  }
  return v;
}

std::vector<int> to_original(const Core& c, const std::vector<int>& bin) {
  std::vector<int> a = c.fixed;
  for (int k = 0; k < c.n; ++k) a[sz(c.orig[sz(k)])] = bin[sz(k)];
  return a;
}

}  // namespace dta::solvers::mkp_internal
