#include "solvers/route_cg.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "model/error.h"
#include "model/random.h"

namespace dta::solvers {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// The plan's routes checked from the instance alone (not through route_is_feasible): allowed
// nodes, none twice, ranks, each completion recomputed by the formulas of
// docs/model.md#route-model, the deadline and the energy; returns the profit, or -1 with a
// message in `why`.
std::int64_t check_plan(const RouteInstance& ri, const RouteCgResult& r, std::string& why) {
  const int n = ri.nodes();
  if (r.routes.size() != ri.vehicles.size() || r.completion.size() != ri.vehicles.size()) {
    why = "one route per vehicle expected";
    return -1;
  }
  std::vector<int> served(at(n), 0);
  std::int64_t value = 0;
  for (std::size_t k = 0; k < ri.vehicles.size(); ++k) {
    const RouteVehicle& v = ri.vehicles[k];
    const std::vector<int>& route = r.routes[k];
    if (r.completion[k].size() != route.size()) {
      why = "vehicle " + std::to_string(k) + ": completions do not match the route";
      return -1;
    }
    long double energy = 0.0L;
    double energy_seq = 0.0;
    std::int64_t t = v.start;
    for (std::size_t s = 0; s < route.size(); ++s) {
      const int i = route[s];
      if (i < 0 || i >= n || served[at(i)]++ > 0) {
        why = "node " + std::to_string(i) + " served twice or unknown";
        return -1;
      }
      if (!v.allowed.empty() && !v.allowed[at(i)]) {
        why = "vehicle " + std::to_string(k) + " may not serve node " + std::to_string(i);
        return -1;
      }
      if (s > 0 && !ri.order.empty() && ri.order[at(route[s - 1])] >= ri.order[at(i)]) {
        why = "ranks out of order";
        return -1;
      }
      const std::int64_t leg =
          s == 0 ? v.first_time[at(i)] : v.time[at(route[s - 1]) * at(n) + at(i)];
      const double e = s == 0 ? v.first_energy[at(i)] : v.energy[at(route[s - 1]) * at(n) + at(i)];
      const std::int64_t rel = ri.release[at(i)];
      t = ri.wait_then_travel ? std::max(t, rel) + leg : std::max(t + leg, rel);
      energy += e;
      energy_seq += e;
      if (t != r.completion[k][s]) {
        why = "vehicle " + std::to_string(k) + ": completion " +
              std::to_string(r.completion[k][s]) + " of node " + std::to_string(i) +
              ", recomputed " + std::to_string(t);
        return -1;
      }
      if (t > v.deadline) {
        why = "vehicle " + std::to_string(k) + " completes after its deadline";
        return -1;
      }
      value += ri.profits[at(i)];
    }
    if (energy_seq > v.budget || static_cast<double>(energy) > v.budget * (1 + 1e-12)) {
      why = "vehicle " + std::to_string(k) + " spends more than its budget";
      return -1;
    }
  }
  return value;
}

// a random instance: metric (points in a square, time = ceil of the distance) or not (random
// times and energies), with the variants of route_dp.h
RouteInstance random_instance(Rng& rng, int n, int m, bool metric) {
  RouteInstance ri;
  std::vector<double> x, y;
  for (int i = 0; i < n; ++i) {
    ri.profits.push_back(1 + static_cast<std::int64_t>(rng.uniform_int(3)));
    ri.release.push_back(static_cast<std::int64_t>(rng.uniform_int(25)));
    x.push_back(rng.uniform(0.0, 10.0));
    y.push_back(rng.uniform(0.0, 10.0));
  }
  for (int k = 0; k < m; ++k) {
    RouteVehicle v;
    v.start = static_cast<std::int64_t>(rng.uniform_int(5));
    v.deadline = 10 + static_cast<std::int64_t>(rng.uniform_int(30));
    v.budget = static_cast<double>(5 + rng.uniform_int(25));
    const double sx = rng.uniform(0.0, 10.0), sy = rng.uniform(0.0, 10.0);
    for (int i = 0; i < n; ++i) {
      v.allowed.push_back(rng.uniform01() < 0.85);
      if (metric) {
        const double d = std::hypot(x[at(i)] - sx, y[at(i)] - sy);
        v.first_time.push_back(std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(d))));
        v.first_energy.push_back(d);
      } else {
        v.first_time.push_back(static_cast<std::int64_t>(rng.uniform_int(10)));
        v.first_energy.push_back(static_cast<double>(rng.uniform_int(10)));
      }
    }
    for (int h = 0; h < n; ++h) {
      for (int i = 0; i < n; ++i) {
        if (metric) {
          const double d = std::hypot(x[at(i)] - x[at(h)], y[at(i)] - y[at(h)]);
          v.time.push_back(std::max<std::int64_t>(1, static_cast<std::int64_t>(std::ceil(d))));
          v.energy.push_back(d);
        } else {
          v.time.push_back(static_cast<std::int64_t>(rng.uniform_int(10)));
          v.energy.push_back(rng.uniform(0.0, 10.0));
        }
      }
    }
    ri.vehicles.push_back(v);
  }
  return ri;
}

