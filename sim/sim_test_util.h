// Helpers shared by the simulator tests: capability data, a trace recorder, random scenarios
// with every kind of event, exact comparison of two runs, and a hash of a run.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "model/capability_data.h"
#include "model/random.h"
#include "sim/run.h"
#include "sim/scenario_builder.h"

namespace dta::testing {

inline const CapabilityData& data() {
  static const CapabilityData d = CapabilityData::load(DTA_DATA_DIR);
  return d;
}

inline std::int64_t count(const Metrics& m, MessageType t) {
  return m.messages_by_type[static_cast<std::size_t>(index_of(t))];
}

class Recorder final : public TraceSink {
 public:
  void on_event(const TraceEvent& e) override { events.push_back(e); }
  std::vector<TraceEvent> events;
};

// The hand-worked case of the auction tests (ssi_test, cbba_test): two BOMB robots of speed 1
// at (100, 100) and (200, 100), three BOMB tasks of priority 1 at (110, 100), (120, 100) and
// (190, 100), all at time 0.
inline Scenario two_robots_three_tasks() {
  const CapabilitySet bomb{Capability::Bomb};
  ScenarioBuilder b;
  b.robot(0.0, {100, 100}, bomb, 1.0);
  b.robot(0.0, {200, 100}, bomb, 1.0);
  b.task(0.0, {110, 100}, 1, bomb);
  b.task(0.0, {120, 100}, 1, bomb);
  b.task(0.0, {190, 100}, 1, bomb);
  return b.build();
}

struct RandomScenarioOptions {
  int robots = 4;
  int tasks = 20;
  Area area{400, 300};
  double robot_window = 100;  // robots enter in [0, robot_window)
  double task_window = 600;   // tasks appear in [0, task_window)
  bool events = true;         // also fails, generates and transmitted
  bool homogeneous = false;   // every robot and task BOMB, priority 1
};

// A random scenario: robots and tasks uniformly placed, capabilities among the seven (so some
// tasks nobody can do), priorities 1..5, and with events: some generated tasks (by a robot
// present), some transmitted (to a robot present), some failures.
inline Scenario random_scenario(Rng& rng, const RandomScenarioOptions& o) {
  struct Item {
    double time;
    int kind;  // 0 robot, 1 task, 2 generated, 3 transmitted, 4 fail
  };
  std::vector<Item> items;
  for (int i = 0; i < o.robots; ++i) items.push_back({rng.uniform(0, o.robot_window), 0});
  for (int i = 0; i < o.tasks; ++i) {
    int kind = 1;
    if (o.events) {
      const double u = rng.uniform01();
      kind = u < 0.15 ? 2 : (u < 0.3 ? 3 : 1);
    }
    items.push_back({rng.uniform(0, o.task_window), kind});
  }
  if (o.events) {
    for (int i = 0; i < o.robots / 3 + 1; ++i) items.push_back({rng.uniform(0, o.task_window), 4});
  }
  std::stable_sort(items.begin(), items.end(), [](const Item& a, const Item& b) { return a.time < b.time; });
  ScenarioBuilder b(o.area);
  std::vector<RobotId> alive;
  auto caps = [&]() -> CapabilitySet {
    if (o.homogeneous) return {Capability::Bomb};
    CapabilitySet s{kAllCapabilities[rng.uniform_int(7)]};
    if (rng.bernoulli(0.3)) s.insert(kAllCapabilities[rng.uniform_int(7)]);
    return s;
  };
  auto point = [&]() { return Vec2{rng.uniform(0, o.area.width), rng.uniform(0, o.area.height)}; };
  auto prio = [&]() { return o.homogeneous ? 1 : 1 + static_cast<int>(rng.uniform_int(5)); };
  for (const Item& it : items) {
    // a generated or transmitted task needs a robot present, a failure a robot alive
    int kind = it.kind;
    if (kind >= 2 && alive.empty()) kind = kind == 4 ? -1 : 1;
    if (kind == -1) continue;
    switch (kind) {
      case 0: {
        const std::optional<double> speed = rng.bernoulli(0.5) ? std::optional<double>(rng.uniform(0.5, 3.0)) : std::nullopt;
        alive.push_back(b.robot(it.time, point(), caps(), speed));
        break;
      }
      case 1: b.task(it.time, point(), prio(), caps()); break;
      case 2: b.generated(it.time, alive[rng.uniform_int(alive.size())], point(), prio(), caps()); break;
      case 3: b.transmitted(it.time, alive[rng.uniform_int(alive.size())], point(), prio(), caps()); break;
      case 4: {
        const std::size_t k = rng.uniform_int(alive.size());
        b.fails(it.time, alive[k]);
        alive.erase(alive.begin() + static_cast<std::ptrdiff_t>(k));
        break;
      }
    }
  }
  return b.build();
}

// every metric, record and message count of two runs, exactly
inline void expect_same(const RunResult& a, const RunResult& b) {
  const Metrics& x = a.metrics;
  const Metrics& y = b.metrics;
  EXPECT_EQ(x.reactivity, y.reactivity);
  EXPECT_EQ(x.distance_per_task, y.distance_per_task);
  EXPECT_EQ(x.fleet_distance_per_task, y.fleet_distance_per_task);
  EXPECT_EQ(x.utility_achieved, y.utility_achieved);
  EXPECT_EQ(x.pct_complete, y.pct_complete);
  EXPECT_EQ(x.fairness, y.fairness);
  EXPECT_EQ(x.messages, y.messages);
  EXPECT_EQ(x.messages_by_type, y.messages_by_type);
  EXPECT_EQ(x.messages_dropped, y.messages_dropped);
  EXPECT_EQ(x.tasks_total, y.tasks_total);
  EXPECT_EQ(x.tasks_completed, y.tasks_completed);
  EXPECT_EQ(x.cycles_run, y.cycles_run);
  ASSERT_EQ(a.tasks.size(), b.tasks.size());
  for (std::size_t i = 0; i < a.tasks.size(); ++i) {
    EXPECT_EQ(a.tasks[i].appear_cycle, b.tasks[i].appear_cycle) << "task " << i;
    EXPECT_EQ(a.tasks[i].start_cycle, b.tasks[i].start_cycle) << "task " << i;
    EXPECT_EQ(a.tasks[i].completion_cycle, b.tasks[i].completion_cycle) << "task " << i;
    EXPECT_EQ(a.tasks[i].completed_by, b.tasks[i].completed_by) << "task " << i;
    EXPECT_EQ(a.tasks[i].distance, b.tasks[i].distance) << "task " << i;
  }
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t j = 0; j < a.robots.size(); ++j) {
    EXPECT_EQ(a.robots[j].entered, b.robots[j].entered) << "robot " << j;
    EXPECT_EQ(a.robots[j].distance_moved, b.robots[j].distance_moved) << "robot " << j;
    EXPECT_EQ(a.robots[j].energy_left, b.robots[j].energy_left) << "robot " << j;
    EXPECT_EQ(a.robots[j].tasks_completed, b.robots[j].tasks_completed) << "robot " << j;
    EXPECT_EQ(a.robots[j].failed, b.robots[j].failed) << "robot " << j;
  }
}

