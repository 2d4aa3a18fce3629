#include "oracle/models.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>

#include "model/error.h"

namespace dta {

namespace {

std::size_t sz(std::int32_t v) { return static_cast<std::size_t>(v); }

// one real value to an integer, refusing what does not fit
std::int64_t to_int(double v, const char* what) {
  if (!std::isfinite(v) || v < 0.0 || v > 1e15) {
    throw Error(std::string("model: ") + what + " " + std::to_string(v) + " does not fit an integer weight (raise the resolution)");
  }
  return static_cast<std::int64_t>(v);
}

}  // namespace

const std::vector<NamedValue<ProfitKind>>& profit_kinds() {
  static const std::vector<NamedValue<ProfitKind>> table = {
      {ProfitKind::Count, {"count"}, "1 per completed task"},
      {ProfitKind::Priority, {"priority"}, "60/p per completed task (the value 1/p in integers)"},
  };
  return table;
}

ProfitKind parse_profit_kind(std::string_view name) { return lookup_name(profit_kinds(), name, "profit"); }

std::string_view to_string(ProfitKind kind) { return name_of(profit_kinds(), kind); }

std::int64_t task_profit(ProfitKind kind, int priority) {
  if (kind == ProfitKind::Count) return 1;
  if (priority < 1 || priority > 5) throw Error("task priority " + std::to_string(priority) + " is outside 1..5");
  return kPriorityScale / priority;
}

void ModelOptions::validate() const {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) throw Error("model options: resolution must be a finite number > 0");
  if (!(endurance >= 0.0) || !std::isfinite(endurance)) throw Error("model options: endurance must be a finite number >= 0");
  for (std::size_t j = 0; j < capacities.size(); ++j) {
    if (!(capacities[j] >= 0.0) || !std::isfinite(capacities[j])) {
      throw Error("model options: capacities[" + std::to_string(j) + "] must be a finite number >= 0");
    }
  }
}

std::int64_t round_weight(double distance, double resolution, Rounding rounding) {
  const double units = distance / resolution;
  return to_int(rounding == Rounding::Bound ? std::floor(units) : std::ceil(units), "weight");
}

std::int64_t round_capacity(double capacity, double resolution, Rounding rounding) {
  const double units = capacity / resolution;
  return to_int(rounding == Rounding::Bound ? std::ceil(units) : std::floor(units), "capacity");
}

std::vector<char> suitability_table(const Scenario& scenario, const UtilityFunction& utility) {
  const std::vector<Robot>& robots = scenario.robots();
  const std::vector<Task>& tasks = scenario.tasks();
  std::vector<char> out(robots.size() * tasks.size());
  for (std::size_t j = 0; j < robots.size(); ++j) {
    for (std::size_t i = 0; i < tasks.size(); ++i) {
      out[j * tasks.size() + i] = utility.suitability(robots[j].capabilities, tasks[i].required) > 0.0;
    }
  }
  return out;
}

namespace {

void check_capacities(const Scenario& scenario, const ModelOptions& options) {
  options.validate();
  if (!options.capacities.empty() && options.capacities.size() != scenario.robots().size()) {
    throw Error("model options: " + std::to_string(options.capacities.size()) + " capacities for " +
                std::to_string(scenario.robots().size()) + " robots");
  }
}

// a GAP of the scenario from real weights (row-major tasks x robots)
solvers::GapInstance gap_of(const Scenario& scenario, const UtilityFunction& utility, const ModelOptions& options,
                            const std::vector<double>& weights, Rounding rounding) {
  check_capacities(scenario, options);
  const std::size_t n = scenario.tasks().size(), m = scenario.robots().size();
  const std::vector<char> suitable = suitability_table(scenario, utility);
  solvers::GapInstance g;
  for (const Task& t : scenario.tasks()) g.profits.push_back(task_profit(options.profit, t.priority));
  for (std::size_t j = 0; j < m; ++j) g.capacities.push_back(round_capacity(options.capacity(j), options.resolution, rounding));
  g.weights.resize(n * m);
  g.allowed.resize(n * m);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      g.weights[i * m + j] = round_weight(weights[i * m + j], options.resolution, rounding);
      g.allowed[i * m + j] = suitable[j * n + i] != 0;
    }
  }
  return g;
}

}  // namespace

solvers::GapInstance star_model(const Scenario& scenario, const UtilityFunction& utility, const ModelOptions& options,
                                Rounding rounding) {
  const std::size_t n = scenario.tasks().size(), m = scenario.robots().size();
  std::vector<double> w(n * m);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) w[i * m + j] = distance(scenario.robots()[j].position, scenario.tasks()[i].position);
  }
  return gap_of(scenario, utility, options, w, rounding);
}