TEST(RouteCg, BoundsTheOptimumAndPlansWithinItOnRandomInstances) {
  Rng rng(17);
  int fractional = 0, proven = 0;
  for (int rep = 0; rep < 2400; ++rep) {
    const int n = 1 + static_cast<int>(rng.uniform_int(9));
    const int m = 1 + static_cast<int>(rng.uniform_int(3));
    RouteInstance ri = random_instance(rng, n, m, rep % 2 == 0);
    ri.wait_then_travel = rep % 5 == 3;
    if (rep % 7 == 5) {
      for (int i = 0; i < n; ++i) ri.order.push_back(static_cast<int>(rng.uniform_int(5)));
    }
    RouteCgOptions o;
    o.ng_size = 1 + rep % 4;  // small neighbourhoods: ng-routes revisit nodes
    const std::int64_t opt = solve_routes(ri).value;
    const RouteCgResult r = route_cg_bound(ri, o);
    ASSERT_GE(r.bound, opt) << "rep " << rep;
    std::string why;
    const std::int64_t checked = check_plan(ri, r, why);
    ASSERT_GE(checked, 0) << "rep " << rep << ": " << why;
    ASSERT_EQ(checked, r.plan_value) << "rep " << rep;
    ASSERT_LE(r.plan_value, opt) << "rep " << rep;
    ASSERT_EQ(r.status == RouteCgStatus::Proven, r.plan_value == r.bound) << "rep " << rep;
    ASSERT_NE(RouteCgStatus::Limit, r.status) << "rep " << rep;
    if (r.status == RouteCgStatus::Proven) ++proven;
    if (std::abs(r.lp_value - std::round(r.lp_value)) > 1e-6) ++fractional;
  }
  // the instances are not all trivial: some LPs are fractional, most bounds are closed
  EXPECT_GT(fractional, 0);
  EXPECT_GT(proven, 1200);
}

TEST(RouteCg, LimitsStillGiveValidBounds) {
  Rng rng(29);
  int limited = 0;
  for (int rep = 0; rep < 600; ++rep) {
    const int n = 3 + static_cast<int>(rng.uniform_int(7));
    const int m = 1 + static_cast<int>(rng.uniform_int(3));
    const RouteInstance ri = random_instance(rng, n, m, rep % 2 == 1);
    RouteCgOptions o;
    switch (rep % 3) {
      case 0:
        o.max_rounds = 0;
        break;  // the bound of lambda = 0
      case 1:
        o.label_limit = 1 + static_cast<std::int64_t>(rng.uniform_int(6));
        break;
      default:
        o.max_rounds = 1;
        o.label_limit = 20;
        break;
    }
    const std::int64_t opt = solve_routes(ri).value;
    const RouteCgResult r = route_cg_bound(ri, o);
    ASSERT_GE(r.bound, opt) << "rep " << rep;
    std::string why;
    ASSERT_EQ(r.plan_value, check_plan(ri, r, why)) << "rep " << rep << ": " << why;
    ASSERT_LE(r.plan_value, opt);
    if (r.status == RouteCgStatus::Limit) ++limited;
    if (o.max_rounds == 0) {
      EXPECT_EQ(0, r.rounds);
    }
  }
  EXPECT_GT(limited, 100);
}

// node i -> j legs of energy e[i][j] (time 1), first legs e0; every leg 1 cycle
RouteInstance matrix_instance(const std::vector<double>& e0,
                              const std::vector<std::vector<double>>& e, int vehicles,
                              double budget) {
  RouteInstance ri;
  const int n = static_cast<int>(e0.size());
  ri.profits.assign(at(n), 1);
  ri.release.assign(at(n), 0);
  for (int k = 0; k < vehicles; ++k) {
    RouteVehicle v;
    v.deadline = 100;
    v.budget = budget;
    v.first_energy = e0;
    v.first_time.assign(at(n), 1);
    for (int h = 0; h < n; ++h) {
      for (int i = 0; i < n; ++i) {
        v.energy.push_back(e[at(h)][at(i)]);
        v.time.push_back(1);
      }
    }
    ri.vehicles.push_back(v);
  }
  return ri;
}

