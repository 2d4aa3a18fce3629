// Tests of the reduced-cost fixing of the multiple knapsack's Dantzig-Wolfe bound
// (mkp_dw_fixing, mkp_dw.h): small random instances against every feasible solution, the cell
// budget, a hand-worked example, multipliers of the wrong size or sign, a huge capacity.
#include "solvers/mkp_dw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "model/random.h"
#include "solvers/mkp.h"
#include "solvers/mkp_dw_test_support.h"
#include "tests/sample_scale.h"

namespace dta::solvers {
namespace {

using dw_testing::lagrangian_by_enumeration;
using dw_testing::random_instance;
using dw_testing::sz;
using dw_testing::uniform;

namespace fixing {

using Table = std::vector<std::vector<bool>>;
constexpr std::int64_t kLowest = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kHighest = std::numeric_limits<std::int64_t>::max();
// larger than the table of every knapsack of the small instances
constexpr std::int64_t kNoBudget = std::int64_t{1} << 40;

// allowed[i][j] = item i may go into knapsack j and fits it on its own
Table may_go_and_fits(const MkpInstance& in) {
  Table t(sz(in.items()), std::vector<bool>(sz(in.knapsacks()), false));
  for (int i = 0; i < in.items(); ++i) {
    for (int j = 0; j < in.knapsacks(); ++j) {
      t[sz(i)][sz(j)] = in.may_assign(i, j) && in.weights[sz(i)] <= in.capacities[sz(j)];
    }
  }
  return t;
}

// every feasible solution enumerated (each item out, or into a knapsack it may go into with
// room left for it: at most (m + 1)^n assignments): the optimum, and per pair (i, j) the best
// value of a solution that puts i into j (-1: there is none)
struct Enumeration {
  std::int64_t optimum = 0;
  std::vector<std::vector<std::int64_t>> best_with;
};

void enumerate_from(const MkpInstance& in, int i, std::int64_t value, std::vector<int>& a,
                    std::vector<std::int64_t>& load, Enumeration& e) {
  if (i == in.items()) {
    e.optimum = std::max(e.optimum, value);
    for (int t = 0; t < in.items(); ++t) {
      if (a[sz(t)] >= 0) {
        std::int64_t& b = e.best_with[sz(t)][sz(a[sz(t)])];
        b = std::max(b, value);
      }
    }
    return;
  }
  a[sz(i)] = -1;
  enumerate_from(in, i + 1, value, a, load, e);
  for (int j = 0; j < in.knapsacks(); ++j) {
    if (!in.may_assign(i, j) || load[sz(j)] + in.weights[sz(i)] > in.capacities[sz(j)]) continue;
    load[sz(j)] += in.weights[sz(i)];
    a[sz(i)] = j;
    enumerate_from(in, i + 1, value + in.profits[sz(i)], a, load, e);
    load[sz(j)] -= in.weights[sz(i)];
  }
  a[sz(i)] = -1;
}

Enumeration enumerate_solutions(const MkpInstance& in) {
  Enumeration e;
  e.best_with.assign(sz(in.items()), std::vector<std::int64_t>(sz(in.knapsacks()), -1));
  std::vector<int> a(sz(in.items()), -1);
  std::vector<std::int64_t> load(sz(in.knapsacks()), 0);
  enumerate_from(in, 0, 0, a, load, e);
  return e;
}

// the table against the enumeration: n x m, false wherever i may not go into j or does not fit
// it, and true wherever some solution worth more than target puts i into j (so every solution
// worth more than target uses kept pairs only). Returns how many fitting pairs it fixes out.
int check_sound(const MkpInstance& in, const Enumeration& e, const Table& table,
                std::int64_t target, const std::string& label) {
  SCOPED_TRACE(label + " target " + std::to_string(target));
  const Table fits = may_go_and_fits(in);
  EXPECT_EQ(sz(in.items()), table.size());
  int fixed = 0;
  for (int i = 0; i < in.items() && sz(i) < table.size(); ++i) {
    EXPECT_EQ(sz(in.knapsacks()), table[sz(i)].size());
    for (int j = 0; j < in.knapsacks() && sz(j) < table[sz(i)].size(); ++j) {
      const bool kept = table[sz(i)][sz(j)];
      if (!fits[sz(i)][sz(j)]) {
        EXPECT_FALSE(kept) << "item " << i << " knapsack " << j << " does not fit";
        continue;
      }
      // i alone in j is a solution: best_with >= p_i >= 0 on every fitting pair
      EXPECT_GE(e.best_with[sz(i)][sz(j)], in.profits[sz(i)]);
      if (!kept) ++fixed;
      EXPECT_TRUE(kept || e.best_with[sz(i)][sz(j)] <= target)
          << "item " << i << " knapsack " << j << " fixed out, but a solution worth "
          << e.best_with[sz(i)][sz(j)] << " uses it";
    }
  }
  return fixed;
}

bool all_false(const Table& t) {
  for (const auto& row : t) {
    for (bool b : row) {
      if (b) return false;
    }
  }
  return true;
}

int count_true(const Table& t) {
  int k = 0;
  for (const auto& row : t) {
    for (bool b : row) k += b ? 1 : 0;
  }
  return k;
}

}  // namespace fixing

// every feasible solution of 1600 small random instances (400 under the sanitizers; every
// class of random_instance, with and without restrictions) against the tables of the
// multipliers of the column generation run to convergence, cut after 0, 1 and 2 rounds, and
// random multipliers >= 0. A fixed pair (i, j) with a solution worth more than target that
// puts i into j is exactly a pair whose best solution with i in j is worth more than target,
// so the per-pair best of the enumeration checks every solution
TEST(MkpDwFixing, SoundAgainstEveryFeasibleSolution) {
  using namespace fixing;
  Rng rng(20270301);
  const int cases = dta::testing_support::scaled_cases(1600, 200);
  std::int64_t fitting = 0, fixed_at_opt_minus_1 = 0, fixable_at_opt_minus_1 = 0;
  for (int t = 0; t < cases; ++t) {
    const int n = 1 + static_cast<int>(rng.uniform_int(8));
    const int m = 1 + static_cast<int>(rng.uniform_int(3));
    const int kind = t % 6;
    const MkpInstance in = random_instance(rng, n, m, kind, (t / 6) % 2 == 1);
    const std::string label = "instance " + std::to_string(t) + " kind " + std::to_string(kind);
    SCOPED_TRACE(label);
    const Enumeration e = enumerate_solutions(in);
    ASSERT_EQ(solve_mkp_dp(in).value, e.optimum);
    const std::int64_t opt = e.optimum;
    const Table fits = may_go_and_fits(in);

    // the multipliers to fix from, each with its (floored) lagrangian bound
    std::vector<DwResult> runs;
    runs.push_back(mkp_dw_bound(in, {}));
    for (int rounds : {0, 1, 2}) {
      DwOptions o;
      o.max_rounds = rounds;
      runs.push_back(mkp_dw_bound(in, {}, o));
    }
    DwResult random_lam;
    random_lam.scale = std::int64_t{1} << (2 * uniform(rng, 3));  // 1, 4 or 16
    for (int i = 0; i < n; ++i) {
      random_lam.multipliers.push_back(uniform(rng, 2 * random_lam.scale * in.profits[sz(i)] + 2));
    }
    random_lam.scaled_value =
        lagrangian_by_enumeration(in, random_lam.multipliers, random_lam.scale);
    random_lam.bound = random_lam.scaled_value / random_lam.scale;
    runs.push_back(random_lam);

    for (std::size_t r = 0; r < runs.size(); ++r) {
      const DwResult& dw = runs[r];
      const std::string run = "run " + std::to_string(r);
      ASSERT_EQ(sz(n), dw.multipliers.size()) << run;
      ASSERT_EQ(lagrangian_by_enumeration(in, dw.multipliers, dw.scale) / dw.scale, dw.bound) << run;
      ASSERT_GE(dw.bound, opt) << run;
      for (std::int64_t target : {opt - 1, opt - 3, opt - 10, std::int64_t{-1}, kLowest / 4,
                                  kLowest, opt, dw.bound, dw.bound + 7, kHighest}) {
        const Table table = mkp_dw_fixing(in, dw, target, kNoBudget);
        const int fixed = check_sound(in, e, table, target, run);
        if (target < 0) {
          // every solution is worth >= 0 > target: nothing is fixed (no overflow at the lowest)
          EXPECT_EQ(fits, table) << run << " target " << target;
        }
        if (target >= dw.bound) {
          // L(lambda) < scale (bound + 1) <= scale (target + 1): no solution is worth more
          // than target, and every pair is fixed out
          EXPECT_TRUE(all_false(table)) << run << " target " << target;
        }
        if (r == 0 && target == opt - 1) {
          fixed_at_opt_minus_1 += fixed;
          fitting += count_true(fits);
          for (int i = 0; i < n; ++i) {
            for (int j = 0; j < m; ++j) {
              if (fits[sz(i)][sz(j)] && e.best_with[sz(i)][sz(j)] <= opt - 1) {
                ++fixable_at_opt_minus_1;
              }
            }
          }
        }
      }
    }
    if (testing::Test::HasFailure()) return;
  }
  // not vacuous: at target opt - 1 with the converged multipliers, 1600 instances fix 1310 of
  // their 6991 fitting pairs (19 %), where 1546 (22 %) are in no solution worth the optimum,
  // i.e. the fixing finds 85 % of what any fixing at that target could
  EXPECT_GT(8 * fixed_at_opt_minus_1, fitting);                     // > 12.5 %
  EXPECT_GT(3 * fixed_at_opt_minus_1, 2 * fixable_at_opt_minus_1);  // > 2/3 of the fixable
}

// a table larger than the cell budget leaves the lagrangian value unknown: with budget 0 (every
// table has at least one cell) or one cell short of the largest table, nothing is fixed; with
// exactly the largest table's cells, everything the unlimited budget fixes. A knapsack's table
// counts (its items of positive reduced profit that fit it + 1) x (c_j + 1) cells (mkp_dw.cc)
TEST(MkpDwFixing, CellBudget) {
  using namespace fixing;
  Rng rng(777);
  int with_fixing = 0;
  for (int t = 0; t < 300; ++t) {
    const int n = 1 + static_cast<int>(rng.uniform_int(8));
    const int m = 1 + static_cast<int>(rng.uniform_int(3));
    const MkpInstance in = random_instance(rng, n, m, t % 6, (t / 6) % 2 == 1);
    SCOPED_TRACE("instance " + std::to_string(t));
    const std::int64_t opt = solve_mkp_dp(in).value;
    const DwResult dw = mkp_dw_bound(in, {});
    const Table fits = may_go_and_fits(in);
    const Table full = mkp_dw_fixing(in, dw, opt - 1, kNoBudget);
    if (full != fits) ++with_fixing;
    EXPECT_EQ(fits, mkp_dw_fixing(in, dw, opt - 1, 0));
    EXPECT_EQ(fits, mkp_dw_fixing(in, dw, opt - 1, -1));
    EXPECT_EQ(fits, mkp_dw_fixing(in, dw, kHighest, 0));  // even where everything else is fixed
    std::int64_t largest = 0;
    for (int j = 0; j < m; ++j) {
      std::int64_t positive = 0;
      for (int i = 0; i < n; ++i) {
        if (fits[sz(i)][sz(j)] && dw.scale * in.profits[sz(i)] > dw.multipliers[sz(i)]) ++positive;
      }
      largest = std::max(largest, (positive + 1) * (in.capacities[sz(j)] + 1));
    }
    EXPECT_EQ(full, mkp_dw_fixing(in, dw, opt - 1, largest));
    EXPECT_EQ(fits, mkp_dw_fixing(in, dw, opt - 1, largest - 1));
    if (testing::Test::HasFailure()) return;
  }
  // the budget makes a difference: observed 99 of the 300 instances fix a pair at opt - 1
  EXPECT_GT(with_fixing, 60);
}

// items 0, 1, 2 with (p, w) = (4, 2), (3, 2), (1, 1); knapsack A of capacity 3, B of capacity 2
TEST(MkpDwFixing, HandWorkedExample) {
  using namespace fixing;
  const MkpInstance in{
      .profits = {4, 3, 1}, .weights = {2, 2, 1}, .capacities = {3, 2}, .allowed = {}};
  // fillings of A: {0} 4, {1} 3, {2} 1, {0, 2} 5, {1, 2} 4 ({0, 1} weighs 4); of B: {0} 4,
  // {1} 3, {2} 1 (two items weigh 3 or more). The optimum puts {0, 2} in A and {1} in B: 8,
  // every item. L(0) = 5 + 4 = 9; lambda = (1, 0, 0) makes the reduced profits (3, 3, 1), A's
  // best 4 ({0, 2} or {1, 2}) and B's best 3 ({0} or {1}): L = 1 + 4 + 3 = 8 = the optimum, so
  // lambda is optimal (L >= DW >= optimum) and the DW bound is 8
  const DwResult converged = mkp_dw_bound(in, {});
  EXPECT_TRUE(converged.converged);
  EXPECT_EQ(8, converged.bound);
  EXPECT_EQ(8, solve_mkp_dp(in).value);
  DwResult dw;
  dw.scale = 1;
  dw.multipliers = {1, 0, 0};
  EXPECT_EQ(8, lagrangian_by_enumeration(in, dw.multipliers, 1));
  dw.bound = dw.scaled_value = 8;
  // each pair's best filling containing it and its shortfall from the knapsack's best:
  //   A: item 0 {0, 2} 3 + 1 = 4, 0;  item 1 {1, 2} 4, 0;  item 2 {0, 2} 4, 0
  //   B: item 0 {0} 3, 0;  item 1 {1} 3, 0;  item 2 {2} 1, 3 - 1 = 2
  // a pair is fixed when its shortfall exceeds L - (target + 1) = 7 - target
  const Table all = {{true, true}, {true, true}, {true, true}};
  const Table no_2_in_b = {{true, true}, {true, true}, {true, false}};
  const Table none = {{false, false}, {false, false}, {false, false}};
  EXPECT_EQ(all, mkp_dw_fixing(in, dw, 4, kNoBudget));        // 2 > 3 fails
  EXPECT_EQ(all, mkp_dw_fixing(in, dw, 5, kNoBudget));        // 2 > 2 fails: kept
  EXPECT_EQ(no_2_in_b, mkp_dw_fixing(in, dw, 6, kNoBudget));  // 2 > 1
  EXPECT_EQ(no_2_in_b, mkp_dw_fixing(in, dw, 7, kNoBudget));  // 2 > 0
  EXPECT_EQ(none, mkp_dw_fixing(in, dw, 8, kNoBudget));       // 0 > -1: at the bound
  // the same multipliers in units of 1/4: the same tables
  DwResult quarters = dw;
  quarters.scale = 4;
  quarters.multipliers = {4, 0, 0};
  quarters.scaled_value = 32;
  for (std::int64_t target = 4; target <= 8; ++target) {
    EXPECT_EQ(mkp_dw_fixing(in, dw, target, kNoBudget),
              mkp_dw_fixing(in, quarters, target, kNoBudget)) << "target " << target;
  }
  // by enumeration the best solution with item 2 in B is 5 (B holds nothing else, A one of
  // items 0 and 1): fixing it is right from target 5 on, and the rule fixes it from 6. Every
  // other pair is in a solution worth 8 ({0, 2} | {1} or {1, 2} | {0}): whatever optimal
  // multipliers the column generation returns, at target 7 they are kept, and at its bound 8
  // every pair goes
  const Table at7 = mkp_dw_fixing(in, converged, 7, kNoBudget);
  EXPECT_EQ(3u, at7.size());
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 2; ++j) {
      if (i == 2 && j == 1) continue;
      EXPECT_TRUE(at7[sz(i)][sz(j)]) << "item " << i << " knapsack " << j;
    }
  }
  EXPECT_EQ(none, mkp_dw_fixing(in, converged, 8, kNoBudget));

