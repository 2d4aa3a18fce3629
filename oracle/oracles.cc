#include "oracle/oracles.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <variant>

#include "model/error.h"
#include "oracle/firstfit.h"

namespace dta {

namespace {

std::size_t sz(int v) { return static_cast<std::size_t>(v); }

// the cycle a step at time t runs in (docs/model.md#scenario-files: the first k >= t); a
// scenario's times are at most kMaxScenarioTime, far inside the integers
std::int64_t step_cycle(double time) { return static_cast<std::int64_t>(std::ceil(time)); }

// whole cycles to cover distance d at speed v, at least one (one completion per cycle); a hair
// of tolerance so that floating-point steps of the simulator are never faster than the model
std::int64_t legs(double d, double v) {
  // within a scenario's limits d / v is at most about 1.5e15; the clamp keeps any other input
  // from an undefined conversion (such a leg is past every horizon anyway)
  const double c = std::min(std::ceil(d / v - 1e-9), 4e18);
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(c));
}

}  // namespace

void RouteLimits::validate() const {
  if (max_tasks < 0 || max_tasks > solvers::kRouteMaxNodes) {
    throw Error("route limits: max_tasks must be in 0.." + std::to_string(solvers::kRouteMaxNodes));
  }
  if (max_robots < 0 || max_robots > solvers::kRouteMaxVehicles) {
    throw Error("route limits: max_robots must be in 0.." + std::to_string(solvers::kRouteMaxVehicles));
  }
}

void OracleOptions::validate() const {
  model.validate();
  exact.validate();
  route.validate();
  if (max_cycles < 1) throw Error("oracle options: max_cycles must be >= 1");
  if (!(default_speed >= kMinSpeed && default_speed <= kMaxSpeed)) {
    throw Error("oracle options: default_speed must be in [" + std::to_string(kMinSpeed) + ", " + std::to_string(kMaxSpeed) + "]");
  }
}

