// Tests of the Dantzig-Wolfe bound of the multiple knapsack (mkp_dw.h): thousands of small
// random instances against the subset DP and subset enumeration (the bound, its multipliers,
// the master LP value, the columns, the packing of the columns), the branch and bound with and
// without the column generation at its root, hand-worked examples, the target, bad input.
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
#include "solvers/mkp_test_cases.h"
#include "tests/sample_scale.h"

namespace dta::solvers {
namespace {

std::size_t sz(int i) { return static_cast<std::size_t>(i); }

std::int64_t uniform(Rng& rng, std::int64_t n) {
  return static_cast<std::int64_t>(rng.uniform_int(static_cast<std::uint64_t>(n)));
}

// small random instance of one of the classes (0 uncorrelated, 1 weakly, 2 strongly, 3 inverse
// strongly correlated, 4 subset sum, 5 tiny ranges for ties), with zero weights and profits,
// zero capacities, equal capacities, items heavier than every knapsack and, if `restricted`,
// a random `allowed` table
MkpInstance random_instance(Rng& rng, int n, int m, int kind, bool restricted) {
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
std::int64_t lagrangian_by_enumeration(const MkpInstance& in, const std::vector<std::int64_t>& lam,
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
// used to crash on a master without a column) and no column is packed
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

// ---- reduced-cost fixing from the multipliers (mkp_dw_fixing) ----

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
// it wrapped to 4, passed the budget test and the DP wrote far out of bounds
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