  // the multipliers 0 (round 0, L = 9): A's best {0, 2} 5, with item 1 {1, 2} 4 (shortfall
  // 1); B's best {0} 4, with item 1 {1} 3 (1), with item 2 {2} 1 (3); fixed when the
  // shortfall exceeds 8 - target
  DwOptions zero_rounds;
  zero_rounds.max_rounds = 0;
  const DwResult round0 = mkp_dw_bound(in, {}, zero_rounds);
  ASSERT_EQ((std::vector<std::int64_t>{0, 0, 0}), round0.multipliers);
  EXPECT_EQ(9, round0.bound);
  EXPECT_EQ(all, mkp_dw_fixing(in, round0, 5, kNoBudget));        // 3 > 3 fails
  EXPECT_EQ(no_2_in_b, mkp_dw_fixing(in, round0, 6, kNoBudget));  // 3 > 2, 1 > 2 fails
  EXPECT_EQ(no_2_in_b, mkp_dw_fixing(in, round0, 7, kNoBudget));  // 1 > 1 fails
  EXPECT_EQ((Table{{true, true}, {false, false}, {true, false}}),
            mkp_dw_fixing(in, round0, 8, kNoBudget));             // 1 > 0
  EXPECT_EQ(none, mkp_dw_fixing(in, round0, 9, kNoBudget));

