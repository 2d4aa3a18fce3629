#include "solvers/gap.h"

#include <gtest/gtest.h>

#include "model/error.h"
#include "model/random.h"

namespace dta::solvers {
namespace {

// a random instance with knapsack-dependent weights and some forbidden pairs
GapInstance random_gap(Rng& rng, int n, int m, bool uniform) {
  GapInstance g;
  for (int i = 0; i < n; ++i) g.profits.push_back(static_cast<std::int64_t>(rng.uniform_int(6)));
  for (int j = 0; j < m; ++j) g.capacities.push_back(static_cast<std::int64_t>(rng.uniform_int(30)));
  for (int i = 0; i < n; ++i) {
    const auto base = static_cast<std::int64_t>(rng.uniform_int(15));
    for (int j = 0; j < m; ++j) g.weights.push_back(uniform ? base : static_cast<std::int64_t>(rng.uniform_int(15)));
  }
  if (rng.uniform01() < 0.5) {
    for (int k = 0; k < n * m; ++k) g.allowed.push_back(rng.uniform01() < 0.7);
  }
  return g;
}

TEST(Gap, SmallExampleOfTheHeader) {
  GapInstance g;
  g.profits = {1, 1};
  g.capacities = {5, 5};
  g.weights = {4, 6, 6, 4};
  const GapResult r = solve_gap(g);
  EXPECT_EQ(r.status, SolveStatus::Optimal);
  EXPECT_EQ(1 + 1, r.value);
  EXPECT_EQ((std::vector<int>{0, 1}), r.assignment);
  EXPECT_FALSE(r.solved_as_mkp);
}

TEST(Gap, UniformWeightsGoToTheMkpSolver) {
  GapInstance g;
  g.profits = {6, 5, 4};
  g.capacities = {5, 2};
  g.weights = {4, 4, 3, 3, 2, 2};
  const GapResult r = solve_gap(g);
  EXPECT_TRUE(r.solved_as_mkp);
  EXPECT_EQ(6 + 4, r.value);
  EXPECT_TRUE(gap_is_feasible(g, r.assignment));
}

// the branch and bound against enumeration, with and without the MKP hand-off
TEST(Gap, MatchesEnumerationOnRandomInstances) {
  Rng rng(17);
  for (int rep = 0; rep < 1500; ++rep) {
    const int n = 1 + static_cast<int>(rng.uniform_int(7));
    const int m = 1 + static_cast<int>(rng.uniform_int(3));
    const bool uniform = rep % 3 == 0;
    const GapInstance g = random_gap(rng, n, m, uniform);
    const GapResult brute = solve_gap_enumerate(g);
    GapOptions plain;
    plain.use_mkp = false;
    const GapResult bb = solve_gap(g, plain);
    const GapResult via = solve_gap(g);
    ASSERT_EQ(brute.value, bb.value) << "rep " << rep;
    ASSERT_EQ(brute.value, via.value) << "rep " << rep;
    ASSERT_EQ(SolveStatus::Optimal, bb.status);
    ASSERT_TRUE(gap_is_feasible(g, bb.assignment));
    ASSERT_TRUE(gap_is_feasible(g, via.assignment));
  }
}

TEST(Gap, NodeLimitGivesAValidBound) {
  Rng rng(5);
  for (int rep = 0; rep < 200; ++rep) {
    const GapInstance g = random_gap(rng, 7, 3, false);
    GapOptions o;
    o.node_limit = 3;
    o.use_mkp = false;
    const GapResult r = solve_gap(g, o);
    const GapResult brute = solve_gap_enumerate(g);
    ASSERT_LE(r.value, brute.value);
    ASSERT_GE(r.upper_bound, brute.value);
    ASSERT_TRUE(gap_is_feasible(g, r.assignment));
  }
}

// the lagrangian bound charges each knapsack its own weights; the surrogate pools capacities.
// Knapsack 0 (capacity 10) takes one of three unit-profit items (weight 10 each), knapsack 1
// (capacity 1) one (weight 1 each): the optimum is 1 + 1.
TEST(Gap, LagrangianBoundIsTighterThanTheSurrogateWhenCapacitiesPool) {
  GapInstance g;
  g.profits = {1, 1, 1};
  g.capacities = {10, 1};
  g.weights = {10, 1,  //
               10, 1,  //
               10, 1};
  // surrogate: one knapsack of capacity 10 + 1, every item weighing its least weight 1
  EXPECT_EQ(1 + 1 + 1, gap_surrogate_bound(g));
  // lagrangian at lambda = 0: knapsack 0's LP takes one item whole, knapsack 1's one
  EXPECT_EQ(1 + 1, gap_lagrangian_bound(g, 0));
  EXPECT_EQ(1 + 1, gap_lagrangian_bound(g));
  const GapResult r = solve_gap(g);
  EXPECT_EQ(SolveStatus::Optimal, r.status);
  EXPECT_EQ(1 + 1, r.value);
  EXPECT_EQ(1 + 1, r.root_bound);
}

// the lagrangian at lambda = 0 counts an item in every knapsack; the subgradient moves the
// multipliers towards the LP bound. Two knapsacks of capacity 4, one item of profit 3 and
// weight 4 in both: L(0) = 3 + 3, the optimum 3.
TEST(Gap, SubgradientTightensTheLagrangianBound) {
  GapInstance g;
  g.profits = {3};
  g.capacities = {4, 4};
  g.weights = {4, 4};
  g.allowed = {true, true};
  EXPECT_EQ(3 + 3, gap_lagrangian_bound(g, 0));
  EXPECT_EQ(3, gap_lagrangian_bound(g, 300));
}

// the 0-1 knapsacks of the lagrangian close what the LP knapsacks leave: two knapsacks of
// capacity 5, three unit-profit items of weight 3 each everywhere. The LP relaxation lets each
// knapsack take 5/3 items (bound floor(3) = 3 at best); the 0-1 knapsacks take one item each,
// the optimum 1 + 1, and the search closes at the root.
TEST(Gap, IntegerKnapsacksCloseTheRoot) {
  GapInstance g;
  g.profits = {1, 1, 1};
  g.capacities = {5, 5};
  g.weights = {3, 3,  //
               3, 3,  //
               3, 3};
  GapOptions o;
  o.use_mkp = false;
  o.integer_iterations = 0;
  const GapResult lp = solve_gap(g, o);
  EXPECT_EQ(3, lp.root_bound);
  EXPECT_EQ(1 + 1, lp.value);
  o.integer_iterations = 30;
  const GapResult r = solve_gap(g, o);
  EXPECT_EQ(1 + 1, r.root_bound);
  EXPECT_EQ(1 + 1, r.value);
  EXPECT_EQ(0, r.nodes);
  EXPECT_EQ(SolveStatus::Optimal, r.status);
}

// every bound is at least the optimum, on instances small enough to enumerate
TEST(Gap, RootBoundsAreAtLeastTheOptimum) {
  Rng rng(23);
  for (int rep = 0; rep < 1000; ++rep) {
    const int n = 1 + static_cast<int>(rng.uniform_int(7));
    const int m = 1 + static_cast<int>(rng.uniform_int(3));
    const GapInstance g = random_gap(rng, n, m, rep % 4 == 0);
    const std::int64_t opt = solve_gap_enumerate(g).value;
    ASSERT_GE(gap_surrogate_bound(g), opt) << "rep " << rep;
    ASSERT_GE(gap_lagrangian_bound(g, 0), opt) << "rep " << rep;
    ASSERT_GE(gap_lagrangian_bound(g, 1 + rep % 50), opt) << "rep " << rep;
    ASSERT_GE(gap_lagrangian_bound(g), opt) << "rep " << rep;
  }
}

// the search with the surrogate bound only, and with the LP lagrangian only, against enumeration
TEST(Gap, SurrogateOnlySearchMatchesEnumeration) {
  Rng rng(29);
  for (int rep = 0; rep < 800; ++rep) {
    const int n = 1 + static_cast<int>(rng.uniform_int(7));
    const int m = 1 + static_cast<int>(rng.uniform_int(3));
    const GapInstance g = random_gap(rng, n, m, false);
    GapOptions o;
    o.use_mkp = false;
    o.lagrangian_iterations = 0;
    const GapResult r = solve_gap(g, o);
    ASSERT_EQ(solve_gap_enumerate(g).value, r.value) << "rep " << rep;
    // the lagrangian with LP knapsacks only
    o.lagrangian_iterations = 300;
    o.integer_iterations = 0;
    ASSERT_EQ(solve_gap_enumerate(g).value, solve_gap(g, o).value) << "rep " << rep;
    ASSERT_EQ(SolveStatus::Optimal, r.status);
    ASSERT_TRUE(gap_is_feasible(g, r.assignment));
  }
}

// a limit is reported honestly: Feasible exactly when the search stopped early, a feasible
// solution no better than the optimum, and a bound between the optimum and the root bound
TEST(Gap, LimitStatusIsHonest) {
  Rng rng(31);
  int stopped = 0, finished = 0;
  for (int rep = 0; rep < 600; ++rep) {
    const GapInstance g = random_gap(rng, 5 + static_cast<int>(rng.uniform_int(4)), 2 + static_cast<int>(rng.uniform_int(2)),
                                     false);
    const std::int64_t opt = solve_gap_enumerate(g).value;
    GapOptions o;
    o.use_mkp = false;
    o.node_limit = 1 + static_cast<std::int64_t>(rng.uniform_int(12));
    o.lagrangian_iterations = rep % 2 == 0 ? 0 : 300;
    o.integer_iterations = rep % 3 == 0 ? 0 : 30;
    const GapResult r = solve_gap(g, o);
    ASSERT_TRUE(gap_is_feasible(g, r.assignment)) << "rep " << rep;
    ASSERT_LE(r.value, opt) << "rep " << rep;
    ASSERT_GE(r.upper_bound, opt) << "rep " << rep;
    ASSERT_LE(r.upper_bound, std::max(r.root_bound, r.value)) << "rep " << rep;
    ASSERT_LE(r.nodes, o.node_limit) << "rep " << rep;
    if (r.status == SolveStatus::Optimal) {
      ASSERT_EQ(opt, r.value) << "rep " << rep;
      ASSERT_EQ(opt, r.upper_bound) << "rep " << rep;
      ++finished;
    } else {
      ASSERT_EQ(SolveStatus::Feasible, r.status);
      ASSERT_EQ(o.node_limit, r.nodes) << "rep " << rep;
      ++stopped;
    }
  }
  // both outcomes were exercised
  EXPECT_GT(stopped, 50);
  EXPECT_GT(finished, 50);
}

// uniform weights with the MKP solver stopped at once: the search goes on from its solution
// and bound and still finds the optimum; with both limits tiny the bound stays valid
TEST(Gap, StoppedMkpHandOffContinuesInTheSearch) {
  Rng rng(37);
  for (int rep = 0; rep < 500; ++rep) {
    const GapInstance g = random_gap(rng, 3 + static_cast<int>(rng.uniform_int(5)), 1 + static_cast<int>(rng.uniform_int(3)),
                                     true);
    const std::int64_t opt = solve_gap_enumerate(g).value;
    GapOptions o;
    o.mkp.node_limit = 1;
    const GapResult r = solve_gap(g, o);
    ASSERT_EQ(opt, r.value) << "rep " << rep;
    ASSERT_EQ(SolveStatus::Optimal, r.status);
    ASSERT_TRUE(r.solved_as_mkp);
    o.node_limit = 1;
    const GapResult q = solve_gap(g, o);
    ASSERT_LE(q.value, opt) << "rep " << rep;
    ASSERT_GE(q.upper_bound, opt) << "rep " << rep;
    ASSERT_TRUE(gap_is_feasible(g, q.assignment));
  }
}

// a start assignment: the result is never worse than it, even when a limit stops the search
TEST(Gap, StartAssignmentIsNeverLost) {
  Rng rng(41);
  for (int rep = 0; rep < 400; ++rep) {
    const GapInstance g = random_gap(rng, 7, 3, false);
    const GapResult brute = solve_gap_enumerate(g);
    GapOptions o;
    o.use_mkp = false;
    o.node_limit = 1;
    o.lagrangian_iterations = 0;
    const GapResult r = solve_gap(g, o, brute.assignment);
    ASSERT_EQ(brute.value, r.value) << "rep " << rep;
    ASSERT_TRUE(gap_is_feasible(g, r.assignment));
  }
  GapInstance g;
  g.profits = {1};
  g.capacities = {1};
  g.weights = {2};
  EXPECT_THROW(solve_gap(g, {}, {0}), Error);
  EXPECT_THROW(solve_gap(g, {}, {0, -1}), Error);
}

TEST(Gap, MalformedInstancesAreErrors) {
  GapInstance g;
  g.profits = {1};
  g.capacities = {1, 2};
  g.weights = {1};
  EXPECT_THROW(solve_gap(g), Error);
  g.weights = {1, -1};
  EXPECT_THROW(solve_gap(g), Error);
  GapOptions o;
  o.node_limit = -1;
  EXPECT_THROW(o.validate(), Error);
  o = {};
  o.lagrangian_iterations = -1;
  EXPECT_THROW(o.validate(), Error);
  o = {};
  o.integer_iterations = -1;
  EXPECT_THROW(o.validate(), Error);
  o = {};
  o.mkp.node_limit = -1;
  EXPECT_THROW(o.validate(), Error);
}

}  // namespace
}  // namespace dta::solvers
