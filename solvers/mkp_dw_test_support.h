// Test support for the Dantzig-Wolfe tests of the multiple knapsack (mkp_dw_test.cc and
// mkp_dw_fixing_test.cc): small random instances of every class, and the lagrangian value of
// given multipliers by enumeration (not part of the library).
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "model/random.h"
#include "solvers/problems.h"

namespace dta::solvers::dw_testing {

inline std::size_t sz(int i) { return static_cast<std::size_t>(i); }

inline std::int64_t uniform(Rng& rng, std::int64_t n) {
  return static_cast<std::int64_t>(rng.uniform_int(static_cast<std::uint64_t>(n)));
}

// small random instance of one of the classes (0 uncorrelated, 1 weakly, 2 strongly, 3 inverse
// strongly correlated, 4 subset sum, 5 tiny ranges for ties), with zero weights and profits,
// zero capacities, equal capacities, items heavier than every knapsack and, if `restricted`,
// a random `allowed` table
inline MkpInstance random_instance(Rng& rng, int n, int m, int kind, bool restricted) {
  MkpInstance in;
  const std::int64_t range = 2 + uniform(rng, 20);
  std::int64_t wsum = 0;
  for (int i = 0; i < n; ++i) {
    std::int64_t w = 1 + uniform(rng, range);
    std::int64_t p = 1 + uniform(rng, range);
    if (kind == 1) p = std::max<std::int64_t>(1, w - 2 + uniform(rng, 5));
    if (kind == 2) p = w + 3;
    if (kind == 3) w = p + 3;
    if (kind == 4) p = w;
    if (kind == 5) {
      w = uniform(rng, 3);
      p = uniform(rng, 3);
    }
    if (rng.bernoulli(0.05)) w = 0;
    if (rng.bernoulli(0.05)) p = 0;
    in.weights.push_back(w);
    in.profits.push_back(p);
    wsum += w;
  }
  std::int64_t cmax = 0;
  for (int j = 0; j < m; ++j) {
    std::int64_t c = uniform(rng, wsum / m + 2);
    if (rng.bernoulli(0.1)) c = 0;
    if (j > 0 && rng.bernoulli(0.3)) c = in.capacities.back();  // twins
    in.capacities.push_back(c);
    cmax = std::max(cmax, c);
  }
  // an item that fits no knapsack
  for (int i = 0; i < n; ++i) {
    if (rng.bernoulli(0.06)) in.weights[sz(i)] = cmax + 1 + uniform(rng, 3);
  }
  if (restricted) {
    in.allowed.assign(sz(n), std::vector<bool>(sz(m), true));
    for (auto& row : in.allowed) {
      for (std::size_t j = 0; j < row.size(); ++j) row[j] = rng.bernoulli(0.7);
    }
  }
  return in;
}

// the lagrangian value, scaled, of the multipliers lam (in units of 1 / scale):
//   sum_i lam_i + sum_j max over the subsets T of the items allowed in j with w(T) <= c_j of
//   (scale p(T) - lam(T)),
// every subset enumerated (n <= 12)
inline std::int64_t lagrangian_by_enumeration(const MkpInstance& in, const std::vector<std::int64_t>& lam,
                                       std::int64_t scale) {
  const int n = in.items();
  const std::size_t subsets = std::size_t{1} << n;
  std::vector<std::int64_t> gain(subsets, 0), weight(subsets, 0);
  for (std::size_t s = 1; s < subsets; ++s) {
    const int i = __builtin_ctzll(s);
    const std::size_t rest = s & (s - 1);
    gain[s] = gain[rest] + scale * in.profits[sz(i)] - lam[sz(i)];
    weight[s] = weight[rest] + in.weights[sz(i)];
  }
  std::int64_t value = 0;
  for (std::int64_t l : lam) value += l;
  for (int j = 0; j < in.knapsacks(); ++j) {
    std::size_t allowed = 0;
    for (int i = 0; i < n; ++i) {
      if (in.may_assign(i, j)) allowed |= std::size_t{1} << i;
    }
    std::int64_t best = 0;  // the empty filling
    for (std::size_t s = allowed; s != 0; s = (s - 1) & allowed) {
      if (weight[s] <= in.capacities[sz(j)]) best = std::max(best, gain[s]);
    }
    value += best;
  }
  return value;
}

}  // namespace dta::solvers::dw_testing