  // lambda = (1, 0, 2), above item 2's profit: reduced profits (3, 3, -1), L = 3 + 3 + 3 = 9
  // (A and B each take item 0 or 1 alone). With item 2 forced in, A holds 2 + one of 0, 1
  // (weight 3): -1 + 3 = 2, shortfall 1; B holds 2 alone: -1, shortfall 3 + 1 = 4. Fixed when
  // the shortfall exceeds 8 - target
  DwResult above;
  above.scale = 1;
  above.multipliers = {1, 0, 2};
  above.bound = above.scaled_value = 9;
  EXPECT_EQ(9, lagrangian_by_enumeration(in, above.multipliers, 1));
  EXPECT_EQ(all, mkp_dw_fixing(in, above, 4, kNoBudget));        // 4 > 4 fails
  EXPECT_EQ(no_2_in_b, mkp_dw_fixing(in, above, 5, kNoBudget));  // 4 > 3
  EXPECT_EQ(no_2_in_b, mkp_dw_fixing(in, above, 7, kNoBudget));  // 1 > 1 fails
  EXPECT_EQ((Table{{true, true}, {true, true}, {false, false}}),
            mkp_dw_fixing(in, above, 8, kNoBudget));             // 1 > 0

  // the fractional master of FractionalMasterAndMultipliers: lambda = (1/2, 0, 5/2), L = 4.5.
  // Reduced profits (in halves) 2 - 1, 2 - 0, 6 - 5 = (1, 2, 1); A (capacity 5) best 2 ({b} or
  // {a, c}), every item in a filling worth 2; B (capacity 3, b of weight 4 does not fit) best
  // 1, a and c each alone: every shortfall is 0. Slack 9 - 2 (target + 1): 1 at target 3
  // (nothing fixed), -1 at target 4 (everything fixed, though 4 is the optimum)
  const MkpInstance frac{
      .profits = {1, 1, 3}, .weights = {2, 4, 2}, .capacities = {5, 3}, .allowed = {}};
  DwResult halves;
  halves.scale = 2;
  halves.multipliers = {1, 0, 5};
  halves.scaled_value = 9;
  halves.bound = 4;
  EXPECT_EQ((Table{{true, true}, {true, false}, {true, true}}),
            mkp_dw_fixing(frac, halves, 3, kNoBudget));
  EXPECT_EQ((Table{{false, false}, {false, false}, {false, false}}),
            mkp_dw_fixing(frac, halves, 4, kNoBudget));
}

