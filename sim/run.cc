#include "sim/run.h"

#include <algorithm>
#include <limits>

#include "sim/simulation.h"

namespace dta {

// the records of the run and the metrics of docs/model.md#metrics
RunResult Simulation::result() const {
  RunResult out;
  out.tasks = task_records_;
  out.cycles_simulated = cycles_simulated_;
  out.robots.resize(robots_.size());
  double fleet = 0.0;
  for (std::size_t j = 0; j < robots_.size(); ++j) {
    const RobotRun& r = robots_[j];
    RobotRecord& rec = out.robots[j];
    rec.id = RobotId{static_cast<std::int32_t>(j)};
    rec.entered = r.present;
    rec.distance_moved = r.odometer;
    rec.energy_left = r.present ? r.energy : options_.endurance;
    rec.tasks_completed = r.tasks_completed;
    rec.failed = r.failed;
    fleet += r.odometer;
  }

  Metrics& m = out.metrics;
  m.tasks_total = static_cast<int>(task_records_.size());
  m.messages = messages_;
  m.messages_by_type = by_type_;
  m.messages_dropped = dropped_;
  m.messages_out_of_range = out_of_range_;
  m.cycles_run = last_active_ + 1;

  // per completed task: reactivity, distance, utility achieved
  double sum_react = 0.0, sum_dist = 0.0, sum_util = 0.0;
  int completed = 0;
  for (const TaskRecord& t : task_records_) {
    if (!t.completion_cycle) continue;
    ++completed;
    const double appear = options_.reactivity_from == ReactivityOrigin::AppearCycle
                              ? static_cast<double>(*t.appear_cycle)
                              : t.appear_time;
    sum_react += static_cast<double>(*t.start_cycle) - appear;
    sum_dist += t.distance;
    sum_util += (1.0 / static_cast<double>(t.priority)) / std::max(t.distance, 1.0);
  }
  m.tasks_completed = completed;
  // with no task both pct_complete and fairness are 0/0: left undefined (docs/model.md#metrics)
  if (m.tasks_total > 0) m.pct_complete = 100.0 * completed / m.tasks_total;
  if (completed > 0) {
    const double n = completed;
    m.reactivity = sum_react / n;
    m.distance_per_task = sum_dist / n;
    m.fleet_distance_per_task = fleet / n;
    m.utility_achieved = sum_util / n;
  }

  // fairness: a completed task is inverted if, at its completion cycle, a task of strictly
  // higher priority had appeared and was never completed
  constexpr int kLevels = 5;
  std::array<int, kLevels + 2> first_open{};  // earliest appear cycle of a never-completed task, by priority
  first_open.fill(std::numeric_limits<int>::max());
  double total_value = 0.0, completed_value = 0.0, inverted_value = 0.0;
  for (const TaskRecord& t : task_records_) {
    total_value += 1.0 / static_cast<double>(t.priority);
    if (!t.completion_cycle && t.appear_cycle) {
      const auto p = static_cast<std::size_t>(std::clamp(t.priority, 1, kLevels));
      first_open[p] = std::min(first_open[p], *t.appear_cycle);
    }
  }
  for (const TaskRecord& t : task_records_) {
    if (!t.completion_cycle) continue;
    const double value = 1.0 / static_cast<double>(t.priority);
    completed_value += value;
    bool inverted = false;
    for (int q = 1; q < t.priority && q <= kLevels; ++q) {
      if (first_open[static_cast<std::size_t>(q)] <= *t.completion_cycle) inverted = true;
    }
    if (inverted) inverted_value += value;
  }
  // every task has a positive value 1/p, so total_value is 0 only with no task
  if (m.tasks_total > 0) m.fairness = (completed_value - inverted_value) / total_value;
  return out;
}

RunResult run(const Scenario& scenario, const CapabilityData& data, AllocatorKind allocator,
              const SimOptions& options, std::uint64_t seed, TraceSink* trace) {
  Simulation sim(scenario, data, allocator, options, seed, trace);
  return sim.run();
}

RunResult run_with_plan(const Scenario& scenario, const CapabilityData& data, const Plan& plan,
                        const SimOptions& options, std::uint64_t seed, TraceSink* trace) {
  Simulation sim(scenario, data, AllocatorKind::Knapsack, options, seed, trace, &plan);
  return sim.run();
}

std::int64_t completed_profit(const RunResult& run, ProfitKind profit) {
  std::int64_t v = 0;
  for (const TaskRecord& t : run.tasks) {
    if (t.completion_cycle) v += task_profit(profit, t.priority);
  }
  return v;
}

}  // namespace dta