TEST(RouteCg, FractionalMasterOnATriangle) {
  // nodes 0, 1, 2 pairwise 5 apart and 5 from the start; node 3 10 from the start and 100 from
  // the others; budget 10: routes are one pair of {0, 1, 2}, a single node, or node 3 alone.
  // Two vehicles complete 3 (a pair and one more). The master takes each pair at 1/2 and
  // node 3 at 1/2: 3 + 1/2 (each vehicle row 1.5 + 0.5 = 2 in all, each node of the triangle
  // covered once), and no LP over the routes does better: profit = 2 x_pairs + x_3 + x_singles
  // with x_pairs + x_3 + x_singles <= 2 and 2 x_pairs + x_singles <= 3. So the LP is 3.5 and
  // the integer bound its floor, 3, the optimum.
  const std::vector<std::vector<double>> e = {
      {0, 5, 5, 100}, {5, 0, 5, 100}, {5, 5, 0, 100}, {100, 100, 100, 0}};
  const RouteInstance ri = matrix_instance({5, 5, 5, 10}, e, 2, 10.0);
  const RouteCgResult r = route_cg_bound(ri, {});
  EXPECT_NEAR(3.5, r.lp_value, 1e-6);
  EXPECT_EQ(3, r.bound);
  EXPECT_EQ(3, r.plan_value);
  EXPECT_EQ(RouteCgStatus::Proven, r.status);
  EXPECT_EQ(3, solve_routes(ri).value);
  // one vehicle: the vehicle row caps the master at one route, 2 = the optimum
  const RouteCgResult one = route_cg_bound(matrix_instance({5, 5, 5, 10}, e, 1, 10.0), {});
  EXPECT_NEAR(2.0, one.lp_value, 1e-6);
  EXPECT_EQ(2, one.bound);
}

TEST(RouteCg, OddCycleOfNeighbourPairs) {
  // five nodes on a cycle, neighbours 5 apart, others 9 (the triangle inequality holds), all 5
  // from the start; budget 10: a route is a single node or two neighbours. Two vehicles
  // complete 4 (two disjoint pairs), which the vehicle rows cap the master at too; three
  // complete 5 (pair, pair, single), also the master's value (all five pairs at 1/2 use 2.5
  // vehicles for the same 5).
  std::vector<std::vector<double>> e(5, std::vector<double>(5, 9.0));
  for (int i = 0; i < 5; ++i) {
    e[at(i)][at(i)] = 0;
    e[at(i)][at((i + 1) % 5)] = e[at((i + 1) % 5)][at(i)] = 5;
  }
  RouteInstance ri = matrix_instance({5, 5, 5, 5, 5}, e, 2, 10.0);
  EXPECT_EQ(4, solve_routes(ri).value);
  RouteCgResult r = route_cg_bound(ri, {});
  EXPECT_GE(r.bound, 4);
  EXPECT_NEAR(4.0, r.lp_value, 1e-6);
  // three vehicles: 5 pairs at 1/2 would need 2.5 vehicles and give 5 = all nodes, the optimum
  ri = matrix_instance({5, 5, 5, 5, 5}, e, 3, 10.0);
  EXPECT_EQ(5, solve_routes(ri).value);
  r = route_cg_bound(ri, {});
  EXPECT_EQ(5, r.bound);
  EXPECT_EQ(5, r.plan_value);
}