// FNV-1a, 64 bits
class Fnv {
 public:
  void bytes(const void* p, std::size_t n) {
    const auto* c = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) {
      h_ ^= c[i];
      h_ *= 0x100000001b3ULL;
    }
  }
  void u64(std::uint64_t v) { bytes(&v, sizeof v); }
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }
  void opt(const std::optional<double>& v) {
    u64(v ? 1 : 0);
    if (v) f64(*v);
  }
  void opt(const std::optional<int>& v) {
    u64(v ? 1 : 0);
    if (v) i64(*v);
  }
  std::uint64_t value() const { return h_; }

 private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

// the hash of a run: its metrics, records and event log
inline std::uint64_t hash_run(const RunResult& r, const std::vector<TraceEvent>& trace) {
  Fnv h;
  const Metrics& m = r.metrics;
  h.opt(m.reactivity);
  h.opt(m.distance_per_task);
  h.opt(m.fleet_distance_per_task);
  h.opt(m.utility_achieved);
  // a defined value by its bits as when these were plain doubles (so the pinned hashes of runs
  // with tasks stay), an undefined one (no task) as a NaN, which no defined value is
  h.f64(m.pct_complete.value_or(std::numeric_limits<double>::quiet_NaN()));
  h.f64(m.fairness.value_or(std::numeric_limits<double>::quiet_NaN()));
  h.i64(m.messages);
  // the study's thirteen types always; later types (the baselines') only when used, so the
  // hashes of the study's allocators stay as they were pinned
  for (std::size_t t = 0; t < m.messages_by_type.size(); ++t) {
    if (t < 13 || m.messages_by_type[t] != 0) h.i64(m.messages_by_type[t]);
  }
  h.i64(m.messages_dropped);
  h.i64(m.tasks_completed);
  h.i64(m.cycles_run);
  for (const TaskRecord& t : r.tasks) {
    h.opt(t.start_cycle);
    h.opt(t.completion_cycle);
    h.i64(t.completed_by ? t.completed_by->value : -1);
    h.f64(t.distance);
  }
  for (const RobotRecord& rr : r.robots) {
    h.f64(rr.distance_moved);
    h.f64(rr.energy_left);
    h.i64(rr.tasks_completed);
  }
  for (const TraceEvent& e : trace) {
    h.i64(e.cycle);
    h.u64(static_cast<std::uint64_t>(e.kind));
    h.i64(e.robot ? e.robot->value : -1);
    h.i64(e.task ? e.task->value : -1);
    h.f64(e.position.x);
    h.f64(e.position.y);
  }
  return h.value();
}

}  // namespace dta::testing