OracleResult oracle_firstfit(const Scenario& scenario, const UtilityFunction& utility, const OracleOptions& options) {
  options.validate();
  const auto t0 = std::chrono::steady_clock::now();
  OracleResult r;
  if (options.model.capacities.empty()) {
    r.plan = plan_firstfit(scenario, utility, options.model.endurance);
  } else {
    // per-robot capacities: the same rounds, each robot against its own capacity
    const std::vector<char> every_task(scenario.tasks().size(), 1);
    r.plan = plan_of(scenario, firstfit_rounds(scenario, suitability_table(scenario, utility), options.model.capacities,
                                               every_task));
  }
  for (const auto& list : r.plan.robots) r.objective += plan_value(scenario, options.model.profit, list);
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

OracleResult oracle_exact(const Scenario& scenario, const UtilityFunction& utility, const OracleOptions& options) {
  options.validate();
  const solvers::GapInstance g = star_model(scenario, utility, options.model, Rounding::Plan);
  // the search starts from firstfit's plan when it fits the rounded model, so the exact plan
  // is never worse than firstfit's, even when a limit stops the search
  const OracleResult ff = oracle_firstfit(scenario, utility, options);
  std::vector<int> start(sz(g.items()), -1);
  for (std::size_t j = 0; j < ff.plan.robots.size(); ++j) {
    for (TaskId t : ff.plan.robots[j]) start[static_cast<std::size_t>(t.value)] = static_cast<int>(j);
  }
  if (!solvers::gap_is_feasible(g, start)) start.clear();
  const solvers::GapResult s = solvers::solve_gap(g, options.exact, start);
  // with every robot at one point (uniform weights: the MKP form) the solver's tasks are dealt
  // again by firstfit's rounds when they all fit that way: any deal of them is an optimum of
  // the model, but the MKP solver fills the first knapsacks, so a few robots chain many tasks
  // whose routes task to task outrun the star weights, while the rounds give each robot one
  // task a round (docs/gaps.md, "ks-exact in the central family")
  std::vector<int> assignment = s.assignment;
  if (s.solved_as_mkp && g.knapsacks() > 1) {
    std::vector<char> chosen(sz(g.items()), 0);
    for (int i = 0; i < g.items(); ++i) chosen[sz(i)] = s.assignment[sz(i)] >= 0;
    std::vector<double> capacities(scenario.robots().size());
    for (std::size_t j = 0; j < capacities.size(); ++j) capacities[j] = options.model.capacity(j);
    const std::vector<int> dealt = firstfit_rounds(scenario, suitability_table(scenario, utility), capacities, chosen);
    bool all = true;
    for (int i = 0; i < g.items(); ++i) all = all && (dealt[sz(i)] >= 0) == (chosen[sz(i)] != 0);
    if (all && solvers::gap_is_feasible(g, dealt)) assignment = dealt;
  }
  OracleResult r;
  r.plan.robots.resize(scenario.robots().size());
  // each robot's tasks in id order (KS takes them in the order they appear)
  for (int i = 0; i < g.items(); ++i) {
    const int j = assignment[sz(i)];
    if (j >= 0) r.plan.robots[sz(j)].push_back(TaskId{i});
  }
  r.objective = s.value;
  r.upper_bound = s.upper_bound;
  r.status = s.status;
  r.nodes = s.nodes;
  r.seconds = s.seconds;
  r.solved_as_mkp = s.solved_as_mkp;
  return r;
}

bool route_oracle_applies(const Scenario& scenario, const RouteLimits& limits) {
  return static_cast<int>(scenario.tasks().size()) <= limits.max_tasks &&
         static_cast<int>(scenario.robots().size()) <= limits.max_robots;
}

solvers::RouteInstance route_model(const Scenario& scenario, const UtilityFunction& utility,
                                   const OracleOptions& options, RouteSemantics semantics) {
  options.validate();
  const std::vector<Task>& tasks = scenario.tasks();
  const std::vector<Robot>& robots = scenario.robots();
  const std::size_t n = tasks.size(), m = robots.size();
  // (any size: the exact DP checks its own limits, route_cg.h takes any)
  if (!options.model.capacities.empty() && options.model.capacities.size() != m) {
    throw Error("oracle options: capacities must have one entry per robot");
  }
  const std::vector<char> suitable = suitability_table(scenario, utility);
  const std::int64_t last = options.max_cycles - 1;

  // when each robot enters and fails (cycles), from the scenario's steps
  std::vector<std::int64_t> enter(m, std::numeric_limits<std::int64_t>::max());
  std::vector<std::int64_t> fail(m, std::numeric_limits<std::int64_t>::max());
  for (const Event& e : scenario.events()) {
    if (const auto* en = std::get_if<RobotEnters>(&e.body)) {
      enter[sz(en->robot.value)] = std::min(enter[sz(en->robot.value)], step_cycle(e.time));
    } else if (const auto* f = std::get_if<RobotFails>(&e.body)) {
      fail[sz(f->robot.value)] = std::min(fail[sz(f->robot.value)], step_cycle(e.time));
    }
  }

  solvers::RouteInstance ri;
  const bool ks = semantics == RouteSemantics::KsExecutable;
  for (const Task& t : tasks) {
    ri.profits.push_back(task_profit(options.model.profit, t.priority));
    // appears in the cycle of its step; relaxed: completed one cycle later at the earliest
    // (the robot waits on the spot); KS: the robot sets off in that cycle
    ri.release.push_back(step_cycle(t.appear_time) + (ks ? 0 : 1));
  }
  if (ks) {
    // the order tasks appeared in, appear time then id: the order the KS robot takes the tasks
    // of its plan in (sim/agents.cc)
    ri.wait_then_travel = true;
    std::vector<int> by_appearance(n);
    for (std::size_t i = 0; i < n; ++i) by_appearance[i] = static_cast<int>(i);
    std::stable_sort(by_appearance.begin(), by_appearance.end(),
                     [&](int a, int b) { return tasks[sz(a)].appear_time < tasks[sz(b)].appear_time; });
    ri.order.assign(n, 0);
    for (std::size_t k = 0; k < n; ++k) ri.order[sz(by_appearance[k])] = static_cast<int>(k);
  }
  for (std::size_t j = 0; j < m; ++j) {
    solvers::RouteVehicle v;
    const double speed = robots[j].speed.value_or(options.default_speed);
    const bool present = enter[j] <= last;
    v.start = present ? enter[j] : 0;
    v.deadline = present ? std::min(last, fail[j] == std::numeric_limits<std::int64_t>::max() ? last : fail[j] - 1) : -1;
    // the endurance, with a hair of tolerance for the simulator's floating-point moves
    const double cap = options.model.capacity(j);
    v.budget = cap + 1e-9 * std::max(1.0, cap);
    for (std::size_t i = 0; i < n; ++i) {
      v.allowed.push_back(present && suitable[j * n + i] != 0);
      const double d = distance(robots[j].position, tasks[i].position);
      v.first_time.push_back(legs(d, speed));
      v.first_energy.push_back(d);
    }
    for (std::size_t h = 0; h < n; ++h) {
      for (std::size_t i = 0; i < n; ++i) {
        const double d = distance(tasks[h].position, tasks[i].position);
        v.time.push_back(legs(d, speed));
        v.energy.push_back(d);
      }
    }
    if (v.deadline < 0) v.deadline = 0;
    ri.vehicles.push_back(std::move(v));
  }
  return ri;
}

OracleResult oracle_route(const Scenario& scenario, const UtilityFunction& utility, const OracleOptions& options) {
  options.validate();
  if (!route_oracle_applies(scenario, options.route)) {
    throw Error("route oracle: the scenario has " + std::to_string(scenario.tasks().size()) + " tasks and " +
                std::to_string(scenario.robots().size()) + " robots; the exact route DP takes at most " +
                std::to_string(options.route.max_tasks) + " tasks and " + std::to_string(options.route.max_robots) +
                " robots");
  }
  const solvers::RouteResult s = solvers::solve_routes(route_model(scenario, utility, options, RouteSemantics::KsExecutable));
  OracleResult r;
  r.plan.robots.resize(scenario.robots().size());
  for (std::size_t j = 0; j < s.routes.size(); ++j) {
    for (int i : s.routes[j]) r.plan.robots[j].push_back(TaskId{i});
  }
  r.objective = s.value;
  r.upper_bound = s.value;
  r.status = s.status;
  r.nodes = s.labels;
  r.seconds = s.seconds;
  return r;
}

std::int64_t route_bound(const Scenario& scenario, const UtilityFunction& utility, const OracleOptions& options) {
  options.validate();
  if (!route_oracle_applies(scenario, options.route)) {
    throw Error("route bound: the scenario is beyond the limit of " + std::to_string(options.route.max_tasks) +
                " tasks and " + std::to_string(options.route.max_robots) + " robots");
  }
  return solvers::solve_routes(route_model(scenario, utility, options, RouteSemantics::Relaxed)).value;
}

OracleResult make_oracle_plan(OracleKind kind, const Scenario& scenario, const UtilityFunction& utility,
                              const OracleOptions& options) {
  switch (kind) {
    case OracleKind::FirstFit: return oracle_firstfit(scenario, utility, options);
    case OracleKind::Exact: return oracle_exact(scenario, utility, options);
    case OracleKind::Route: return oracle_route(scenario, utility, options);
  }
  throw Error("unknown oracle kind");
}

}  // namespace dta
