// Tests of the Dantzig-Wolfe bound of the multiple knapsack (mkp_dw.h): thousands of small
// random instances against the subset DP and subset enumeration (the bound, its multipliers,
// the master LP value, the columns, the packing of the columns), the branch and bound with and
// without the column generation at its root, hand-worked examples, the target, bad input.
// The reduced-cost fixing (mkp_dw_fixing) is tested in mkp_dw_fixing_test.cc.
#include "solvers/mkp_dw.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "model/error.h"
#include "model/random.h"
#include "solvers/instance_generator.h"
#include "solvers/mkp.h"
#include "solvers/mkp_dw_test_support.h"
#include "solvers/mkp_test_cases.h"
#include "tests/sample_scale.h"

namespace dta::solvers {
namespace {

using dw_testing::lagrangian_by_enumeration;
using dw_testing::random_instance;
using dw_testing::sz;

// the best packing of the columns of dw (at most one per knapsack, into any knapsack that holds
// it and allows its items, no item twice), by a DP over the sets of items used, knapsack after
// knapsack
std::int64_t best_packing_of_columns(const MkpInstance& in, const DwResult& dw) {
  const int n = in.items();
  std::vector<std::int64_t> best(std::size_t{1} << n, -1);
  best[0] = 0;
  for (int j = 0; j < in.knapsacks(); ++j) {
    std::vector<std::int64_t> next = best;  // knapsack j left empty
    for (std::size_t used = 0; used < best.size(); ++used) {
      if (best[used] < 0) continue;
      for (const DwColumn& col : dw.columns) {
        if (col.weight > in.capacities[sz(j)]) continue;
        std::size_t mask = 0;
        bool ok = true;
        for (int i : col.items) {
          ok = ok && in.may_assign(i, j);
          mask |= std::size_t{1} << i;
        }
        if (!ok || (mask & used) != 0) continue;
        next[used | mask] = std::max(next[used | mask], best[used] + col.profit);
      }
    }
    best = std::move(next);
  }
  return *std::max_element(best.begin(), best.end());
}

// what the master starts from: per start solution, the filling of every non-empty knapsack in
// the order of the knapsacks
std::vector<std::vector<int>> start_fillings(const MkpInstance& in,
                                             const std::vector<std::vector<int>>& start) {
  std::vector<std::vector<int>> fillings;
  for (const std::vector<int>& a : start) {
    for (int j = 0; j < in.knapsacks(); ++j) {
      std::vector<int> items;
      for (int i = 0; i < in.items(); ++i) {
        if (a[sz(i)] == j) items.push_back(i);
      }
      if (!items.empty()) fillings.push_back(items);
    }
  }
  return fillings;
}

// slack for the master LP's value against the exact bounds: Clp's feasibility tolerance (1e-7
// on rows holding profits up to sum p)
double lp_slack(const MkpInstance& in) {
  std::int64_t psum = 0;
  for (std::int64_t p : in.profits) psum += p;
  return 1e-6 + 1e-7 * static_cast<double>(psum);
}

// every invariant of dw = mkp_dw_bound(in, start) on an instance whose optimum is opt
void check_dw(const MkpInstance& in, const std::vector<std::vector<int>>& start, std::int64_t opt,
              const DwResult& dw, const std::string& label, int& converged) {
  SCOPED_TRACE(label);
  const int n = in.items();
  const int m = in.knapsacks();

  // the bound is the floored lagrangian value of its multipliers, and at least the optimum
  EXPECT_GE(dw.bound, opt);
  ASSERT_GE(dw.scale, 1);
  ASSERT_EQ(sz(n), dw.multipliers.size());
  for (std::int64_t l : dw.multipliers) {
    EXPECT_GE(l, 0);
  }
  EXPECT_EQ(lagrangian_by_enumeration(in, dw.multipliers, dw.scale) / dw.scale, dw.bound);
  // no worse than the multipliers 0 (every knapsack filled on its own), round 0
  const std::vector<std::int64_t> zero(sz(n), 0);
  EXPECT_LE(dw.bound, lagrangian_by_enumeration(in, zero, 1));

  // the columns: the starting fillings first, each a feasible filling of its knapsack
  const std::vector<std::vector<int>> first = start_fillings(in, start);
  ASSERT_GE(dw.columns.size(), first.size());
  for (std::size_t c = 0; c < first.size(); ++c) EXPECT_EQ(first[c], dw.columns[c].items);
  for (const DwColumn& col : dw.columns) {
    ASSERT_GE(col.knapsack, 0);
    ASSERT_LT(col.knapsack, m);
    std::int64_t p = 0, w = 0;
    for (std::size_t t = 0; t < col.items.size(); ++t) {
      const int i = col.items[t];
      ASSERT_GE(i, 0);
      ASSERT_LT(i, n);
      if (t > 0) {
        EXPECT_LT(col.items[t - 1], i);
      }
      EXPECT_TRUE(in.may_assign(i, col.knapsack)) << "item " << i << " knapsack " << col.knapsack;
      p += in.profits[sz(i)];
      w += in.weights[sz(i)];
    }
    EXPECT_EQ(p, col.profit);
    EXPECT_EQ(w, col.weight);
    EXPECT_LE(col.weight, in.capacities[sz(col.knapsack)]);
  }
  ASSERT_EQ(dw.columns.size(), dw.x.size());
  for (double x : dw.x) {
    EXPECT_TRUE(std::isfinite(x));
    EXPECT_GE(x, -1e-7);
    EXPECT_LE(x, 1.0 + 1e-7);
  }

  // no column at all (no item of positive profit fits a knapsack it may go into): no master
  // is solved and the bound is L(0) = 0
  if (dw.columns.empty()) {
    EXPECT_TRUE(dw.converged);
    EXPECT_EQ(0, dw.rounds);
    EXPECT_EQ(0, dw.bound);
    ++converged;
    return;
  }
  // the master LP: restricted to some columns it is at most the DW bound, which is at most
  // every lagrangian value; so floor(lp_value) <= bound (up to Clp's tolerance)
  ASSERT_GE(dw.rounds, 1);
  ASSERT_LE(dw.rounds, DwOptions{}.max_rounds);
  const double slack = lp_slack(in);
  EXPECT_LE(std::floor(dw.lp_value - slack), static_cast<double>(dw.bound));
  // stopped with the bound at floor(lp_value): the stopping test itself, exactly
  if (dw.attained) {
    ++converged;
    EXPECT_FALSE(dw.converged);
    EXPECT_LE(static_cast<double>(dw.bound), std::floor(dw.lp_value));
  }
  if (dw.converged) {
    ++converged;
    // converged: with (pi, mu) the duals of the last master, lp_value = sum pi + sum mu (minus
    // the reduced costs of columns at their upper bound 1, which are >= 0), and for every
    // knapsack j the filling T_j best for lambda = round(scale pi) / scale has
    // p(T_j) - pi(T_j) <= mu_j + 1e-9 p(T_j) (the pricing's test). Then
    //   L(lambda) = sum lambda + sum_j (p(T_j) - lambda(T_j))
    //            <= sum pi + sum mu + sum_i (lambda_i - pi_i) (1 - #{j : i in T_j})
    //               + 1e-9 sum_j p(T_j)
    // with |lambda_i - pi_i| <= 1 / (2 scale), |1 - #{j : i in T_j}| <= max(1, m - 1), and
    // the last term (at most 4e-9 sum p) within the slack:
    //   bound <= floor(L(lambda)) <= floor(lp_value + n max(1, m - 1) / (2 scale) + slack);
    // and L(lambda) >= optimum gives lp_value >= optimum - the same tolerance
    const double tol = static_cast<double>(n) * std::max(1.0, static_cast<double>(m - 1)) /
                           (2.0 * static_cast<double>(dw.scale)) +
                       slack;
    EXPECT_GE(dw.lp_value, static_cast<double>(opt) - tol);
    EXPECT_LE(static_cast<double>(dw.bound), std::floor(dw.lp_value + tol))
        << "lp_value " << dw.lp_value << " scale " << dw.scale;
  }

  // the packing of the columns: feasible, at most the optimum, the best packing of the
  // columns when not stopped, and at least every starting solution (whose knapsacks are columns)
  const std::vector<int> a = mkp_pack_columns(in, dw, std::numeric_limits<std::int64_t>::max());
  ASSERT_TRUE(mkp_is_feasible(in, a));
  const std::int64_t value = mkp_value(in, a);
  EXPECT_LE(value, opt);
  EXPECT_EQ(best_packing_of_columns(in, dw), value);
  for (const std::vector<int>& s : start) EXPECT_GE(value, mkp_value(in, s));
  // stopped after one node: still feasible
  const std::vector<int> a1 = mkp_pack_columns(in, dw, 1);
  ASSERT_TRUE(mkp_is_feasible(in, a1));
  EXPECT_LE(mkp_value(in, a1), value);
}

TEST(MkpDw, HeaderExample) {
  const MkpInstance mkp{
      .profits = {6, 5, 4}, .weights = {4, 3, 2}, .capacities = {5, 2}, .allowed = {}};
  const DwResult dw = mkp_dw_bound(mkp, {});
  // fillings of knapsack 0 (capacity 5): {0} 6, {1} 5, {2} 4, {1, 2} 9; of knapsack 1
  // (capacity 2): {2} 4. The optimum is 6 + 4 ({0} and {2}). The dual pi = (0, 0, 3),
  // mu = (6, 1) covers every filling (6 >= 6, 6 >= 5, 9 >= 4, 9 >= 9, 4 >= 4) and sums to 10:
  // DW = 10. Its tight fillings are {0}, {1, 2} and {2} in 1, and 6 x0 + 9 x12 + 4 y2 with
  // x0 + x12 <= 1, x12 + y2 <= 1 reaches 10 only at x0 = y2 = 1: the converged master holds
  // {0} and {2}, which the packing puts back together
  EXPECT_EQ(6 + 4, dw.bound);
  EXPECT_TRUE(dw.converged);
  EXPECT_NEAR(6.0 + 4.0, dw.lp_value, 1e-6);
  const std::vector<int> a = mkp_pack_columns(mkp, dw, 100'000);
  EXPECT_EQ((std::vector<int>{0, -1, 1}), a);
}

// thousands of small random instances: the bound and its certificate against enumeration
// (a quarter of them under the sanitizers, where Clp's allocations make each case 70x slower)
TEST(MkpDw, RandomSmallAgainstBruteForce) {
  Rng rng(20270117);
  const int cases = dta::testing_support::scaled_cases(2000, 100);
  int converged = 0, runs = 0, below_surrogate = 0;
  for (int t = 0; runs < 2 * cases; ++t) {
    const int n = 1 + static_cast<int>(rng.uniform_int(10));
    const int m = 1 + static_cast<int>(rng.uniform_int(4));
    const int kind = t % 6;
    const MkpInstance in = random_instance(rng, n, m, kind, (t / 6) % 2 == 1);
    const std::int64_t opt = solve_mkp_dp(in).value;
    const MkpResult h = mkp_heuristic(in);
    ASSERT_TRUE(mkp_is_feasible(in, h.assignment));
    const std::string label = "instance " + std::to_string(t) + " kind " + std::to_string(kind);
    check_dw(in, {}, opt, mkp_dw_bound(in, {}), label + " no start", converged);
    const DwResult dw = mkp_dw_bound(in, {h.assignment});
    check_dw(in, {h.assignment}, opt, dw, label + " heuristic start", converged);
    runs += 2;
    if (dw.bound < mkp_surrogate_bound(in)) ++below_surrogate;
    if (testing::Test::HasFailure()) return;
  }
  // 10 items at most: the column generation converges (or attains the floor of its master
  // value) within its 100 rounds every time
  EXPECT_EQ(runs, converged);
  // and the DW bound is often strictly below the surrogate bound (on 248 of the 2000 instances
  // of the full sample, 72 of the 500 of a quarter sample)
  EXPECT_GT(below_surrogate, cases / 20);
}

// the pricing by the shared DP and by the expanding core, forced, on the same small random
// instances: every invariant under each, no DP pricing under Core and some under Dp, and where
// both converged the same master value (the DW bound, up to Clp's tolerance)
TEST(MkpDw, DpAndCorePricingAgainstBruteForce) {
  Rng rng(20261212);
  const int cases = dta::testing_support::scaled_cases(1000, 60);
  int converged = 0, both = 0;
  for (int t = 0; t < cases; ++t) {
    const int n = 1 + static_cast<int>(rng.uniform_int(10));
    const int m = 1 + static_cast<int>(rng.uniform_int(4));
    const MkpInstance in = random_instance(rng, n, m, t % 6, (t / 6) % 2 == 1);
    const std::int64_t opt = solve_mkp_dp(in).value;
    const std::vector<std::vector<int>> start = {mkp_heuristic(in).assignment};
    const std::string label = "instance " + std::to_string(t);
    DwOptions core_o, dp_o;
    core_o.pricing = DwPricing::Core;
    dp_o.pricing = DwPricing::Dp;
    const DwResult core = mkp_dw_bound(in, start, core_o);
    const DwResult dp = mkp_dw_bound(in, start, dp_o);
    check_dw(in, start, opt, core, label + " core pricing", converged);
    check_dw(in, start, opt, dp, label + " dp pricing", converged);
    EXPECT_EQ(0, core.dp_pricings) << label;
    if (dp.rounds > 0) {
      EXPECT_GT(dp.dp_pricings, 0) << label;
    }
    if (core.converged && dp.converged) {
      ++both;
      EXPECT_NEAR(core.lp_value, dp.lp_value, 2 * lp_slack(in) + 1e-6) << label;
    }
    if (testing::Test::HasFailure()) return;
  }
  EXPECT_GT(both, cases / 2);
}

// on an inverse strongly correlated instance of 100 items and 10 dissimilar knapsacks the
// core's state lists grow long near the optimal multipliers, and the default pricing moves to
// the DP; both bounds stay above the optimum (27466, proven by solve_mkp)
TEST(MkpDw, AutoPricingMovesToTheDp) {
  const MkpInstance in = testing_cases::iscor_dissimilar(100, 10, 8);
  const std::vector<std::vector<int>> start = {mkp_heuristic(in).assignment};
  const DwResult automatic = mkp_dw_bound(in, start);
  DwOptions core_o;
  core_o.pricing = DwPricing::Core;
  const DwResult core = mkp_dw_bound(in, start, core_o);
  EXPECT_GT(automatic.dp_pricings, 0);
  EXPECT_LT(automatic.dp_pricings, automatic.rounds + 1);  // one group: at most one per round
  EXPECT_EQ(0, core.dp_pricings);
  EXPECT_GE(automatic.bound, 27466);
  EXPECT_GE(core.bound, 27466);
  // both stop with the bound at the floor of their master value, 27469
  EXPECT_EQ(27469, automatic.bound);
  EXPECT_EQ(27469, core.bound);
}

// the standard classes of the generator, on 8 to 10 items
TEST(MkpDw, GeneratedClassesAgainstBruteForce) {
  int converged = 0;
  for (const testing_cases::GeneratedCase& c : testing_cases::generated_small_cases(10, 8, 3, 3)) {
    const MkpInstance& in = c.instance;
    const std::int64_t opt = solve_mkp_dp(in).value;
    const std::vector<std::vector<int>> start = {mkp_heuristic(in).assignment};
    check_dw(in, start, opt, mkp_dw_bound(in, start), c.label, converged);
    if (testing::Test::HasFailure()) return;
  }
}

// few rounds, or none: the bound stays valid and is the floored lagrangian of its multipliers
TEST(MkpDw, RoundLimitsKeepTheBoundValid) {
  Rng rng(99);
  for (int t = 0; t < 100; ++t) {
    const int n = 1 + static_cast<int>(rng.uniform_int(10));
    const int m = 1 + static_cast<int>(rng.uniform_int(4));
    const MkpInstance in = random_instance(rng, n, m, t % 6, (t / 6) % 2 == 1);
    const std::int64_t opt = solve_mkp_dp(in).value;
    SCOPED_TRACE("instance " + std::to_string(t));
    const DwResult full = mkp_dw_bound(in, {});
    std::int64_t previous = std::numeric_limits<std::int64_t>::max();
    for (int rounds : {0, 1, 2, 3}) {
      DwOptions o;
      o.max_rounds = rounds;
      const DwResult dw = mkp_dw_bound(in, {}, o);
      EXPECT_LE(dw.rounds, rounds);
      EXPECT_GE(dw.bound, opt);
      ASSERT_EQ(sz(n), dw.multipliers.size());
      EXPECT_EQ(lagrangian_by_enumeration(in, dw.multipliers, dw.scale) / dw.scale, dw.bound);
      // the best of the rounds: more rounds never give a worse bound, the run to convergence
      // at least as good as every prefix of it
      EXPECT_LE(dw.bound, previous);
      EXPECT_GE(dw.bound, full.bound);
      previous = dw.bound;
      if (rounds == 0) {
        // no master solved: the multipliers 0, every knapsack filled on its own (converged
        // only when there is no column to start a master with)
        EXPECT_EQ(dw.columns.empty(), dw.converged);
        EXPECT_EQ(std::vector<std::int64_t>(sz(n), 0), dw.multipliers);
        EXPECT_EQ(lagrangian_by_enumeration(in, dw.multipliers, 1), dw.bound);
      }
      ASSERT_EQ(dw.columns.size(), dw.x.size());
      for (double x : dw.x) EXPECT_TRUE(std::isfinite(x));
      const std::vector<int> a = mkp_pack_columns(in, dw, 100'000);
      ASSERT_TRUE(mkp_is_feasible(in, a));
      EXPECT_LE(mkp_value(in, a), opt);
    }
    if (testing::Test::HasFailure()) return;
  }
}

// the branch and bound's knapsack search with and without the column generation at its root
// (and with one or two rounds only) returns the optimum
TEST(MkpDw, KnapsackSearchWithAndWithoutDw) {
  Rng rng(4242);
  auto check = [](const MkpInstance& in, std::int64_t opt, const std::string& label) {
    SCOPED_TRACE(label);
    for (int variant = 0; variant < 5; ++variant) {
      MkpOptions o;
      o.search = MkpSearch::Knapsacks;
      if (variant == 1) o.dw_root_rounds = 0;
      if (variant == 2) o.dw_root_rounds = 1;
      if (variant == 3) o.dw_root_rounds = 2;
      if (variant == 4) o.count_bound = o.bound_and_bound = false;  // the DW bound does more
      const MkpResult r = solve_mkp(in, o);
      ASSERT_TRUE(mkp_is_feasible(in, r.assignment)) << "variant " << variant;
      EXPECT_EQ(SolveStatus::Optimal, r.status) << "variant " << variant;
      EXPECT_EQ(opt, r.value) << "variant " << variant;
      EXPECT_EQ(opt, mkp_value(in, r.assignment)) << "variant " << variant;
      EXPECT_EQ(opt, r.upper_bound) << "variant " << variant;
    }
  };
  for (int t = 0; t < 500; ++t) {
    const int n = 1 + static_cast<int>(rng.uniform_int(10));
    const int m = 1 + static_cast<int>(rng.uniform_int(4));
    const MkpInstance in = random_instance(rng, n, m, t % 6, (t / 6) % 2 == 1);
    check(in, solve_mkp_dp(in).value, "random instance " + std::to_string(t));
    if (testing::Test::HasFailure()) return;
  }
  // few heavy items per knapsack (inverse strongly correlated, where the DW bound is meant to
  // help), 11 and 12 items, restrictions on half of them
  for (std::uint64_t seed = 1; seed <= 16; ++seed) {
    GeneratorOptions g;
    g.instance_class = seed % 4 == 0 ? InstanceClass::StronglyCorrelated
                                     : InstanceClass::InverseStronglyCorrelated;
    g.capacities = seed % 2 == 0 ? CapacityKind::Similar : CapacityKind::Dissimilar;
    g.n = 11 + static_cast<int>(seed % 2);
    g.m = 2 + static_cast<int>(seed % 3);
    g.range = 100;
    g.allow_probability = seed % 2 == 0 ? 0.7 : 1.0;
    g.seed = seed;
    const MkpInstance in = generate_mkp(g);
    check(in, solve_mkp_dp(in).value, "generated seed " + std::to_string(seed));
    if (testing::Test::HasFailure()) return;
  }
}

// the surrogate pools the capacity no knapsack can use: 2 knapsacks of capacity 5, 3 items of
// weight 3 and profit 3
TEST(MkpDw, BelowTheSurrogateBound) {
  const MkpInstance in{
      .profits = {3, 3, 3}, .weights = {3, 3, 3}, .capacities = {5, 5}, .allowed = {}};
  // the surrogate knapsack of capacity 5 + 5 takes all three items, 3 + 3 + 3 <= 10
  EXPECT_EQ(3 + 3 + 3, mkp_surrogate_bound(in));
  // a knapsack of 5 holds one item of weight 3 (two weigh 6): every column is a single item,
  // and the master max 3 sum x s.t. sum_S x_jS <= 1 (j = 0, 1) is at most 3 + 3; the dual
  // mu = (3, 3), pi = 0 has every reduced profit 3 - 0 - 3 = 0: DW = 6 = the optimum (two
  // items placed)
  const DwResult dw = mkp_dw_bound(in, {});
  EXPECT_EQ(3 + 3, dw.bound);
  EXPECT_TRUE(dw.converged);
  EXPECT_NEAR(3.0 + 3.0, dw.lp_value, 1e-6);
  EXPECT_EQ(3 + 3, solve_mkp_dp(in).value);
  for (const DwColumn& col : dw.columns) EXPECT_EQ(1u, col.items.size());
  const std::vector<int> a = mkp_pack_columns(in, dw, 100'000);
  ASSERT_TRUE(mkp_is_feasible(in, a));
  EXPECT_EQ(3 + 3, mkp_value(in, a));
}

// a fractional master where the multipliers must move off 0: items a, b, c with (p, w) =
// (1, 2), (1, 4), (3, 2), knapsack A of capacity 5 and B of capacity 3
TEST(MkpDw, FractionalMasterAndMultipliers) {
  const MkpInstance in{
      .profits = {1, 1, 3}, .weights = {2, 4, 2}, .capacities = {5, 3}, .allowed = {}};
  // fillings of A: {a}, {b}, {c}, {a, c} (weight 4; b with a or c weighs 6); of B: {a}, {c}.
  // lambda = 0: A takes {a, c} (4), B takes {c} (3): L(0) = 7
  DwOptions none;
  none.max_rounds = 0;
  EXPECT_EQ(4 + 3, mkp_dw_bound(in, {}, none).bound);
  // the surrogate knapsack of capacity 8 takes all three items (weight 8): 1 + 1 + 3
  EXPECT_EQ(1 + 1 + 3, mkp_surrogate_bound(in));
  // the optimum: {a, c} in A and b fits nowhere else (4 > 3), or {b} in A and {c} in B: 4
  EXPECT_EQ(1 + 3, solve_mkp_dp(in).value);
  // the master: x_A{a,c} = x_A{b} = x_B{c} = x_B{a} = 1/2 covers a and c once and b half,
  // worth (4 + 1 + 3 + 1) / 2 = 4.5. Its dual: b's row slack gives pi_b = 0; the tight columns
  // A{b}: pi_b + mu_A = 1, B{a}: pi_a + mu_B = 1, B{c}: pi_c + mu_B = 3, A{a,c}: pi_a + pi_c +
  // mu_A = 4, so mu_A = 1, pi_a = 1/2, pi_c = 5/2, mu_B = 1/2 (A{a}: 3/2 >= 1, A{c}: 7/2 >= 3
  // hold), sum 1/2 + 0 + 5/2 + 1 + 1/2 = 4.5: DW = 4.5, the bound its floor 4 = the optimum
  const std::vector<std::int64_t> derived = {1, 0, 5};      // lambda = pi in units of 1/2
  EXPECT_EQ(9, lagrangian_by_enumeration(in, derived, 2));  // L = 9 / 2
  const DwResult dw = mkp_dw_bound(in, {});
  EXPECT_TRUE(dw.converged);
  EXPECT_NEAR(4.5, dw.lp_value, 1e-4);
  EXPECT_EQ(4, dw.bound);
  EXPECT_EQ(4, lagrangian_by_enumeration(in, dw.multipliers, dw.scale) / dw.scale);
  const std::vector<int> a = mkp_pack_columns(in, dw, 100'000);
  ASSERT_TRUE(mkp_is_feasible(in, a));
  EXPECT_EQ(1 + 3, mkp_value(in, a));
}

// a target at the optimum stops the column generation once the bound reaches it
TEST(MkpDw, TargetStopsEarly) {
  Rng rng(31337);
  int stopped_earlier = 0;
  for (int t = 0; t < 150; ++t) {
    const int n = 2 + static_cast<int>(rng.uniform_int(9));
    const int m = 1 + static_cast<int>(rng.uniform_int(4));
    const MkpInstance in = random_instance(rng, n, m, t % 6, (t / 6) % 2 == 1);
    const std::int64_t opt = solve_mkp_dp(in).value;
    SCOPED_TRACE("instance " + std::to_string(t));
    const DwResult full = mkp_dw_bound(in, {});
    DwOptions o;
    o.target = opt;
    const DwResult dw = mkp_dw_bound(in, {}, o);
    EXPECT_GE(dw.bound, opt);
    EXPECT_LE(dw.rounds, full.rounds);
    // the loop stops as soon as the best bound is at most the target, i.e. equals the optimum;
    // the bounds of the rounds are the same with and without the target until then
    if (full.bound == opt) {
      EXPECT_EQ(opt, dw.bound);
    }
    if (dw.bound > opt) {
      // never reached: the same run as without the target
      EXPECT_EQ(full.rounds, dw.rounds);
      EXPECT_EQ(full.bound, dw.bound);
      EXPECT_EQ(full.converged, dw.converged);
    }
    if (dw.rounds < full.rounds) ++stopped_earlier;
    // a target above the bound of round 0 stops before the first master
    DwOptions high;
    high.target = lagrangian_by_enumeration(in, std::vector<std::int64_t>(sz(n), 0), 1);
    const DwResult r0 = mkp_dw_bound(in, {}, high);
    EXPECT_EQ(0, r0.rounds);
    EXPECT_EQ(high.target, r0.bound);
    if (testing::Test::HasFailure()) return;
  }
  EXPECT_GT(stopped_earlier, 0);
}

TEST(MkpDw, EmptyInstances) {
  const DwResult none = mkp_dw_bound(MkpInstance{}, {});
  EXPECT_EQ(0, none.bound);
  EXPECT_TRUE(none.multipliers.empty());
  EXPECT_TRUE(mkp_pack_columns(MkpInstance{}, none, 100).empty());
  // items but no knapsack
  const MkpInstance no_knapsacks{
      .profits = {3, 4}, .weights = {1, 2}, .capacities = {}, .allowed = {}};
  const DwResult a = mkp_dw_bound(no_knapsacks, {{-1, -1}});
  EXPECT_EQ(0, a.bound);
  EXPECT_EQ((std::vector<std::int64_t>{0, 0}), a.multipliers);
  EXPECT_EQ((std::vector<int>{-1, -1}), mkp_pack_columns(no_knapsacks, a, 100));
  // knapsacks but no item
  const MkpInstance no_items{.profits = {}, .weights = {}, .capacities = {5, 0}, .allowed = {}};
  const DwResult b = mkp_dw_bound(no_items, {});
  EXPECT_EQ(0, b.bound);
  EXPECT_TRUE(b.multipliers.empty());
}

// items and knapsacks but no item of positive profit that fits an allowed knapsack: the bound
// is 0 (every lagrangian filling is empty at lambda = 0), no master is solved (Clp's primal
// cannot take a master without a column) and no column is packed
TEST(MkpDw, NothingToPrice) {
  const MkpInstance nothing_fits{
      .profits = {3, 4}, .weights = {6, 7}, .capacities = {5, 0}, .allowed = {}};
  const DwResult c = mkp_dw_bound(nothing_fits, {{-1, -1}});
  EXPECT_EQ(0, c.bound);
  EXPECT_EQ((std::vector<std::int64_t>{0, 0}), c.multipliers);
  EXPECT_EQ((std::vector<int>{-1, -1}), mkp_pack_columns(nothing_fits, c, 100));
  const MkpInstance zero_profit{.profits = {0}, .weights = {1}, .capacities = {5}, .allowed = {}};
  EXPECT_EQ(0, mkp_dw_bound(zero_profit, {}).bound);
  MkpInstance forbidden{.profits = {2}, .weights = {1}, .capacities = {5}, .allowed = {}};
  forbidden.allowed = {{false}};
  EXPECT_EQ(0, mkp_dw_bound(forbidden, {}).bound);
}

TEST(MkpDw, BadInputThrows) {
  const MkpInstance in{
      .profits = {3, 3, 3}, .weights = {3, 3, 3}, .capacities = {5, 5}, .allowed = {}};
  // items 0 and 1 together weigh 6 > 5
  EXPECT_THROW(mkp_dw_bound(in, {{0, 0, -1}}), Error);
  // one entry short, one too many
  EXPECT_THROW(mkp_dw_bound(in, {{0, 1}}), Error);
  EXPECT_THROW(mkp_dw_bound(in, {{0, 1, -1, -1}}), Error);
  // no knapsack 2
  EXPECT_THROW(mkp_dw_bound(in, {{2, -1, -1}}), Error);
  // the second of two start solutions is the bad one
  EXPECT_THROW(mkp_dw_bound(in, {{0, 1, -1}, {0, 0, 1}}), Error);
  // a restriction broken: item 0 may not go into knapsack 1
  MkpInstance restricted = in;
  restricted.allowed = {{true, false}, {true, true}, {true, true}};
  EXPECT_THROW(mkp_dw_bound(restricted, {{1, 0, -1}}), Error);
  EXPECT_NO_THROW(mkp_dw_bound(restricted, {{0, 1, -1}}));
  // a malformed instance
  EXPECT_THROW(
      mkp_dw_bound(MkpInstance{.profits = {1, 2}, .weights = {1}, .capacities = {3}, .allowed = {}},
                   {}),
      Error);
  EXPECT_THROW(
      mkp_dw_bound(MkpInstance{.profits = {1}, .weights = {1}, .capacities = {-3}, .allowed = {}},
                   {}),
      Error);
  // bad options, in validate() and through the call
  DwOptions o;
  EXPECT_NO_THROW(o.validate());
  o.max_rounds = -1;
  EXPECT_THROW(o.validate(), Error);
  EXPECT_THROW(mkp_dw_bound(in, {}, o), Error);
  try {
    o.validate();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("max_rounds"), std::string::npos) << e.what();
  }
  o.max_rounds = 10;
  o.time_limit_seconds = std::nan("");
  EXPECT_THROW(o.validate(), Error);
  try {
    o.validate();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("time_limit_seconds"), std::string::npos) << e.what();
  }
  o.time_limit_seconds = -1.0;
  EXPECT_THROW(o.validate(), Error);
  // the knapsack search's option
  MkpOptions mo;
  mo.dw_root_rounds = -1;
  EXPECT_THROW(mo.validate(), Error);
}

// the same instance and start give the same result (the LP only picks the multipliers, the
// bound is integer arithmetic)
TEST(MkpDw, Deterministic) {
  const MkpInstance in = testing_cases::iscor_dissimilar(40, 6, 5);
  const std::vector<std::vector<int>> start = {mkp_heuristic(in).assignment};
  const DwResult a = mkp_dw_bound(in, start);
  const DwResult b = mkp_dw_bound(in, start);
  EXPECT_EQ(a.bound, b.bound);
  EXPECT_EQ(a.rounds, b.rounds);
  EXPECT_EQ(a.multipliers, b.multipliers);
  ASSERT_EQ(a.columns.size(), b.columns.size());
  for (std::size_t c = 0; c < a.columns.size(); ++c)
    EXPECT_EQ(a.columns[c].items, b.columns[c].items);
  EXPECT_EQ(mkp_pack_columns(in, a, 100'000), mkp_pack_columns(in, b, 100'000));
  // a valid bound on the branch and bound's optimum, the packing below it
  const MkpResult exact = solve_mkp(in);
  ASSERT_EQ(SolveStatus::Optimal, exact.status);
  EXPECT_GE(a.bound, exact.value);
  const std::vector<int> packed = mkp_pack_columns(in, a, 100'000);
  ASSERT_TRUE(mkp_is_feasible(in, packed));
  EXPECT_LE(mkp_value(in, packed), exact.value);
}

}  // namespace
}  // namespace dta::solvers