// multipliers of the wrong size (another instance's result, a default DwResult): the plain
// "may go and fits" table, whatever the target
TEST(MkpDwFixing, WrongSizeMultipliersFixNothing) {
  using namespace fixing;
  MkpInstance in{
      .profits = {4, 3, 1, 2}, .weights = {2, 2, 1, 5}, .capacities = {3, 2}, .allowed = {}};
  in.allowed = {{true, false}, {true, true}, {true, true}, {true, true}};
  // item 0 may not go into B, item 3 (weight 5) fits neither knapsack
  const Table fits = {{true, false}, {true, true}, {true, true}, {false, false}};
  EXPECT_EQ(fits, may_go_and_fits(in));
  const DwResult right = mkp_dw_bound(in, {});
  ASSERT_EQ(4u, right.multipliers.size());
  // with the right size, the bound as target fixes everything
  EXPECT_TRUE(all_false(mkp_dw_fixing(in, right, right.bound, kNoBudget)));
  for (std::size_t size : {0u, 3u, 5u}) {
    DwResult wrong = right;
    wrong.multipliers.assign(size, 0);
    for (std::int64_t target : {std::int64_t{0}, right.bound, kHighest}) {
      EXPECT_EQ(fits, mkp_dw_fixing(in, wrong, target, kNoBudget))
          << "size " << size << " target " << target;
    }
  }
  EXPECT_EQ(fits, mkp_dw_fixing(in, DwResult{}, kHighest, kNoBudget));
  // no item, no knapsack: empty tables
  EXPECT_TRUE(mkp_dw_fixing(MkpInstance{}, DwResult{}, 0, kNoBudget).empty());
  const MkpInstance no_knapsacks{
      .profits = {3, 4}, .weights = {1, 2}, .capacities = {}, .allowed = {}};
  const Table two_empty_rows(2);
  EXPECT_EQ(two_empty_rows, mkp_dw_fixing(no_knapsacks, mkp_dw_bound(no_knapsacks, {}), 0, kNoBudget));
}

