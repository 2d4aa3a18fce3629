// Tests of the 0-1 multiple knapsack solvers: brute-force cross-checks on thousands of small
// random instances (every class, restrictions, ties, zero capacities, items that fit nowhere),
// the subset DP against the branch and bound on larger ones, limits, and bad input.
#include "solvers/mkp.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "model/error.h"
#include "model/random.h"
#include "solvers/instance_generator.h"
#include "solvers/mkp_test_cases.h"

namespace dta::solvers {
namespace {

// plain exhaustive enumeration: every item into one of the m knapsacks or none
struct BruteForce {
  const MkpInstance& in;
  std::vector<std::int64_t> load;
  std::int64_t best = 0;

  explicit BruteForce(const MkpInstance& instance)
      : in(instance), load(instance.capacities.size(), 0) {}

  void go(int i, std::int64_t value) {
    if (i == in.items()) {
      if (value > best) best = value;
      return;
    }
    go(i + 1, value);
    for (int j = 0; j < in.knapsacks(); ++j) {
      if (!in.may_assign(i, j)) continue;
      const std::size_t jj = static_cast<std::size_t>(j);
      const std::size_t ii = static_cast<std::size_t>(i);
      if (load[jj] + in.weights[ii] > in.capacities[jj]) continue;
      load[jj] += in.weights[ii];
      go(i + 1, value + in.profits[ii]);
      load[jj] -= in.weights[ii];
    }
  }
};

std::int64_t brute_force(const MkpInstance& in) {
  BruteForce b(in);
  b.go(0, 0);
  return b.best;
}

// small random instance with the awkward cases: ties (small ranges), zero weights and
// profits, zero capacities, items heavier than every knapsack, restrictions
MkpInstance random_small(Rng& rng, int n, int m) {
  MkpInstance in;
  const auto range = static_cast<std::int64_t>(2 + rng.uniform_int(20));
  const int kind = static_cast<int>(rng.uniform_int(6));  // unc, wcor, scor, iscor, ss, tiny ranges
  std::int64_t wsum = 0;
  for (int i = 0; i < n; ++i) {
    std::int64_t w =
        1 + static_cast<std::int64_t>(rng.uniform_int(static_cast<std::uint64_t>(range)));
    std::int64_t p =
        1 + static_cast<std::int64_t>(rng.uniform_int(static_cast<std::uint64_t>(range)));
    if (kind == 1)
      p = std::max<std::int64_t>(1, w - 2 + static_cast<std::int64_t>(rng.uniform_int(5)));
    if (kind == 2) p = w + 3;
    if (kind == 3) w = p + 3;
    if (kind == 4) p = w;
    if (kind == 5) {
      w = static_cast<std::int64_t>(rng.uniform_int(3));
      p = static_cast<std::int64_t>(rng.uniform_int(3));
    }
    if (rng.bernoulli(0.05)) w = 0;
    if (rng.bernoulli(0.05)) p = 0;
    in.weights.push_back(w);
    in.profits.push_back(p);
    wsum += w;
  }
  for (int j = 0; j < m; ++j) {
    std::int64_t c = static_cast<std::int64_t>(
        rng.uniform_int(static_cast<std::uint64_t>(wsum / std::max(1, m) + 2)));
    if (rng.bernoulli(0.1)) c = 0;
    // equal capacities now and then, so that symmetry handling is exercised
    if (j > 0 && rng.bernoulli(0.3)) c = in.capacities.back();
    in.capacities.push_back(c);
  }
  if (rng.bernoulli(0.4)) {
    in.allowed.assign(static_cast<std::size_t>(n),
                      std::vector<bool>(static_cast<std::size_t>(m), true));
    for (auto& row : in.allowed) {
      for (std::size_t j = 0; j < row.size(); ++j) row[j] = rng.bernoulli(0.7);
    }
  }
  return in;
}

// every invariant of one instance whose optimum is `opt`
void check_instance(const MkpInstance& in, std::int64_t opt, const std::string& label) {
  SCOPED_TRACE(label);
  const MkpResult r = solve_mkp(in);
  ASSERT_TRUE(mkp_is_feasible(in, r.assignment));
  EXPECT_EQ(SolveStatus::Optimal, r.status);
  EXPECT_EQ(opt, r.value);
  EXPECT_EQ(opt, mkp_value(in, r.assignment));
  EXPECT_EQ(opt, r.upper_bound);

  // LP >= surrogate >= optimum >= heuristic
  const std::int64_t surrogate = mkp_surrogate_bound(in);
  const double lp = mkp_lp_bound(in);
  const MkpResult h = mkp_heuristic(in);
  EXPECT_GE(lp + 1e-9, static_cast<double>(surrogate));
  EXPECT_GE(surrogate, opt);
  EXPECT_GE(mkp_fill_count_bound(in), opt);
  EXPECT_GE(opt, h.value);
  ASSERT_TRUE(mkp_is_feasible(in, h.assignment));
  EXPECT_EQ(h.value, mkp_value(in, h.assignment));
  EXPECT_EQ(surrogate, h.upper_bound);

  // the three searches, and every pruning rule switched off alone, give the same optimum
  for (MkpSearch search : {MkpSearch::Items, MkpSearch::BinCompletion, MkpSearch::Knapsacks}) {
    for (int variant = 0; variant < 6; ++variant) {
      MkpOptions o;
      o.search = search;
      o.symmetry = variant != 1;
      o.dominance = variant != 2;
      o.bound_and_bound = variant != 3;
      o.count_bound = variant != 5;
      if (variant == 4) {
        o.lagrangian_root_iterations = 0;
        o.lagrangian_node_iterations = 0;
      }
      const MkpResult v = solve_mkp(in, o);
      ASSERT_TRUE(mkp_is_feasible(in, v.assignment));
      EXPECT_EQ(opt, v.value) << "search " << static_cast<int>(search) << " variant " << variant;
      EXPECT_EQ(opt, v.upper_bound)
          << "search " << static_cast<int>(search) << " variant " << variant;
    }
  }

  // node limits: a feasible solution and a valid bound
  for (std::int64_t limit : {1, 2, 3, 5}) {
    MkpOptions o;
    o.node_limit = limit;
    o.search = limit == 2 ? MkpSearch::Items : limit == 3 ? MkpSearch::Knapsacks : MkpSearch::Auto;
    const MkpResult v = solve_mkp(in, o);
    ASSERT_TRUE(mkp_is_feasible(in, v.assignment));
    EXPECT_EQ(v.value, mkp_value(in, v.assignment));
    EXPECT_LE(v.value, opt);
    EXPECT_GE(v.upper_bound, opt);
    if (v.status == SolveStatus::Optimal) {
      EXPECT_EQ(opt, v.value);
    }
    EXPECT_LE(v.nodes, limit);
  }
}

TEST(Mkp, HeaderExample) {
  const MkpInstance mkp{
      .profits = {6, 5, 4}, .weights = {4, 3, 2}, .capacities = {5, 2}, .allowed = {}};
  const MkpResult r = solve_mkp(mkp);
  EXPECT_EQ(SolveStatus::Optimal, r.status);
  EXPECT_EQ(6 + 4, r.value);
  EXPECT_EQ((std::vector<int>{0, -1, 1}), r.assignment);
}

TEST(Mkp, RestrictionsDecide) {
  // item 0 is the best but may go only into knapsack 1, which is too small for it
  MkpInstance in{.profits = {10, 3, 3}, .weights = {5, 2, 2}, .capacities = {5, 4}, .allowed = {}};
  in.allowed = {{false, true}, {true, true}, {true, true}};
  const MkpResult r = solve_mkp(in);
  EXPECT_EQ(3 + 3, r.value);
  EXPECT_EQ(-1, r.assignment[0]);
  EXPECT_TRUE(mkp_is_feasible(in, r.assignment));
  // the surrogate drops item 0 (fits nowhere allowed), the LP does not
  EXPECT_EQ(3 + 3, mkp_surrogate_bound(in));
  EXPECT_DOUBLE_EQ(10.0 + 3.0 + 3.0 * 2.0 / 2.0, mkp_lp_bound(in));
}

TEST(Mkp, EmptyAndDegenerate) {
  EXPECT_EQ(0, solve_mkp(MkpInstance{}).value);
  const MkpInstance no_knapsacks{.profits = {3}, .weights = {1}, .capacities = {}, .allowed = {}};
  const MkpResult r = solve_mkp(no_knapsacks);
  EXPECT_EQ(0, r.value);
  EXPECT_EQ((std::vector<int>{-1}), r.assignment);
  // zero-weight items go in even with zero capacity
  const MkpInstance zero{.profits = {4, 5}, .weights = {0, 1}, .capacities = {0}, .allowed = {}};
  EXPECT_EQ(4, solve_mkp(zero).value);
  EXPECT_EQ(4, solve_mkp_dp(zero).value);
}

TEST(Mkp, BadInputThrows) {
  EXPECT_THROW(
      solve_mkp(MkpInstance{.profits = {1, 2}, .weights = {1}, .capacities = {3}, .allowed = {}}),
      Error);
  EXPECT_THROW(
      solve_mkp(MkpInstance{.profits = {1}, .weights = {-1}, .capacities = {3}, .allowed = {}}),
      Error);
  EXPECT_THROW(
      solve_mkp(MkpInstance{.profits = {-1}, .weights = {1}, .capacities = {3}, .allowed = {}}),
      Error);
  EXPECT_THROW(
      solve_mkp(MkpInstance{.profits = {1}, .weights = {1}, .capacities = {-3}, .allowed = {}}),
      Error);
  MkpInstance shape{.profits = {1}, .weights = {1}, .capacities = {3, 4}, .allowed = {}};
  shape.allowed = {{true}};
  EXPECT_THROW(solve_mkp(shape), Error);
  const std::int64_t big = std::numeric_limits<std::int64_t>::max() / 2 + 1;
  EXPECT_THROW(solve_mkp(MkpInstance{
                   .profits = {1, 1}, .weights = {1, 1}, .capacities = {big, big}, .allowed = {}}),
               Error);
  MkpOptions o;
  o.node_limit = -1;
  EXPECT_THROW(o.validate(), Error);
  o.node_limit = 0;
  o.time_limit_seconds = std::nan("");
  EXPECT_THROW(o.validate(), Error);
  try {
    solve_mkp(MkpInstance{.profits = {1}, .weights = {-1}, .capacities = {3}, .allowed = {}});
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("weights[0]"), std::string::npos) << e.what();
  }
  EXPECT_THROW(solve_mkp_dp(MkpInstance{.profits = std::vector<std::int64_t>(15, 1),
                                        .weights = std::vector<std::int64_t>(15, 1),
                                        .capacities = {3},
                                        .allowed = {}}),
               Error);
}

// the fill-count bound where the surrogate pools what no knapsack can hold: weights 9, 9, 6,
// profits w - 5, two knapsacks of 12. The surrogate fills 24 with all three (4 + 4 + 1); no
// knapsack takes two items (9 + 6 > 12), so at most one each, fill 9 + 9, loss 5 + 5
TEST(Mkp, FillCountBoundCountsItemsPerKnapsack) {
  const MkpInstance in{
      .profits = {4, 4, 1}, .weights = {9, 9, 6}, .capacities = {12, 12}, .allowed = {}};
  EXPECT_EQ(4 + 4 + 1, mkp_surrogate_bound(in));
  EXPECT_EQ((9 + 9) - (5 + 5), mkp_fill_count_bound(in));
  // relaxed, knapsack j may take 9 + 6 > 12 only up to its largest fill 9, so K = 2 still
  // fills 9 + 9 at most, while K = 3 fills min(9 + 9, 24) with losses 15
  EXPECT_EQ((9 + 9) - (5 + 5), mkp_fill_count_bound(in, false));
  EXPECT_EQ(4 + 4, solve_mkp(in).value);
  // restricted: the second 9 may go only into knapsack 0, so K = 2 needs a 9 and the 6
  MkpInstance restricted = in;
  restricted.allowed = {{true, true}, {true, false}, {true, true}};
  EXPECT_EQ(brute_force(restricted), solve_mkp(restricted).value);
  EXPECT_GE(mkp_fill_count_bound(restricted), brute_force(restricted));
}

// the nested fill-count bound: iscor dissimilar n = 1000, m = 10, seed 9 has knapsacks of 64
// and 1,113 that light items must fill; with all items' loss 10, K items fill at most 64 +
// 1,113 + the K - 2 (or more) heaviest, below the sum of the capacities 251,852, so the count
// 299 of the surrogate's optimum (248,872 - 10 = 248,862) is out of reach and the optimum
// 248,852 is proven at the root (it ran 900 s open before)
TEST(Mkp, FillCountBoundNestsTheSmallKnapsacks) {
  const MkpInstance in = testing_cases::iscor_dissimilar(1000, 10, 9);
  EXPECT_EQ(248872, mkp_surrogate_bound(in));
  EXPECT_EQ(248852, mkp_fill_count_bound(in, false));
  MkpOptions o;
  o.node_limit = 1;
  const MkpResult r = solve_mkp(in, o);
  EXPECT_EQ(SolveStatus::Optimal, r.status);
  EXPECT_EQ(248852, r.value);
}

// the same at n = 100: iscor dissimilar m = 10 seed 5 (knapsacks of 37 to 1,204 and three of
// 5,389 to 8,156), whose optimum 26,039 the search proved after 125,511 nodes without it
TEST(Mkp, FillCountBoundNestedProvesAHardInstance) {
  const MkpInstance in = testing_cases::iscor_dissimilar(100, 10, 5);
  MkpOptions o;
  o.node_limit = 5000;
  const MkpResult r = solve_mkp(in, o);
  EXPECT_EQ(SolveStatus::Optimal, r.status);
  EXPECT_EQ(26039, r.value);  // (in 527 nodes when written)
}

// the fill-count bound against brute force on thousands of small instances whose loss w - p is
// the same for every item (inverse strongly correlated, where it is meant to be tight), mixed
// with other classes and restrictions
TEST(Mkp, FillCountBoundAgainstBruteForce) {
  Rng rng(5151);
  int tight = 0, deficit_tighter = 0;
  for (int t = 0; t < 3000; ++t) {
    const int n = 1 + static_cast<int>(rng.uniform_int(9));
    const int m = 1 + static_cast<int>(rng.uniform_int(4));
    MkpInstance in = random_small(rng, n, m);
    if (t % 2 == 0) {
      // constant loss: w = p + loss
      const auto loss = static_cast<std::int64_t>(1 + rng.uniform_int(5));
      for (int i = 0; i < n; ++i) {
        in.weights[static_cast<std::size_t>(i)] = in.profits[static_cast<std::size_t>(i)] + loss;
      }
    }
    const std::int64_t opt = brute_force(in);
    const std::int64_t b = mkp_fill_count_bound(in);
    ASSERT_GE(b, opt) << "instance " << t;
    // relaxed per-knapsack fills: weaker, still a bound; without the deficit: weaker
    ASSERT_GE(mkp_fill_count_bound(in, false), b) << "instance " << t;
    const std::int64_t no_deficit = mkp_fill_count_bound(in, true, false);
    ASSERT_GE(no_deficit, b) << "instance " << t;
    deficit_tighter += no_deficit > b ? 1 : 0;
    tight += b == opt ? 1 : 0;
    // the search with and without it agrees with brute force
    for (bool on : {true, false}) {
      MkpOptions o;
      o.search = MkpSearch::Knapsacks;
      o.count_bound = on;
      const MkpResult r = solve_mkp(in, o);
      ASSERT_TRUE(mkp_is_feasible(in, r.assignment));
      ASSERT_EQ(opt, r.value) << "instance " << t << " count bound " << on;
      ASSERT_EQ(opt, r.upper_bound) << "instance " << t << " count bound " << on;
    }
  }
  // not a test of speed: the bound is exact on many of these tiny instances, and the deficit
  // tightens some
  EXPECT_GT(tight, 0);
  EXPECT_GT(deficit_tighter, 0);
  std::printf("fill-count bound: %d of 3000 equal to the optimum, %d tightened by the deficit\n",
              tight, deficit_tighter);
}

// thousands of small random instances against brute force
TEST(Mkp, RandomSmallAgainstBruteForce) {
  Rng rng(20261212);
  for (int t = 0; t < 2500; ++t) {
    const int n = 1 + static_cast<int>(rng.uniform_int(8));
    const int m = 1 + static_cast<int>(rng.uniform_int(3));
    const MkpInstance in = random_small(rng, n, m);
    const std::int64_t opt = brute_force(in);
    check_instance(in, opt, "random instance " + std::to_string(t));
    EXPECT_EQ(opt, solve_mkp_dp(in).value);
    if (testing::Test::HasFailure()) return;
  }
}

// the generator's standard classes, tiny range for ties, against brute force
TEST(Mkp, GeneratedClassesAgainstBruteForce) {
  for (const testing_cases::GeneratedCase& c : testing_cases::generated_small_cases(40, 5, 4, 2)) {
    check_instance(c.instance, brute_force(c.instance), c.label);
    if (testing::Test::HasFailure()) return;
  }
}

// the subset DP against the branch and bound where brute force would be slow
TEST(Mkp, DpAgainstBranchAndBound) {
  Rng rng(7);
  for (int t = 0; t < 60; ++t) {
    const int n = 10 + static_cast<int>(rng.uniform_int(3));
    const int m = 2 + static_cast<int>(rng.uniform_int(3));
    const MkpInstance in = random_small(rng, n, m);
    const MkpResult dp = solve_mkp_dp(in);
    ASSERT_TRUE(mkp_is_feasible(in, dp.assignment));
    EXPECT_EQ(dp.value, mkp_value(in, dp.assignment));
    for (MkpSearch search : {MkpSearch::Items, MkpSearch::BinCompletion, MkpSearch::Knapsacks}) {
      MkpOptions o;
      o.search = search;
      const MkpResult bb = solve_mkp(in, o);
      ASSERT_TRUE(mkp_is_feasible(in, bb.assignment));
      EXPECT_EQ(dp.value, bb.value) << "instance " << t << " search " << static_cast<int>(search);
      EXPECT_EQ(SolveStatus::Optimal, bb.status);
    }
  }
}

// many items per knapsack (where auto picks the knapsack-by-knapsack search) on the standard
// classes: the subset DP on 13 and 14 items against it, with and without symmetry and lagrangian
TEST(Mkp, KnapsackSearchAgainstDp) {
  const InstanceClass classes[] = {InstanceClass::Uncorrelated, InstanceClass::WeaklyCorrelated,
                                   InstanceClass::StronglyCorrelated,
                                   InstanceClass::InverseStronglyCorrelated,
                                   InstanceClass::SubsetSum};
  for (InstanceClass cls : classes) {
    for (CapacityKind cap : {CapacityKind::Similar, CapacityKind::Dissimilar}) {
      for (std::uint64_t seed = 1; seed <= 6; ++seed) {
        GeneratorOptions g;
        g.instance_class = cls;
        g.capacities = cap;
        g.n = 13 + static_cast<int>(seed % 2);
        g.m = 1 + static_cast<int>(seed % 2);  // n > 8 m: auto takes the knapsack search
        g.range = seed % 3 == 0 ? 30 : 300;
        g.allow_probability = seed % 4 == 0 ? 0.6 : 1.0;
        g.seed = seed;
        const MkpInstance in = generate_mkp(g);
        const std::int64_t opt = solve_mkp_dp(in).value;
        for (int variant = 0; variant < 3; ++variant) {
          MkpOptions o;
          o.symmetry = variant != 1;
          if (variant == 2) o.lagrangian_root_iterations = o.lagrangian_node_iterations = 0;
          const MkpResult r = solve_mkp(in, o);
          ASSERT_TRUE(mkp_is_feasible(in, r.assignment));
          EXPECT_EQ(opt, r.value) << to_string(cls) << " " << to_string(cap) << " seed " << seed
                                  << " variant " << variant;
          EXPECT_EQ(SolveStatus::Optimal, r.status);
        }
      }
    }
  }
}

// the knapsack search's filling dominance (a closed knapsack's filling improved by an item the
// path left out of it, or an item as heavy as one left out going in) against the search
// without it, and both against the subset DP on 14 items: the same optimum, never more nodes
// with it (it only prunes subtrees whose best is matched in one searched before), and fewer
// over the set (it fires)
TEST(Mkp, KnapsackSearchFillingDominance) {
  std::int64_t nodes_with = 0, nodes_without = 0;
  for (InstanceClass cls : {InstanceClass::Uncorrelated, InstanceClass::WeaklyCorrelated,
                            InstanceClass::StronglyCorrelated, InstanceClass::InverseStronglyCorrelated,
                            InstanceClass::SubsetSum}) {
    for (CapacityKind cap : {CapacityKind::Similar, CapacityKind::Dissimilar}) {
      for (int n : {14, 20}) {
        for (std::uint64_t seed = 1; seed <= 6; ++seed) {
          GeneratorOptions g;
          g.instance_class = cls;
          g.capacities = cap;
          g.n = n;
          g.m = seed % 2 == 0 ? 3 : 5;
          g.range = 100;
          g.allow_probability = seed >= 5 ? 0.7 : 1.0;
          g.seed = seed;
          const MkpInstance in = generate_mkp(g);
          MkpOptions with, without;
          with.search = without.search = MkpSearch::Knapsacks;
          without.dominance = false;
          const MkpResult a = solve_mkp(in, with);
          const MkpResult b = solve_mkp(in, without);
          const std::string label = std::string(to_string(cls)) + " " + std::string(to_string(cap)) +
                                    " n " + std::to_string(n) + " seed " + std::to_string(seed);
          ASSERT_TRUE(mkp_is_feasible(in, a.assignment)) << label;
          EXPECT_EQ(SolveStatus::Optimal, a.status) << label;
          EXPECT_EQ(SolveStatus::Optimal, b.status) << label;
          EXPECT_EQ(b.value, a.value) << label;
          if (n <= 14) {
            EXPECT_EQ(solve_mkp_dp(in).value, a.value) << label;
          }
          EXPECT_LE(a.nodes, b.nodes) << label;
          nodes_with += a.nodes;
          nodes_without += b.nodes;
        }
      }
    }
  }
  // (1182 against 1726 nodes when written; 1332 with the check at the knapsack's closing only)
  EXPECT_LT(nodes_with, nodes_without);
}

// limits on an instance big enough to need a search: feasible solution and a valid bound
TEST(Mkp, LimitsGiveFeasibleSolutionAndValidBound) {
  GeneratorOptions g;
  g.instance_class = InstanceClass::StronglyCorrelated;
  g.capacities = CapacityKind::Dissimilar;
  g.n = 25;
  g.m = 6;
  g.seed = 3;
  const MkpInstance in = generate_mkp(g);
  const MkpResult exact = solve_mkp(in);
  ASSERT_EQ(SolveStatus::Optimal, exact.status);
  for (std::int64_t limit : {1, 10, 100, 1000, 1001, 7, 70}) {
    MkpOptions o;
    o.node_limit = limit;
    o.search = limit % 7 == 0   ? MkpSearch::Knapsacks
               : limit % 2 == 1 ? MkpSearch::Items
                                : MkpSearch::BinCompletion;
    const MkpResult r = solve_mkp(in, o);
    ASSERT_TRUE(mkp_is_feasible(in, r.assignment));
    EXPECT_LE(r.value, exact.value);
    EXPECT_GE(r.upper_bound, exact.value);
    EXPECT_LE(r.nodes, limit);
    if (r.status == SolveStatus::Feasible) {
      EXPECT_LT(r.value, r.upper_bound);
    }
  }
  MkpOptions o;
  o.time_limit_seconds = 1e-6;
  const MkpResult r = solve_mkp(in, o);
  ASSERT_TRUE(mkp_is_feasible(in, r.assignment));
  EXPECT_GE(r.upper_bound, exact.value);
}

}  // namespace
}  // namespace dta::solvers
