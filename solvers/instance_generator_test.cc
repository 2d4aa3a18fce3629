// The generator's classes, capacities and determinism, checked statistically with fixed seeds.
#include "solvers/instance_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "model/error.h"

namespace dta::solvers {
namespace {

double mean(const std::vector<std::int64_t>& v) {
  return static_cast<double>(std::accumulate(v.begin(), v.end(), std::int64_t{0})) / static_cast<double>(v.size());
}

// sample correlation of profits and weights
double correlation(const std::vector<std::int64_t>& p, const std::vector<std::int64_t>& w) {
  const double mp = mean(p);
  const double mw = mean(w);
  double spw = 0, spp = 0, sww = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double a = static_cast<double>(p[i]) - mp;
    const double b = static_cast<double>(w[i]) - mw;
    spw += a * b;
    spp += a * a;
    sww += b * b;
  }
  return spw / std::sqrt(spp * sww);
}

constexpr int kN = 20000;
constexpr std::int64_t kR = 1000;

TEST(InstanceGenerator, UncorrelatedIsUniformAndIndependent) {
  const KnapsackInstance kp = generate_knapsack({.instance_class = InstanceClass::Uncorrelated, .n = kN, .range = kR, .seed = 3});
  // uniform on [10, R]: mean (10 + R) / 2, standard error about 290 / sqrt(n) ~ 2
  EXPECT_NEAR((10 + kR) / 2.0, mean(kp.weights), 10.0);
  EXPECT_NEAR((10 + kR) / 2.0, mean(kp.profits), 10.0);
  EXPECT_NEAR(0.0, correlation(kp.profits, kp.weights), 0.03);
  EXPECT_EQ(10, *std::min_element(kp.weights.begin(), kp.weights.end()));
  EXPECT_EQ(kR, *std::max_element(kp.weights.begin(), kp.weights.end()));
  const std::int64_t total = std::accumulate(kp.weights.begin(), kp.weights.end(), std::int64_t{0});
  EXPECT_EQ(total / 2, kp.capacity);
}

TEST(InstanceGenerator, WeaklyCorrelatedStaysWithinRangeOverTen) {
  const KnapsackInstance kp = generate_knapsack({.instance_class = InstanceClass::WeaklyCorrelated, .n = kN, .range = kR, .seed = 4});
  std::int64_t max_gap = 0;
  for (std::size_t i = 0; i < kp.profits.size(); ++i) {
    EXPECT_GE(kp.profits[i], 1);
    max_gap = std::max(max_gap, std::abs(kp.profits[i] - kp.weights[i]));
  }
  EXPECT_EQ(kR / 10, max_gap);  // the extremes are reached with n = 20000
  EXPECT_GT(correlation(kp.profits, kp.weights), 0.95);
  // p - w is symmetric around 0 where the floor at 1 does not bite (mean within 2 of 0)
  std::vector<std::int64_t> gap;
  for (std::size_t i = 0; i < kp.profits.size(); ++i) gap.push_back(kp.profits[i] - kp.weights[i] + kR / 10);
  EXPECT_NEAR(kR / 10.0, mean(gap), 2.0);
}

TEST(InstanceGenerator, CorrelatedClassesFollowTheirFormulas) {
  const KnapsackInstance s = generate_knapsack({.instance_class = InstanceClass::StronglyCorrelated, .n = kN, .range = kR, .seed = 5});
  const KnapsackInstance is = generate_knapsack({.instance_class = InstanceClass::InverseStronglyCorrelated, .n = kN, .range = kR, .seed = 5});
  const KnapsackInstance ss = generate_knapsack({.instance_class = InstanceClass::SubsetSum, .n = kN, .range = kR, .seed = 5});
  for (int i = 0; i < kN; ++i) {
    const auto q = static_cast<std::size_t>(i);
    ASSERT_EQ(s.weights[q] + 10, s.profits[q]);
    ASSERT_EQ(is.profits[q] + 10, is.weights[q]);
    ASSERT_EQ(ss.weights[q], ss.profits[q]);
  }
  EXPECT_NEAR((10 + kR) / 2.0, mean(s.weights), 10.0);
  EXPECT_NEAR((10 + kR) / 2.0, mean(is.profits), 10.0);
  EXPECT_NEAR((10 + kR) / 2.0, mean(ss.weights), 10.0);
}

TEST(InstanceGenerator, AlmostStronglyCorrelatedProfitsAreWithinTheirBand) {
  const KnapsackInstance a =
      generate_knapsack({.instance_class = InstanceClass::AlmostStronglyCorrelated, .n = kN, .range = kR, .seed = 5});
  std::int64_t lowest = kR;
  std::int64_t highest = -kR;
  for (int i = 0; i < kN; ++i) {
    const auto q = static_cast<std::size_t>(i);
    ASSERT_GE(a.weights[q], 10);
    ASSERT_LE(a.weights[q], kR);
    lowest = std::min(lowest, a.profits[q] - a.weights[q]);
    highest = std::max(highest, a.profits[q] - a.weights[q]);
  }
  // p - w in [R/10 - R/500, R/10 + R/500], both ends reached with n = 20000
  EXPECT_EQ(kR / 10 - kR / 500, lowest);
  EXPECT_EQ(kR / 10 + kR / 500, highest);
  EXPECT_EQ(to_string(InstanceClass::AlmostStronglyCorrelated), "ascor");
}

TEST(InstanceGenerator, SimilarCapacitiesAreWithinFortyToSixtyPercent) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const MkpInstance mkp = generate_mkp({.n = 200, .m = 5, .range = kR, .seed = seed});
    const std::int64_t w = std::accumulate(mkp.weights.begin(), mkp.weights.end(), std::int64_t{0});
    std::int64_t total = 0;
    for (int j = 0; j < 4; ++j) {
      const std::int64_t c = mkp.capacities[static_cast<std::size_t>(j)];
      EXPECT_GE(c, w * 4 / (10 * 5));
      EXPECT_LE(c, w * 6 / (10 * 5));
      total += c;
    }
    total += mkp.capacities[4];
    EXPECT_EQ(w / 2, total);
    EXPECT_TRUE(mkp.allowed.empty());
  }
}