// a capacity near 2^62: the knapsack's table, (3 + 1) x (2^62 + 1) cells, is far over the
// budget and every pair must be kept (the three items fit together, so no pair could be fixed
// anyway). The cell count (positive items + 1) * (c_j + 1) is compared in 128 bits: in int64_t
// it would wrap to 4, pass the budget test and let the DP write far out of bounds
TEST(MkpDwFixing, HugeCapacityKeepsEveryPair) {
  using namespace fixing;
  const MkpInstance in{.profits = {3, 2, 2},
                       .weights = {1, 1, 1},
                       .capacities = {std::int64_t{1} << 62},
                       .allowed = {}};
  DwResult dw;
  dw.scale = 1;
  dw.multipliers = {0, 0, 0};
  dw.bound = dw.scaled_value = 3 + 2 + 2;
  EXPECT_EQ((Table{{true}, {true}, {true}}), mkp_dw_fixing(in, dw, 6, std::int64_t{1} << 21));
}

// a negative multiplier breaks the argument (value = L - sum delta - sum of the multipliers of
// the items left out needs lambda >= 0): profits (4, 5, 5), weights (1, 3, 2), one knapsack of
// capacity 3, lambda = (-3, 1, 1) at scale 1 would fix item 1 although item 1 alone is worth
// 5 > target 3; such multipliers fix nothing
TEST(MkpDwFixing, NegativeMultipliersFixNothing) {
  using namespace fixing;
  const MkpInstance in{.profits = {4, 5, 5}, .weights = {1, 3, 2}, .capacities = {3}, .allowed = {}};
  DwResult dw;
  dw.scale = 1;
  dw.multipliers = {-3, 1, 1};
  EXPECT_EQ((Table{{true}, {true}, {true}}), mkp_dw_fixing(in, dw, 3, std::int64_t{1} << 21));
}

}  // namespace
}  // namespace dta::solvers
