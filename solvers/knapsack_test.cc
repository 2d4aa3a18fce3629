// 0-1 knapsack solvers against exhaustive enumeration, plus edge cases and limits.
#include "solvers/knapsack.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include "model/error.h"
#include "solvers/instance_generator.h"

#include "model/random.h"

namespace dta::solvers {
namespace {

// the optimum by trying all 2^n subsets
std::int64_t brute_force(const KnapsackInstance& kp) {
  const int n = kp.size();
  std::int64_t best = 0;
  for (std::uint32_t mask = 0; mask < (1U << n); ++mask) {
    std::int64_t p = 0;
    std::int64_t w = 0;
    for (int i = 0; i < n; ++i) {
      if ((mask >> i) & 1U) {
        p += kp.profits[static_cast<std::size_t>(i)];
        w += kp.weights[static_cast<std::size_t>(i)];
      }
    }
    if (w <= kp.capacity) best = std::max(best, p);
  }
  return best;
}

// the result's solution is ascending, distinct, feasible and worth `value`
void expect_consistent(const KnapsackInstance& kp, const KnapsackResult& r) {
  std::int64_t p = 0;
  std::int64_t w = 0;
  for (std::size_t q = 0; q < r.selected.size(); ++q) {
    const int i = r.selected[q];
    ASSERT_GE(i, 0);
    ASSERT_LT(i, kp.size());
    if (q > 0) {
      ASSERT_LT(r.selected[q - 1], i);
    }
    p += kp.profits[static_cast<std::size_t>(i)];
    w += kp.weights[static_cast<std::size_t>(i)];
  }
  EXPECT_LE(w, kp.capacity);
  EXPECT_EQ(p, r.value);
  EXPECT_GE(r.upper_bound, r.value);
}

// a small instance of a class, then altered: random capacity (zero sometimes), some items
// heavier than the capacity, some of weight or profit zero
KnapsackInstance small_instance(InstanceClass c, std::uint64_t seed, Rng& rng) {
  GeneratorOptions g;
  g.instance_class = c;
  g.n = 2 + static_cast<int>(rng.uniform_int(12));
  g.range = 10 + static_cast<std::int64_t>(rng.uniform_int(3)) * 45;  // 10 (many ties), 55, 100
  g.seed = seed;
  KnapsackInstance kp = generate_knapsack(g);
  std::int64_t total = 0;
  for (std::int64_t w : kp.weights) total += w;
  switch (rng.uniform_int(6)) {
    case 0: kp.capacity = 0; break;
    case 1: kp.capacity = static_cast<std::int64_t>(rng.uniform_int(static_cast<std::uint64_t>(total) + 1)); break;
    case 2: kp.capacity = total + 5; break;
    default: break;  // half the weight sum
  }
  for (std::size_t i = 0; i < kp.weights.size(); ++i) {
    switch (rng.uniform_int(10)) {
      case 0: kp.weights[i] = 0; break;
      case 1: kp.weights[i] = kp.capacity + 1 + static_cast<std::int64_t>(rng.uniform_int(20)); break;
      case 2: kp.profits[i] = 0; break;
      default: break;
    }
  }
  return kp;
}

class KnapsackBruteForce : public ::testing::TestWithParam<InstanceClass> {};

TEST_P(KnapsackBruteForce, EverySolverMatchesEnumeration) {
  Rng rng(derive_seed(7, {static_cast<std::uint64_t>(GetParam())}));
  for (std::uint64_t s = 1; s <= 1500; ++s) {
    const KnapsackInstance kp = small_instance(GetParam(), s, rng);
    const std::int64_t opt = brute_force(kp);
    const KnapsackResult dp = solve_knapsack_dp(kp);
    const KnapsackResult bb = solve_knapsack_bb(kp);
    const KnapsackResult best = solve_knapsack(kp);
    // the cardinality bound and the swap incumbent from the start, and never
    const KnapsackResult card = solve_knapsack_bb(kp, KnapsackOptions{.cardinality_bound_states = 0});
    const KnapsackResult plain = solve_knapsack_bb(kp, KnapsackOptions{.cardinality_bound_states = -1});
    SCOPED_TRACE(testing::Message() << "seed " << s << " n " << kp.size() << " c " << kp.capacity);
    for (const KnapsackResult* r : {&dp, &bb, &best, &card, &plain}) {
      expect_consistent(kp, *r);
      EXPECT_EQ(SolveStatus::Optimal, r->status);
      EXPECT_EQ(opt, r->value);
      EXPECT_EQ(opt, r->upper_bound);
    }
    // the tiny bit budget forces the divide-and-conquer DP
    const KnapsackResult dc = solve_knapsack_dp(kp, 64);
    expect_consistent(kp, dc);
    EXPECT_EQ(opt, dc.value);
    EXPECT_GE(dantzig_bound(kp), static_cast<double>(opt) - 1e-9);
    if (HasFailure()) return;
  }
}

// the DP over several capacities: each capacity's result against enumeration, on the same
// altered small instances plus a spread of capacities (0, below and above the weight sum,
// repeated ones, unsorted)
TEST_P(KnapsackBruteForce, SeveralCapacitiesMatchEnumeration) {
  Rng rng(derive_seed(11, {static_cast<std::uint64_t>(GetParam())}));
  for (std::uint64_t s = 1; s <= 600; ++s) {
    KnapsackInstance kp = small_instance(GetParam(), s, rng);
    std::int64_t total = 0;
    for (std::int64_t w : kp.weights) total += w;
    std::vector<std::int64_t> caps;
    const int k = 1 + static_cast<int>(rng.uniform_int(5));
    for (int q = 0; q < k; ++q) caps.push_back(static_cast<std::int64_t>(rng.uniform_int(static_cast<std::uint64_t>(total) + 8)));
    if (rng.uniform_int(3) == 0) caps.push_back(caps.front());
    const std::vector<KnapsackResult> res = solve_knapsack_dp_capacities(kp, caps);
    ASSERT_EQ(caps.size(), res.size());
    for (std::size_t q = 0; q < caps.size(); ++q) {
      kp.capacity = caps[q];
      SCOPED_TRACE(testing::Message() << "seed " << s << " n " << kp.size() << " capacity " << caps[q]);
      expect_consistent(kp, res[q]);
      EXPECT_EQ(SolveStatus::Optimal, res[q].status);
      EXPECT_EQ(brute_force(kp), res[q].value);
      EXPECT_EQ(res[q].value, res[q].upper_bound);
    }
    if (HasFailure()) return;
  }
}

// a cutoff below the optimum changes nothing; at or above it the solution, still feasible, is
// worth at most the optimum and the bound lies between the optimum and the cutoff (Optimal
// exactly when the two meet)
TEST_P(KnapsackBruteForce, CutoffKeepsTheOptimumOrBoundsIt) {
  Rng rng(derive_seed(13, {static_cast<std::uint64_t>(GetParam())}));
  for (std::uint64_t s = 1; s <= 800; ++s) {
    const KnapsackInstance kp = small_instance(GetParam(), s, rng);
    const std::int64_t opt = brute_force(kp);
    constexpr std::int64_t kMost = std::numeric_limits<std::int64_t>::max();
    for (std::int64_t cutoff : {opt - 1000, opt - 3, opt - 1, opt, opt + 1, opt + 4, kMost}) {
      KnapsackOptions o;
      o.cutoff = cutoff;
      // (with the cardinality bound from the start too: its limits use the cutoff as well)
      for (std::int64_t card : {20'000, 0}) {
        o.cardinality_bound_states = card;
        const KnapsackResult r = solve_knapsack(kp, o);
        SCOPED_TRACE(testing::Message() << "seed " << s << " n " << kp.size() << " c " << kp.capacity
                                        << " cutoff " << o.cutoff << " card " << card);
        expect_consistent(kp, r);
        if (cutoff < opt) {
          EXPECT_EQ(SolveStatus::Optimal, r.status);
          EXPECT_EQ(opt, r.value);
          EXPECT_EQ(opt, r.upper_bound);
        } else {
          EXPECT_LE(r.value, opt);
          EXPECT_GE(r.upper_bound, opt);
          EXPECT_LE(r.upper_bound, std::max(r.value, o.cutoff));
          EXPECT_EQ(r.value == r.upper_bound ? SolveStatus::Optimal : SolveStatus::Feasible, r.status);
        }
      }
    }
    if (HasFailure()) return;
  }
}

INSTANTIATE_TEST_SUITE_P(Classes, KnapsackBruteForce,
                         ::testing::Values(InstanceClass::Uncorrelated, InstanceClass::WeaklyCorrelated,
                                           InstanceClass::StronglyCorrelated,
                                           InstanceClass::InverseStronglyCorrelated, InstanceClass::SubsetSum,
                                           InstanceClass::AlmostStronglyCorrelated));

// medium instances: the core algorithm against the DP (both exact, different methods)
TEST(Knapsack, CoreMatchesDpOnMediumInstances) {
  for (InstanceClass c : {InstanceClass::Uncorrelated, InstanceClass::WeaklyCorrelated, InstanceClass::StronglyCorrelated,
                          InstanceClass::InverseStronglyCorrelated, InstanceClass::SubsetSum,
                          InstanceClass::AlmostStronglyCorrelated}) {
    for (int n : {50, 200, 500}) {
      for (std::uint64_t seed = 1; seed <= 4; ++seed) {
        GeneratorOptions g{.instance_class = c, .n = n, .range = 300, .seed = seed};
        const KnapsackInstance kp = generate_knapsack(g);
        const KnapsackResult dp = solve_knapsack_dp(kp);
        const KnapsackResult bb = solve_knapsack_bb(kp);
        const KnapsackResult card = solve_knapsack_bb(kp, KnapsackOptions{.cardinality_bound_states = 0});
        SCOPED_TRACE(testing::Message() << to_string(c) << " n " << n << " seed " << seed);
        expect_consistent(kp, bb);
        expect_consistent(kp, card);
        EXPECT_EQ(dp.value, bb.value);
        EXPECT_EQ(dp.value, card.value);
        EXPECT_EQ(SolveStatus::Optimal, bb.status);
        EXPECT_EQ(SolveStatus::Optimal, card.status);
        EXPECT_GE(dantzig_bound(kp), static_cast<double>(dp.value) - 1e-6);
      }
    }
  }
}

// the cutoff prunes: at the optimum itself the core search creates fewer states in all than
// without it on medium instances whose search is not trivial (not on each one: the items its
// reductions drop change the order the core grows in), and its bound is the optimum
TEST(Knapsack, CutoffAtTheOptimumCreatesFewerStates) {
  std::int64_t plain_states = 0, cut_states = 0;
  for (InstanceClass c : {InstanceClass::WeaklyCorrelated, InstanceClass::StronglyCorrelated,
                          InstanceClass::InverseStronglyCorrelated}) {
    for (std::uint64_t seed = 1; seed <= 4; ++seed) {
      GeneratorOptions g{.instance_class = c, .n = 500, .range = 1000, .seed = seed};
      const KnapsackInstance kp = generate_knapsack(g);
      const KnapsackResult plain = solve_knapsack(kp);
      KnapsackOptions o;
      o.cutoff = plain.value;
      const KnapsackResult cut = solve_knapsack(kp, o);
      SCOPED_TRACE(testing::Message() << to_string(c) << " seed " << seed);
      EXPECT_EQ(plain.value, cut.upper_bound);
      plain_states += plain.nodes;
      cut_states += cut.nodes;
    }
  }
  // (189,908 against 253,390 states when written)
  EXPECT_LT(cut_states, plain_states);
}

// the LP relaxation written plainly: sort by efficiency, fill, a fraction of the first misfit
double lp_by_sorting(const KnapsackInstance& kp) {
  std::vector<int> order;
  double value = 0;
  for (int i = 0; i < kp.size(); ++i) {
    const auto q = static_cast<std::size_t>(i);
    if (kp.weights[q] == 0) value += static_cast<double>(kp.profits[q]);
    else order.push_back(i);
  }
  auto eff = [&](int i) {
    const auto q = static_cast<std::size_t>(i);
    return static_cast<double>(kp.profits[q]) / static_cast<double>(kp.weights[q]);
  };
  std::sort(order.begin(), order.end(), [&](int a, int b) { return eff(a) > eff(b); });
  double room = static_cast<double>(kp.capacity);
  for (int i : order) {
    const auto q = static_cast<std::size_t>(i);
    const auto w = static_cast<double>(kp.weights[q]);
    if (w <= room) {
      room -= w;
      value += static_cast<double>(kp.profits[q]);
    } else {
      value += room * eff(i);
      break;
    }
  }
  return value;
}

TEST(Knapsack, DantzigBoundMatchesSorting) {
  for (InstanceClass c : {InstanceClass::Uncorrelated, InstanceClass::WeaklyCorrelated, InstanceClass::StronglyCorrelated,
                          InstanceClass::InverseStronglyCorrelated, InstanceClass::SubsetSum}) {
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      const KnapsackInstance kp = generate_knapsack({.instance_class = c, .n = 50 + 97 * static_cast<int>(seed), .seed = seed});
      const double expected = lp_by_sorting(kp);
      EXPECT_NEAR(expected, dantzig_bound(kp), 1e-9 * expected) << to_string(c) << " seed " << seed;
    }
  }
}

TEST(Knapsack, HeaderExample) {
  const KnapsackInstance kp{.profits = {10, 7, 5}, .weights = {4, 3, 2}, .capacity = 5};
  const KnapsackResult r = solve_knapsack(kp);
  EXPECT_EQ(SolveStatus::Optimal, r.status);
  EXPECT_EQ(7 + 5, r.value);
  EXPECT_EQ((std::vector<int>{1, 2}), r.selected);
  // LP: items 0 and 2 have efficiency 2.5; item 0 whole, then half of item 2
  EXPECT_DOUBLE_EQ(10 + 5 * 0.5, dantzig_bound(kp));
}

TEST(Knapsack, EmptyAndDegenerateInstances) {
  const KnapsackInstance empty;
  EXPECT_EQ(0, solve_knapsack(empty).value);
  EXPECT_EQ(0, solve_knapsack_dp(empty).value);
  EXPECT_DOUBLE_EQ(0.0, dantzig_bound(empty));
  // zero capacity: only the zero-weight items
  const KnapsackInstance zero{.profits = {5, 3, 4}, .weights = {1, 0, 0}, .capacity = 0};
  EXPECT_EQ(3 + 4, solve_knapsack(zero).value);
  EXPECT_EQ((std::vector<int>{1, 2}), solve_knapsack(zero).selected);
  EXPECT_EQ(3 + 4, solve_knapsack_dp(zero).value);
  // everything fits
  const KnapsackInstance all{.profits = {1, 2, 3}, .weights = {1, 2, 3}, .capacity = 6};
  EXPECT_EQ(1 + 2 + 3, solve_knapsack(all).value);
  // nothing fits
  const KnapsackInstance none{.profits = {1, 2}, .weights = {7, 8}, .capacity = 6};
  EXPECT_EQ(0, solve_knapsack(none).value);
  EXPECT_TRUE(solve_knapsack(none).selected.empty());
}

TEST(Knapsack, LargeNumbersDoNotOverflow) {
  // weights near 2^60: the bound products need more than 64 bits
  const std::int64_t big = std::int64_t{1} << 60;
  const KnapsackInstance kp{.profits = {big / 2, big / 2 - 1, big / 4}, .weights = {big / 2, big / 3, big / 4},
                            .capacity = big / 2 + big / 4};
  const KnapsackResult r = solve_knapsack(kp);
  expect_consistent(kp, r);
  EXPECT_EQ(big / 2 + big / 4, r.value);
}

// no capacities, no items, and every item forced (weight 0) or useless (profit 0)
TEST(Knapsack, SeveralCapacitiesDegenerate) {
  const KnapsackInstance kp{.profits = {5, 0, 3}, .weights = {0, 2, 4}, .capacity = 0};
  EXPECT_TRUE(solve_knapsack_dp_capacities(kp, {}).empty());
  const std::vector<KnapsackResult> res = solve_knapsack_dp_capacities(kp, {0, 3, 4, 100});
  ASSERT_EQ(4U, res.size());
  EXPECT_EQ(std::vector<int>{0}, res[0].selected);
  EXPECT_EQ(5, res[1].value);
  EXPECT_EQ((std::vector<int>{0, 2}), res[2].selected);
  EXPECT_EQ(8, res[3].value);
  const std::vector<KnapsackResult> none = solve_knapsack_dp_capacities(KnapsackInstance{}, {0, 7});
  ASSERT_EQ(2U, none.size());
  EXPECT_EQ(0, none[1].value);
  EXPECT_TRUE(none[1].selected.empty());
}

// a negative capacity, a malformed instance and a table over the cell limit are refused
TEST(Knapsack, SeveralCapacitiesBadInputThrows) {
  const KnapsackInstance kp{.profits = {5, 4}, .weights = {3, 2}, .capacity = 0};
  EXPECT_THROW(solve_knapsack_dp_capacities(kp, {4, -1}), Error);
  const KnapsackInstance bad{.profits = {5}, .weights = {3, 2}, .capacity = 0};
  EXPECT_THROW(solve_knapsack_dp_capacities(bad, {4}), Error);
  // 2 items by the capacities 0..4: 10 cells; up to 100 the table stops at the weight sum 5
  EXPECT_NO_THROW(solve_knapsack_dp_capacities(kp, {4}, 10));
  EXPECT_THROW(solve_knapsack_dp_capacities(kp, {4}, 9), Error);
  EXPECT_NO_THROW(solve_knapsack_dp_capacities(kp, {100}, 12));
  EXPECT_THROW(solve_knapsack_dp_capacities(kp, {100}, 11), Error);
  // a capacity row above 2^26 (the capacity counts only up to the weight sum)
  EXPECT_NO_THROW(solve_knapsack_dp_capacities(kp, {std::int64_t{1} << 40}));
  const KnapsackInstance heavy{.profits = {1, 1}, .weights = {std::int64_t{1} << 30, std::int64_t{1} << 30}, .capacity = 0};
  EXPECT_THROW(solve_knapsack_dp_capacities(heavy, {std::int64_t{1} << 40}), Error);
}

TEST(Knapsack, InvalidInstancesAndOptionsThrow) {
  EXPECT_THROW(validate(KnapsackInstance{.profits = {1}, .weights = {}, .capacity = 1}), Error);
  EXPECT_THROW(validate(KnapsackInstance{.profits = {-1}, .weights = {1}, .capacity = 1}), Error);
  EXPECT_THROW(validate(KnapsackInstance{.profits = {1}, .weights = {-1}, .capacity = 1}), Error);
  EXPECT_THROW(validate(KnapsackInstance{.profits = {1}, .weights = {1}, .capacity = -1}), Error);
  const std::int64_t huge = std::numeric_limits<std::int64_t>::max();
  EXPECT_THROW(solve_knapsack(KnapsackInstance{.profits = {huge, huge}, .weights = {1, 1}, .capacity = 1}), Error);
  EXPECT_THROW(solve_knapsack_dp(KnapsackInstance{.profits = {1, 1}, .weights = {huge / 2, huge / 2}, .capacity = huge / 2 + 1}), Error);
  EXPECT_THROW((KnapsackOptions{.node_limit = -1}.validate()), Error);
  EXPECT_THROW((KnapsackOptions{.cardinality_bound_states = -2}.validate()), Error);
  EXPECT_THROW((KnapsackOptions{.time_limit_seconds = -1.0}.validate()), Error);
  EXPECT_THROW((KnapsackOptions{.time_limit_seconds = std::numeric_limits<double>::quiet_NaN()}.validate()), Error);
}

// a node limit stops the core early with a feasible solution and a valid bound
TEST(Knapsack, NodeLimitGivesFeasibleSolutionAndValidBound) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    GeneratorOptions g{.instance_class = InstanceClass::StronglyCorrelated, .n = 2000, .range = 1000, .seed = seed};
    const KnapsackInstance kp = generate_knapsack(g);
    const KnapsackResult exact = solve_knapsack(kp);
    const KnapsackResult limited = solve_knapsack(kp, KnapsackOptions{.node_limit = 50});
    expect_consistent(kp, limited);
    EXPECT_LE(limited.value, exact.value);
    EXPECT_GE(limited.upper_bound, exact.value);
    if (limited.status == SolveStatus::Optimal) {
      EXPECT_EQ(exact.value, limited.value);
    } else {
      EXPECT_EQ(SolveStatus::Feasible, limited.status);
    }
  }
}

}  // namespace
}  // namespace dta::solvers