TEST(InstanceGenerator, DissimilarCapacitiesHalveWhatIsLeftAndPassTheRedrawTest) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const MkpInstance mkp = generate_mkp({.capacities = CapacityKind::Dissimilar, .n = 40, .m = 5, .range = kR, .seed = seed});
    const std::int64_t w = std::accumulate(mkp.weights.begin(), mkp.weights.end(), std::int64_t{0});
    std::int64_t used = 0;
    for (int j = 0; j < 4; ++j) {
      const std::int64_t c = mkp.capacities[static_cast<std::size_t>(j)];
      EXPECT_LE(c, (w / 2 - used) / 2);
      used += c;
    }
    EXPECT_EQ(w / 2, used + mkp.capacities[4]);
    // the redraw condition
    const std::int64_t wmin = *std::min_element(mkp.weights.begin(), mkp.weights.end());
    const std::int64_t wmax = *std::max_element(mkp.weights.begin(), mkp.weights.end());
    EXPECT_GE(*std::min_element(mkp.capacities.begin(), mkp.capacities.end()), wmin);
    EXPECT_GE(*std::max_element(mkp.capacities.begin(), mkp.capacities.end()), wmax);
  }
}

TEST(InstanceGenerator, RestrictionsHaveTheRequestedDensity) {
  const MkpInstance mkp = generate_mkp({.n = 2000, .m = 10, .allow_probability = 0.3, .seed = 9});
  ASSERT_EQ(2000u, mkp.allowed.size());
  int allowed = 0;
  for (const auto& row : mkp.allowed) allowed += static_cast<int>(std::count(row.begin(), row.end(), true));
  // binomial(20000, 0.3): mean 6000, standard deviation about 65
  EXPECT_NEAR(6000, allowed, 300);
}

TEST(InstanceGenerator, SameSeedSameInstanceOtherSeedOther) {
  const GeneratorOptions g{.instance_class = InstanceClass::WeaklyCorrelated, .n = 500, .seed = 11};
  const KnapsackInstance a = generate_knapsack(g);
  const KnapsackInstance b = generate_knapsack(g);
  EXPECT_EQ(a.profits, b.profits);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_EQ(a.capacity, b.capacity);
  GeneratorOptions h = g;
  h.seed = 12;
  EXPECT_NE(a.weights, generate_knapsack(h).weights);
}

TEST(InstanceGenerator, AssignmentCosts) {
  const AssignmentInstance a = generate_assignment({.n = 100, .m = 200, .range = 1000, .seed = 2});
  ASSERT_EQ(100 * 200, static_cast<int>(a.cost.size()));
  for (double c : a.cost) {
    ASSERT_GE(c, 0.0);
    ASSERT_LT(c, 1000.0);
    ASSERT_EQ(std::floor(c), c);
  }
  const AssignmentInstance r = generate_assignment({.n = 50, .m = 50, .real_costs = true, .seed = 2});
  for (double c : r.cost) {
    ASSERT_GE(c, 0.0);
    ASSERT_LT(c, 1.0);
  }
}

TEST(InstanceGenerator, NamesAndBadOptions) {
  for (InstanceClass c : {InstanceClass::Uncorrelated, InstanceClass::WeaklyCorrelated, InstanceClass::StronglyCorrelated,
                          InstanceClass::InverseStronglyCorrelated, InstanceClass::SubsetSum,
                          InstanceClass::AlmostStronglyCorrelated}) {
    EXPECT_EQ(c, parse_instance_class(to_string(c)));
  }
  EXPECT_EQ(CapacityKind::Dissimilar, parse_capacity_kind("dis"));
  EXPECT_FALSE(parse_instance_class("strong").has_value());
  EXPECT_EQ("unc|wcor|scor|iscor|ss|ascor", instance_class_names());
  EXPECT_THROW(generate_knapsack({.n = 0}), Error);
  EXPECT_THROW(generate_knapsack({.m = 2}), Error);
  EXPECT_THROW(generate_knapsack({.range = 9}), Error);
  EXPECT_THROW(generate_mkp({.allow_probability = 1.5}), Error);
  // one item cannot fit half its own weight: every draw fails
  EXPECT_THROW(generate_knapsack({.n = 1}), Error);
}

TEST(GenerateInstanceText, WritesEachProblemAndRefusesWhatWouldNotReadBack) {
  InstanceFileSpec spec;
  spec.options.n = 5;
  EXPECT_FALSE(generate_instance_text(spec).empty());
  spec.problem = "lap";
  spec.options.m = 3;
  spec.costs = "real";
  EXPECT_FALSE(generate_instance_text(spec).empty());
  spec.costs = "float";
  EXPECT_THROW(generate_instance_text(spec), Error);
  spec.costs = "int";
  spec.problem = "kp";
  spec.options.m = 1;
  spec.options.allow_probability = 0.5;
  EXPECT_THROW(generate_instance_text(spec), Error);  // restrictions need an mkp
  spec.options.allow_probability = 1.0;
  spec.instance_class = "nope";
  EXPECT_THROW(generate_instance_text(spec), Error);
  spec.instance_class = "unc";
  spec.problem = "gap";
  EXPECT_THROW(generate_instance_text(spec), Error);
}

}  // namespace
}  // namespace dta::solvers