TEST(RouteCg, ReleaseTimesAndTheHorizonShapeTheRoutes) {
  // a line: nodes at 1, 2, 3, the vehicle at 0; node 0 (at 1) released at 20. Deadline 21:
  // 1 -> 2 -> 3 done by 3, then back to 1 (2 legs) at 20 (waiting) or the order 1 (at 20)
  // then 2, 3 at 22 > 21. The best is 2, 3 then 1: completions 2, 3, 20 (the release).
  RouteInstance ri;
  ri.profits = {1, 1, 1};
  ri.release = {20, 0, 0};
  RouteVehicle v;
  v.deadline = 21;
  v.budget = 100;
  const std::vector<int> pos = {1, 2, 3};
  for (int i = 0; i < 3; ++i) {
    v.first_time.push_back(pos[at(i)]);
    v.first_energy.push_back(pos[at(i)]);
  }
  for (int h = 0; h < 3; ++h) {
    for (int i = 0; i < 3; ++i) {
      v.time.push_back(std::max(1, std::abs(pos[at(h)] - pos[at(i)])));
      v.energy.push_back(std::abs(pos[at(h)] - pos[at(i)]));
    }
  }
  ri.vehicles.push_back(v);
  RouteCgResult r = route_cg_bound(ri, {});
  EXPECT_EQ(3, r.bound);
  EXPECT_EQ(3, r.plan_value);
  EXPECT_EQ((std::vector<int>{1, 2, 0}), r.routes[0]);
  EXPECT_EQ((std::vector<std::int64_t>{2, 3, 20}), r.completion[0]);
  // budget 5: 2, 3 then back to 1 costs 2 + 1 + 2 = 5, still fine; budget 4: two nodes
  ri.vehicles[0].budget = 4;
  r = route_cg_bound(ri, {});
  EXPECT_EQ(2, r.bound);
  EXPECT_EQ(2, r.plan_value);
  // deadline 19: node 0 cannot be served at all
  ri.vehicles[0].budget = 100;
  ri.vehicles[0].deadline = 19;
  r = route_cg_bound(ri, {});
  EXPECT_EQ(2, r.bound);
}

TEST(RouteCg, LargerInstancesGiveACertificate) {
  // 40 nodes, 4 vehicles: beyond the DP; under label and round limits (no time limit, so the
  // same on every machine) the plan is feasible and within the bound
  Rng rng(5);
  RouteInstance ri = random_instance(rng, 40, 4, true);
  for (RouteVehicle& v : ri.vehicles) {
    v.budget = 15;
    v.deadline = 40;
  }
  RouteCgOptions o;
  o.label_limit = 20'000;
  o.max_rounds = 30;
  const RouteCgResult r = route_cg_bound(ri, o);
  std::string why;
  EXPECT_EQ(r.plan_value, check_plan(ri, r, why)) << why;
  EXPECT_LE(r.plan_value, r.bound);
  EXPECT_GT(r.plan_value, 0);
  EXPECT_GT(r.rounds, 0);
  EXPECT_GT(r.columns, 0);
  // the bound of lambda = 0 (every vehicle alone) is at least the converged one
  RouteCgOptions zero = o;
  zero.max_rounds = 0;
  EXPECT_GE(route_cg_bound(ri, zero).bound, r.bound);
}

TEST(RouteCg, EmptyInstances) {
  RouteInstance ri;
  RouteCgResult r = route_cg_bound(ri, {});
  EXPECT_EQ(0, r.bound);
  EXPECT_EQ(RouteCgStatus::Proven, r.status);
  Rng rng(1);
  ri = random_instance(rng, 4, 1, true);
  ri.vehicles.clear();
  r = route_cg_bound(ri, {});
  EXPECT_EQ(0, r.bound);
  EXPECT_EQ(0, r.plan_value);
}

TEST(RouteCg, BadInputIsAnError) {
  Rng rng(2);
  RouteInstance ri = random_instance(rng, 3, 1, true);
  auto message = [&](const RouteInstance& in, const RouteCgOptions& o) {
    try {
      route_cg_bound(in, o);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  RouteCgOptions o;
  o.ng_size = 0;
  EXPECT_NE(std::string::npos, message(ri, o).find("ng_size must be >= 1")) << message(ri, o);
  o = {};
  o.label_limit = 0;
  EXPECT_NE(std::string::npos, message(ri, o).find("label_limit must be >= 1"));
  o = {};
  o.max_rounds = -1;
  EXPECT_NE(std::string::npos, message(ri, o).find("max_rounds must be >= 0"));
  o = {};
  o.time_limit_seconds = std::nan("");
  EXPECT_NE(std::string::npos, message(ri, o).find("time_limit_seconds"));
  RouteInstance bad = ri;
  bad.release.pop_back();
  EXPECT_NE(std::string::npos, message(bad, {}).find("release and profits differ"));
  bad = ri;
  bad.vehicles[0].energy[1] = -1.0;
  EXPECT_NE(std::string::npos, message(bad, {}).find("vehicle 0: negative or NaN leg 0 -> 1"));
  // the size limits of the DP do not apply
  RouteInstance big = random_instance(rng, kRouteMaxNodes + 4, kRouteMaxVehicles + 1, true);
  EXPECT_NO_THROW(route_cg_bound(big, {}));
  EXPECT_THROW(validate(big), Error);
}

}  // namespace
}  // namespace dta::solvers
