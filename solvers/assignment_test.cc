#include "solvers/assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "model/error.h"
#include "model/random.h"

namespace dta::solvers {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// an instance with costs from rng: integers in [0, range) (many ties when range is small) or
// reals in [0, 1); each pair forbidden with probability p_forbid
AssignmentInstance random_instance(Rng& rng, int rows, int cols, bool integer, std::uint64_t range, double p_forbid,
                                   bool maximize) {
  AssignmentInstance a;
  a.rows = rows;
  a.cols = cols;
  a.maximize = maximize;
  const std::size_t cells = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  a.cost.resize(cells);
  for (double& c : a.cost) c = integer ? static_cast<double>(rng.uniform_int(range)) : rng.uniform01();
  if (p_forbid > 0.0) {
    a.forbidden.resize(cells);
    for (std::size_t k = 0; k < cells; ++k) a.forbidden[k] = rng.bernoulli(p_forbid);
  }
  return a;
}

// a dense instance from its rows and columns and row-major costs
AssignmentInstance dense(int rows, int cols, std::vector<double> cost, bool maximize = false) {
  AssignmentInstance a;
  a.rows = rows;
  a.cols = cols;
  a.cost = std::move(cost);
  a.maximize = maximize;
  return a;
}

// brute force: every injective map from the smaller side into the larger; the best total, or
// nothing when no complete assignment avoids the forbidden pairs
std::optional<double> brute_force(const AssignmentInstance& a) {
  const bool transpose = a.rows > a.cols;
  const int n = transpose ? a.cols : a.rows;
  const int m = transpose ? a.rows : a.cols;
  auto cost = [&](int i, int j) { return transpose ? a.at(j, i) : a.at(i, j); };
  auto forbidden = [&](int i, int j) { return transpose ? a.is_forbidden(j, i) : a.is_forbidden(i, j); };
  std::optional<double> best;
  std::vector<bool> used(static_cast<std::size_t>(m), false);
  auto rec = [&](auto&& self, int i, double total) -> void {
    if (i == n) {
      if (!best || (a.maximize ? total > *best : total < *best)) best = total;
      return;
    }
    for (int j = 0; j < m; ++j) {
      if (used[static_cast<std::size_t>(j)] || forbidden(i, j)) continue;
      used[static_cast<std::size_t>(j)] = true;
      self(self, i + 1, total + cost(i, j));
      used[static_cast<std::size_t>(j)] = false;
    }
  };
  rec(rec, 0, 0.0);
  return best;
}

// an independent second method: successive shortest paths on the min-cost flow network
// source -> rows -> columns -> sink (unit capacities), shortest paths by Bellman-Ford with a
// queue on the residual graph (negative costs allowed); nothing when the flow cannot reach
// min(rows, cols)
std::optional<double> min_cost_flow(const AssignmentInstance& a) {
  struct Arc {
    int to;
    int cap;
    double cost;
  };
  const int source = a.rows + a.cols;
  const int sink = source + 1;
  const int nodes = sink + 1;
  std::vector<Arc> arcs;
  std::vector<std::vector<int>> out(static_cast<std::size_t>(nodes));
  auto add = [&](int from, int to, double cost) {
    out[static_cast<std::size_t>(from)].push_back(static_cast<int>(arcs.size()));
    arcs.push_back({to, 1, cost});
    out[static_cast<std::size_t>(to)].push_back(static_cast<int>(arcs.size()));
    arcs.push_back({from, 0, -cost});
  };
  const double sign = a.maximize ? -1.0 : 1.0;
  for (int r = 0; r < a.rows; ++r) add(source, r, 0.0);
  for (int k = 0; k < a.cols; ++k) add(a.rows + k, sink, 0.0);
  for (int r = 0; r < a.rows; ++r) {
    for (int k = 0; k < a.cols; ++k) {
      if (!a.is_forbidden(r, k)) add(r, a.rows + k, sign * a.at(r, k));
    }
  }
  double total = 0.0;
  const int need = std::min(a.rows, a.cols);
  for (int unit = 0; unit < need; ++unit) {
    std::vector<double> dist(static_cast<std::size_t>(nodes), kInf);
    std::vector<int> via(static_cast<std::size_t>(nodes), -1);
    std::vector<bool> queued(static_cast<std::size_t>(nodes), false);
    std::deque<int> queue{source};
    dist[static_cast<std::size_t>(source)] = 0.0;
    while (!queue.empty()) {
      const int node = queue.front();
      queue.pop_front();
      queued[static_cast<std::size_t>(node)] = false;
      for (int e : out[static_cast<std::size_t>(node)]) {
        const Arc& arc = arcs[static_cast<std::size_t>(e)];
        const double nd = dist[static_cast<std::size_t>(node)] + arc.cost;
        if (arc.cap > 0 && nd < dist[static_cast<std::size_t>(arc.to)] - 1e-12) {
          dist[static_cast<std::size_t>(arc.to)] = nd;
          via[static_cast<std::size_t>(arc.to)] = e;
          if (!queued[static_cast<std::size_t>(arc.to)]) {
            queued[static_cast<std::size_t>(arc.to)] = true;
            queue.push_back(arc.to);
          }
        }
      }
    }
    if (dist[static_cast<std::size_t>(sink)] == kInf) return std::nullopt;
    for (int node = sink; node != source;) {
      const int e = via[static_cast<std::size_t>(node)];
      arcs[static_cast<std::size_t>(e)].cap -= 1;
      arcs[static_cast<std::size_t>(e ^ 1)].cap += 1;
      node = arcs[static_cast<std::size_t>(e ^ 1)].to;
    }
    total += dist[static_cast<std::size_t>(sink)];
  }
  return sign * total;
}

// everything a returned optimal solution must satisfy: a complete assignment of the smaller
// side over allowed pairs, consistent maps, the stated total, and dual feasibility with
// complementary slackness (the duals summing to the total)
void expect_valid_solution(const AssignmentInstance& a, const AssignmentResult& r, double tol) {
  ASSERT_EQ(SolveStatus::Optimal, r.status);
  ASSERT_EQ(static_cast<std::size_t>(a.rows), r.row_to_col.size());
  ASSERT_EQ(static_cast<std::size_t>(a.cols), r.col_to_row.size());
  ASSERT_EQ(static_cast<std::size_t>(a.rows), r.row_duals.size());
  ASSERT_EQ(static_cast<std::size_t>(a.cols), r.col_duals.size());
  int assigned = 0;
  double total = 0.0;
  for (int i = 0; i < a.rows; ++i) {
    const int j = r.row_to_col[static_cast<std::size_t>(i)];
    if (j < 0) continue;
    ASSERT_LT(j, a.cols);
    ASSERT_EQ(i, r.col_to_row[static_cast<std::size_t>(j)]);
    ASSERT_FALSE(a.is_forbidden(i, j));
    ++assigned;
    total += a.at(i, j);
  }
  for (int j = 0; j < a.cols; ++j) {
    const int i = r.col_to_row[static_cast<std::size_t>(j)];
    if (i >= 0) {
      ASSERT_EQ(j, r.row_to_col[static_cast<std::size_t>(i)]);
    }
  }
  ASSERT_EQ(std::min(a.rows, a.cols), assigned);
  EXPECT_NEAR(total, r.total_cost, tol);

  // reduced costs in the minimisation sense: s * (c_ij - u_i - v_j) >= 0, = 0 when assigned
  const double s = a.maximize ? -1.0 : 1.0;
  double dual_sum = 0.0;
  for (int i = 0; i < a.rows; ++i) {
    const double u = r.row_duals[static_cast<std::size_t>(i)];
    dual_sum += u;
    if (a.rows > a.cols) {
      if (r.row_to_col[static_cast<std::size_t>(i)] < 0) {
        EXPECT_NEAR(0.0, u, tol);
      } else {
        EXPECT_LE(s * u, tol);
      }
    }
    for (int j = 0; j < a.cols; ++j) {
      if (a.is_forbidden(i, j)) continue;
      const double reduced = s * (a.at(i, j) - u - r.col_duals[static_cast<std::size_t>(j)]);
      EXPECT_GE(reduced, -tol) << "row " << i << " col " << j;
      if (r.row_to_col[static_cast<std::size_t>(i)] == j) {
        EXPECT_NEAR(0.0, reduced, tol) << "row " << i << " col " << j;
      }
    }
  }
  for (int j = 0; j < a.cols; ++j) {
    const double v = r.col_duals[static_cast<std::size_t>(j)];
    dual_sum += v;
    if (a.cols > a.rows) {
      if (r.col_to_row[static_cast<std::size_t>(j)] < 0) {
        EXPECT_NEAR(0.0, v, tol);
      } else {
        EXPECT_LE(s * v, tol);
      }
    }
  }
  EXPECT_NEAR(r.total_cost, dual_sum, tol * (1 + a.rows + a.cols));
}

TEST(Assignment, SmallExampleByHand) {
  // rows 0, 1 over columns 0..2: 0 -> 1 (cost 1) and 1 -> 0 (cost 2) beat every other pairing
  // (0->0,1->1: 4+0; 0->2,1->1: 3+0; 0->1,1->2: 1+5; 0->0,1->2: 4+5; 0->2,1->0: 3+2)
  const AssignmentInstance a = dense(2, 3, {4, 1, 3, 2, 0, 5});
  const AssignmentResult r = solve_assignment(a);
  ASSERT_EQ(SolveStatus::Optimal, r.status);
  EXPECT_EQ((std::vector<int>{1, 0}), r.row_to_col);
  EXPECT_EQ((std::vector<int>{1, 0, -1}), r.col_to_row);
  EXPECT_DOUBLE_EQ(1 + 2, r.total_cost);
  expect_valid_solution(a, r, 1e-12);
}

TEST(Assignment, MaximizeTallMatrix) {
  // the transpose of the example above, maximised: columns 0, 1 over rows 0..2; the best is
  // 2 -> 1 (cost 5) with 0 -> 0 (cost 4), against 3 + 2 or 1 + 5 and the rest
  const AssignmentInstance a = dense(3, 2, {4, 2, 1, 0, 3, 5}, true);
  const AssignmentResult r = solve_assignment(a);
  ASSERT_EQ(SolveStatus::Optimal, r.status);
  EXPECT_EQ((std::vector<int>{0, -1, 1}), r.row_to_col);
  EXPECT_DOUBLE_EQ(4 + 5, r.total_cost);
  expect_valid_solution(a, r, 1e-12);
}

TEST(Assignment, ForbiddenPairsCanForceInfeasibility) {
  // rows 0 and 1 may both use only column 0
  AssignmentInstance a = dense(2, 2, {1, 1, 1, 1});
  a.forbidden = {false, true, false, true};
  EXPECT_EQ(SolveStatus::Infeasible, solve_assignment(a).status);
  // allowing row 1 into column 1 makes it feasible with cost 1 + 1
  a.forbidden[3] = false;
  const AssignmentResult r = solve_assignment(a);
  ASSERT_EQ(SolveStatus::Optimal, r.status);
  EXPECT_DOUBLE_EQ(1 + 1, r.total_cost);
}

TEST(Assignment, EmptySidesAreTriviallyOptimal) {
  const AssignmentInstance a = dense(3, 0, {});
  const AssignmentResult r = solve_assignment(a);
  EXPECT_EQ(SolveStatus::Optimal, r.status);
  EXPECT_EQ((std::vector<int>{-1, -1, -1}), r.row_to_col);
  EXPECT_DOUBLE_EQ(0.0, r.total_cost);
}

TEST(Assignment, RejectsMalformedInstances) {
  const AssignmentInstance wrong_size = dense(2, 2, {1, 2, 3});
  EXPECT_THROW(solve_assignment(wrong_size), Error);
  AssignmentInstance wrong_mask = dense(1, 2, {1, 2});
  wrong_mask.forbidden = {true};
  EXPECT_THROW(solve_assignment(wrong_mask), Error);
  AssignmentInstance not_finite = dense(1, 2, {1, std::nan("")});
  EXPECT_THROW(solve_assignment(not_finite), Error);
  // a non-finite cost is fine where the pair is forbidden
  not_finite.forbidden = {false, true};
  EXPECT_EQ(SolveStatus::Optimal, solve_assignment(not_finite).status);
  AssignmentOptions bad;
  bad.row_reduction_passes = -1;
  EXPECT_THROW(bad.validate(), Error);
}

// every variant of the method must reach the same optimum
std::vector<AssignmentOptions> all_variants() {
  std::vector<AssignmentOptions> variants;
  for (bool reduce : {true, false}) {
    for (int passes : {0, 1, 2}) {
      AssignmentOptions o;
      o.column_reduction = reduce;
      o.row_reduction_passes = passes;
      variants.push_back(o);
    }
  }
  return variants;
}

TEST(Assignment, MatchesBruteForceOnThousandsOfSmallMatrices) {
  Rng rng(20261212);
  int feasible = 0;
  int infeasible = 0;
  const std::vector<AssignmentOptions> variants = all_variants();
  for (int trial = 0; trial < 20000; ++trial) {
    const int rows = 1 + static_cast<int>(rng.uniform_int(6));
    const int cols = 1 + static_cast<int>(rng.uniform_int(6));
    const bool integer = rng.bernoulli(0.6);
    const std::uint64_t range = rng.bernoulli(0.5) ? 3 : 100;  // 3: ties everywhere
    const double p_forbid = std::array<double, 4>{0.0, 0.1, 0.3, 0.6}[rng.uniform_int(4)];
    const AssignmentInstance a = random_instance(rng, rows, cols, integer, range, p_forbid, rng.bernoulli(0.5));
    const std::optional<double> best = brute_force(a);
    const AssignmentOptions& options = variants[static_cast<std::size_t>(trial) % variants.size()];
    const AssignmentResult r = solve_assignment(a, options);
    SCOPED_TRACE(testing::Message() << "trial " << trial << " " << rows << "x" << cols);
    if (!best) {
      ++infeasible;
      EXPECT_EQ(SolveStatus::Infeasible, r.status);
      continue;
    }
    ++feasible;
    expect_valid_solution(a, r, 1e-9);
    EXPECT_NEAR(*best, r.total_cost, 1e-9);
  }
  // the sample really covers both outcomes
  EXPECT_GT(feasible, 10000);
  EXPECT_GT(infeasible, 1000);
}

TEST(Assignment, MatchesMinCostFlowOnLargerMatrices) {
  Rng rng(7);
  const std::vector<AssignmentOptions> variants = all_variants();
  const int shapes[][2] = {{30, 30}, {20, 45}, {45, 20}, {40, 40}, {1, 50}, {50, 1}};
  int trial = 0;
  for (const auto& shape : shapes) {
    for (int k = 0; k < 16; ++k, ++trial) {
      const bool integer = k % 2 == 0;
      const std::uint64_t range = k % 4 == 0 ? 5 : 1000;
      const double p_forbid = std::array<double, 4>{0.0, 0.2, 0.5, 0.9}[static_cast<std::size_t>(k / 4)];
      const AssignmentInstance a = random_instance(rng, shape[0], shape[1], integer, range, p_forbid, k % 3 == 0);
      const std::optional<double> best = min_cost_flow(a);
      const AssignmentResult r = solve_assignment(a, variants[static_cast<std::size_t>(trial) % variants.size()]);
      SCOPED_TRACE(testing::Message() << "trial " << trial << " " << shape[0] << "x" << shape[1]);
      if (!best) {
        EXPECT_EQ(SolveStatus::Infeasible, r.status);
        continue;
      }
      expect_valid_solution(a, r, 1e-9);
      EXPECT_NEAR(*best, r.total_cost, 1e-9);
    }
  }
}

TEST(Assignment, DualsHoldOnAMediumDenseMatrix) {
  // the fast paths (no copy of the matrix, column reduction) on something bigger
  Rng rng(11);
  for (const bool integer : {true, false}) {
    const AssignmentInstance a = random_instance(rng, 300, 300, integer, 1000, 0.0, false);
    expect_valid_solution(a, solve_assignment(a), 1e-7);
    const AssignmentInstance wide = random_instance(rng, 100, 400, integer, 1000, 0.0, false);
    expect_valid_solution(wide, solve_assignment(wide), 1e-7);
  }
}


// u + v <= c in exact arithmetic (not up to rounding). TwoSum splits u + v into the nearest
// double s and its exact error e; s + e <= c is then decided without rounding: when s and c are
// within a factor of 2, c - s is exact (Sterbenz) and compared with e; otherwise they are far
// enough apart that the order of s and c decides, since |e| is at most half an ulp of s.
bool exactly_at_most(double u, double v, double c) {
  const double s = u + v;
  const double v_part = s - u;
  const double e = (u - (s - v_part)) + (v - v_part);
  if (s == c) return e <= 0.0;
  const bool close = (s > 0) == (c > 0) && std::fabs(s) <= 2 * std::fabs(c) && std::fabs(c) <= 2 * std::fabs(s);
  if (close) return e <= c - s;
  return s < c;
}

// the certificate in the instance's sense: s * (u_i + v_j) <= s * c_ij on every allowed pair in
// exact arithmetic (s = -1 for maximisation), and the sign rule of the larger side
void expect_exact_certificate(const AssignmentInstance& a, const AssignmentResult& r) {
  const double s = a.maximize ? -1.0 : 1.0;
  for (int i = 0; i < a.rows; ++i) {
    for (int j = 0; j < a.cols; ++j) {
      if (a.is_forbidden(i, j)) continue;
      EXPECT_TRUE(exactly_at_most(s * r.row_duals[static_cast<std::size_t>(i)], s * r.col_duals[static_cast<std::size_t>(j)],
                                  s * a.at(i, j)))
          << "row " << i << " col " << j << ": " << r.row_duals[static_cast<std::size_t>(i)] << " + "
          << r.col_duals[static_cast<std::size_t>(j)] << " against " << a.at(i, j);
    }
  }
  if (a.rows > a.cols) {
    for (double u : r.row_duals) EXPECT_LE(s * u, 0.0);
  }
  if (a.cols > a.rows) {
    for (double v : r.col_duals) EXPECT_LE(s * v, 0.0);
  }
}

TEST(Assignment, BoundStaysValidWhenCostsSpanManyMagnitudes) {
  // two cheap pairs against two expensive ones: the optimum is 1 + 1 at every magnitude, and so
  // is the best dual (u = (1, 1), v = (0, 0)); a potential near the large cost cannot hold the
  // difference of 1, which is what the duals of the search alone would need
  for (const double big : {1e3, 1e16, 1e20, 1e30, 1e50, 1e84, 1e100}) {
    const AssignmentInstance a = dense(2, 2, {big, 1, 1, big});
    const AssignmentResult r = solve_assignment(a);
    SCOPED_TRACE(testing::Message() << "big " << big);
    ASSERT_EQ(SolveStatus::Optimal, r.status);
    EXPECT_EQ((std::vector<int>{1, 0}), r.row_to_col);
    EXPECT_DOUBLE_EQ(1 + 1, r.total_cost);
    EXPECT_LE(r.dual_bound, 1 + 1);
    EXPECT_DOUBLE_EQ(1 + 1, r.dual_bound);
    expect_exact_certificate(a, r);
    // maximised, the large pairs win: 2 * big, and the bound is an upper bound
    AssignmentInstance b = a;
    b.maximize = true;
    const AssignmentResult rb = solve_assignment(b);
    ASSERT_EQ(SolveStatus::Optimal, rb.status);
    EXPECT_EQ((std::vector<int>{0, 1}), rb.row_to_col);
    EXPECT_GE(rb.dual_bound, rb.total_cost);
    expect_exact_certificate(b, rb);
  }
}

TEST(Assignment, CertificateHoldsExactlyOnWidelyScaledRandomMatrices) {
  // costs +-10^x with x uniform in [-5, 100]: sums lose the small terms entirely, so only a
  // certificate that holds in exact arithmetic can be checked here; where the status is
  // Optimal the value must also be the brute-force optimum (to the rounding of a sum of <= 6)
  Rng rng(20261218);
  int optimal = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int rows = 1 + static_cast<int>(rng.uniform_int(5));
    const int cols = 1 + static_cast<int>(rng.uniform_int(5));
    AssignmentInstance a = random_instance(rng, rows, cols, false, 0, trial % 3 == 0 ? 0.3 : 0.0, rng.bernoulli(0.5));
    for (double& c : a.cost) c = (rng.bernoulli(0.3) ? -1.0 : 1.0) * std::pow(10.0, -5.0 + 105.0 * rng.uniform01());
    const std::optional<double> best = brute_force(a);
    const AssignmentResult r = solve_assignment(a, all_variants()[static_cast<std::size_t>(trial) % 6]);
    SCOPED_TRACE(testing::Message() << "trial " << trial << " " << rows << "x" << cols);
    if (!best) {
      EXPECT_EQ(SolveStatus::Infeasible, r.status);
      continue;
    }
    ASSERT_NE(SolveStatus::Infeasible, r.status);
    expect_exact_certificate(a, r);
    double magnitude = 0.0;
    for (int i = 0; i < rows; ++i) {
      const int j = r.row_to_col[static_cast<std::size_t>(i)];
      if (j >= 0) magnitude += std::fabs(a.at(i, j));
    }
    if (r.status == SolveStatus::Optimal) {
      ++optimal;
      EXPECT_NEAR(*best, r.total_cost, 1e-9 * std::max(1.0, magnitude));
    }
  }
  // the certificate is tight almost always, not merely valid
  EXPECT_GT(optimal, 3000);
}

}  // namespace
}  // namespace dta::solvers