std::vector<double> bound_weights(const Scenario& scenario) {
  const std::vector<Task>& tasks = scenario.tasks();
  const std::size_t n = tasks.size(), m = scenario.robots().size();
  // the nearest other task of each task
  std::vector<double> nearest(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < n; ++k) {
      if (k != i) nearest[i] = std::min(nearest[i], distance(tasks[k].position, tasks[i].position));
    }
  }
  std::vector<double> w(n * m);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < m; ++j) {
      w[i * m + j] = std::min(distance(scenario.robots()[j].position, tasks[i].position), nearest[i]);
    }
  }
  return w;
}

solvers::GapInstance bound_model_gap(const Scenario& scenario, const UtilityFunction& utility,
                                     const ModelOptions& options) {
  return gap_of(scenario, utility, options, bound_weights(scenario), Rounding::Bound);
}

solvers::MkpInstance bound_model_mkp(const Scenario& scenario, const UtilityFunction& utility,
                                     const ModelOptions& options) {
  const solvers::GapInstance g = bound_model_gap(scenario, utility, options);
  solvers::MkpInstance mkp;
  mkp.profits = g.profits;
  mkp.capacities = g.capacities;
  mkp.allowed.assign(g.profits.size(), std::vector<bool>(g.capacities.size(), false));
  bool restricted = false;
  for (int i = 0; i < g.items(); ++i) {
    // the cheapest entry over the robots that may take it (0 if none may: it is never placed)
    std::int64_t w = -1;
    for (int j = 0; j < g.knapsacks(); ++j) {
      if (!g.may_assign(i, j)) {
        restricted = true;
        continue;
      }
      mkp.allowed[sz(i)][sz(j)] = true;
      w = w < 0 ? g.weight(i, j) : std::min(w, g.weight(i, j));
    }
    mkp.weights.push_back(std::max<std::int64_t>(w, 0));
  }
  if (!restricted) mkp.allowed.clear();
  return mkp;
}

std::int64_t plan_value(const Scenario& scenario, ProfitKind kind, const std::vector<TaskId>& tasks) {
  std::int64_t v = 0;
  for (TaskId t : tasks) v += task_profit(kind, scenario.task(t).priority);
  return v;
}

AssignmentSnapshot static_snapshot(const Scenario& scenario, int cycle, double endurance) {
  AssignmentSnapshot s;
  const double k = static_cast<double>(cycle);
  for (const Event& e : scenario.events()) {
    if (std::ceil(e.time) > k) break;
    if (const auto* enters = std::get_if<RobotEnters>(&e.body)) {
      const Robot& r = scenario.robot(enters->robot);
      s.robots.push_back(RobotState{r.id, r.position, endurance});
    } else if (const auto* fails = std::get_if<RobotFails>(&e.body)) {
      std::erase_if(s.robots, [&](const RobotState& r) { return r.id == fails->robot; });
    } else if (const auto* a = std::get_if<TaskAppears>(&e.body)) {
      s.tasks.push_back(a->task);
    } else if (const auto* g = std::get_if<TaskGenerated>(&e.body)) {
      s.tasks.push_back(g->task);
    } else if (const auto* t = std::get_if<TaskTransmitted>(&e.body)) {
      s.tasks.push_back(t->task);
    }
  }
  return s;
}

AssignmentModel assignment_model(const Scenario& scenario, const UtilityFunction& utility,
                                 const AssignmentSnapshot& snapshot, AssignmentCost cost) {
  AssignmentModel model;
  model.snapshot = snapshot;
  solvers::AssignmentInstance& a = model.instance;
  a.rows = static_cast<int>(snapshot.robots.size());
  a.cols = static_cast<int>(snapshot.tasks.size());
  a.cost.assign(static_cast<std::size_t>(a.rows) * static_cast<std::size_t>(a.cols), 0.0);
  a.forbidden.assign(a.cost.size(), false);
  for (std::size_t r = 0; r < snapshot.robots.size(); ++r) {
    const RobotState& rs = snapshot.robots[r];
    const Robot& robot = scenario.robot(rs.id);
    for (std::size_t c = 0; c < snapshot.tasks.size(); ++c) {
      const Task& task = scenario.task(snapshot.tasks[c]);
      const double d = distance(rs.position, task.position);
      const UtilityTerms u = utility.evaluate(robot.capabilities, task.required, task.priority, d, rs.energy);
      const std::size_t k = r * snapshot.tasks.size() + c;
      a.forbidden[k] = u.eligibility != Eligibility::Eligible;
      a.cost[k] = cost == AssignmentCost::Distance ? d : -u.total;
    }
  }
  return model;
}

}  // namespace dta
