// Ids are an order, not names (docs/model.md#entities): renumbering the ids of a scenario in a
// way that keeps their order changes no run of any allocator, its metrics, records, event log
// or messages, only the ids they name; a renumbering that changes the order gives a scenario
// that runs all the same.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

#include "model/generator.h"
#include "oracle/oracles.h"
#include "sim/allocator_registry.h"
#include "sim/sim_test_util.h"
#include "sim/verification.h"

namespace dta {
namespace {

using testing::data;
using IdMap = std::function<std::int64_t(std::int64_t)>;

// everything a run reports as it goes
class FullRecorder final : public TraceSink {
 public:
  void on_event(const TraceEvent& e) override { events.push_back(e); }
  void on_message(const MessageEvent& m) override { messages.push_back(m); }
  std::vector<TraceEvent> events;
  std::vector<MessageEvent> messages;
};

// the verification scenarios, generated ones (study sizes, cut down), random ones with every
// kind of event, and one whose ids are sparse and out of file order already
std::vector<std::pair<std::string, Scenario>> scenario_set() {
  std::vector<std::pair<std::string, Scenario>> out;
  for (const std::string& name : verification_names()) {
    out.emplace_back(name, read_scenario_file(std::string(DTA_DATA_DIR) + "/verification/" + name + ".txt"));
  }
  GeneratorFamily any, multi, bomb;
  any.mode = CapabilityMode::Any;
  multi.mode = CapabilityMode::Multi;
  bomb.mode = CapabilityMode::Single;
  bomb.capability = Capability::Bomb;
  bomb.central = true;
  int i = 0;
  for (const GeneratorFamily& f : {any, multi, bomb}) {
    const ScenarioKey key{f, 12 + 4 * i, 3 + i, i};
    out.emplace_back(f.name() + " " + std::to_string(i), generate_scenario(key, 21, data()));
    ++i;
  }
  Rng rng(derive_seed(4242, {1}));
  for (int k = 0; k < 4; ++k) {
    testing::RandomScenarioOptions o;
    o.robots = 2 + k;
    o.tasks = 10 + 3 * k;
    out.emplace_back("random " + std::to_string(k), testing::random_scenario(rng, o));
  }
  out.emplace_back("sparse", parse_scenario(
                                 "0: UAV<4> enters at pt<100, 100> heading<0> with speed<2> and capability<EO, B> and rank<0>.\n"
                                 "0: UAV<1> enters at pt<300, 200> heading<0> with capability<EO> and rank<0>.\n"
                                 "1: T<9> appears at pt<120, 100> with priority<1> requiring capability<EO>.\n"
                                 "1: T<2> appears at pt<280, 200> with priority<1> requiring capability<EO>.\n"
                                 "5: UAV<4> generates T<6> at pt<200, 150> with priority<2> requiring capability<B>.\n"
                                 "9: T<0> transmitted to UAV<1> from user pt<10, 10> with priority<3> requiring capability<EO>.\n"
                                 "40: UAV<1> fails.\n"
                                 "41: UAV<0> enters at pt<300, 200> heading<0> with capability<EO> and rank<0>.\n"
                                 "41: T<30> appears at pt<300, 250> with priority<1> requiring capability<EO>.\n",
                                 "sparse.txt"));
  return out;
}

// the option sets: the study's, and one with message loss and limited range
std::vector<SimOptions> option_sets() {
  std::vector<SimOptions> out(2);
  out[1].message_loss = 0.1;
  out[1].comm_range = 150;
  out[1].central_range = 250;
  for (SimOptions& o : out) o.max_cycles = 3000;
  return out;
}

// the robot (party and file id) at one end of a message, -1 for a central party
std::int64_t end_id(const Scenario& s, const Address& a) {
  return a.party == Party::Robot ? s.robot(a.robot).label : -1;
}

// b's run on the renumbered scenario r equals a's on s, once every id of a is renamed
void expect_same_modulo_ids(const Scenario& s, const FullRecorder& a, const Scenario& r, const FullRecorder& b,
                            const IdMap& robot_map, const IdMap& task_map) {
  ASSERT_EQ(a.events.size(), b.events.size());
  for (std::size_t i = 0; i < a.events.size(); ++i) {
    const TraceEvent& x = a.events[i];
    const TraceEvent& y = b.events[i];
    SCOPED_TRACE("event " + std::to_string(i));
    ASSERT_EQ(x.cycle, y.cycle);
    ASSERT_EQ(x.kind, y.kind);
    ASSERT_EQ(x.position, y.position);
    ASSERT_EQ(x.robot.has_value(), y.robot.has_value());
    ASSERT_EQ(x.task.has_value(), y.task.has_value());
    if (x.robot) {
      ASSERT_EQ(robot_map(s.robot(*x.robot).label), r.robot(*y.robot).label);
    }
    if (x.task) {
      ASSERT_EQ(task_map(s.task(*x.task).label), r.task(*y.task).label);
    }
  }
  ASSERT_EQ(a.messages.size(), b.messages.size());
  for (std::size_t i = 0; i < a.messages.size(); ++i) {
    const MessageEvent& x = a.messages[i];
    const MessageEvent& y = b.messages[i];
    SCOPED_TRACE("message " + std::to_string(i));
    ASSERT_EQ(x.cycle, y.cycle);
    ASSERT_EQ(x.type, y.type);
    ASSERT_EQ(x.dropped, y.dropped);
    ASSERT_EQ(x.from.party, y.from.party);
    ASSERT_EQ(x.to.party, y.to.party);
    const std::int64_t from = end_id(s, x.from), to = end_id(s, x.to);
    ASSERT_EQ(from < 0 ? from : robot_map(from), end_id(r, y.from));
    ASSERT_EQ(to < 0 ? to : robot_map(to), end_id(r, y.to));
    ASSERT_EQ(x.task.has_value(), y.task.has_value());
    if (x.task) {
      ASSERT_EQ(task_map(s.task(*x.task).label), r.task(*y.task).label);
    }
  }
}

TEST(Relabel, KeepingTheOrderChangesNoResultOfAnyAllocator) {
  const std::vector<std::pair<IdMap, IdMap>> maps = {
      {[](std::int64_t n) { return 3 * n + 5; }, [](std::int64_t n) { return 3 * n + 5; }},
      {[](std::int64_t n) { return 7919 * n + 1; }, [](std::int64_t n) { return n + 1000000; }},
  };
  int runs = 0, with_messages = 0, renamed_events = 0;
  for (const auto& [name, s] : scenario_set()) {
    for (const auto& [robot_map, task_map] : maps) {
      const Scenario r = relabel(s, robot_map, task_map);
      // the same scenario under other names: read back from its text, as `dta run` would
      const Scenario from_text = parse_scenario(write_scenario(r), name + " renumbered");
      ASSERT_EQ(r, from_text);
      for (const SimOptions& o : option_sets()) {
        for (const AllocatorInfo& info : allocators()) {
          SCOPED_TRACE(name + ", " + std::string(info.name) + ", loss " + std::to_string(o.message_loss));
          FullRecorder a, b;
          const RunResult x = run(s, data(), info.kind, o, 13, &a);
          const RunResult y = run(from_text, data(), info.kind, o, 13, &b);
          testing::expect_same(x, y);
          expect_same_modulo_ids(s, a, from_text, b, robot_map, task_map);
          ++runs;
          with_messages += a.messages.empty() ? 0 : 1;
          for (const TraceEvent& e : a.events) renamed_events += e.robot || e.task ? 1 : 0;
        }
      }
    }
  }
  // every allocator of the registry ran on every scenario, and the logs were not empty
  EXPECT_EQ(static_cast<int>(scenario_set().size() * 2 * option_sets().size() * allocators().size()), runs);
  EXPECT_GT(with_messages, runs / 2);
  EXPECT_GT(renamed_events, 10 * runs);
}

// the KS robot's plans too: every oracle plans the same tasks under the new names
TEST(Relabel, KeepingTheOrderChangesNoOraclePlan) {
  const UtilityFunction utility(UtilityParams{}, data());
  const auto f = [](std::int64_t n) { return 3 * n + 5; };
  for (const auto& [name, s] : scenario_set()) {
    SCOPED_TRACE(name);
    const Scenario r = relabel(s, f, f);
    for (OracleKind kind : {OracleKind::FirstFit, OracleKind::Exact, OracleKind::Route}) {
      OracleOptions o;
      if (kind == OracleKind::Route && !route_oracle_applies(s, o.route)) continue;
      const OracleResult a = make_oracle_plan(kind, s, utility, o);
      const OracleResult b = make_oracle_plan(kind, r, utility, o);
      EXPECT_EQ(a.objective, b.objective);
      EXPECT_EQ(a.plan.robots, b.plan.robots);  // by index: the same robots and tasks
    }
  }
}

// A renumbering that changes the order is a scenario like any other: every allocator runs it,
// and every robot and task it names is one of the scenario's.
TEST(Relabel, ChangingTheOrderStillRuns) {
  Rng rng(derive_seed(777, {3}));
  int runs = 0;
  for (const auto& [name, s] : scenario_set()) {
    // reversed, and a random permutation of spread-out ids
    std::vector<std::int64_t> robot_ids(s.robots().size()), task_ids(s.tasks().size());
    for (std::size_t k = 0; k < robot_ids.size(); ++k) robot_ids[k] = static_cast<std::int64_t>(10 * k + rng.uniform_int(10));
    for (std::size_t k = 0; k < task_ids.size(); ++k) task_ids[k] = static_cast<std::int64_t>(10 * k + rng.uniform_int(10));
    for (std::size_t k = robot_ids.size(); k > 1; --k) std::swap(robot_ids[k - 1], robot_ids[rng.uniform_int(k)]);
    for (std::size_t k = task_ids.size(); k > 1; --k) std::swap(task_ids[k - 1], task_ids[rng.uniform_int(k)]);
    const auto by_index = [](const std::vector<std::int64_t>& ids, const auto& items) {
      return [&ids, &items](std::int64_t label) {
        for (std::size_t k = 0; k < items.size(); ++k) {
          if (items[k].label == label) return ids[k];
        }
        return std::int64_t{-1};
      };
    };
    const std::vector<Scenario> renumbered = {
        relabel(s, [](std::int64_t n) { return 1000 - n; }, [](std::int64_t n) { return 5000 - n; }),
        relabel(s, by_index(robot_ids, s.robots()), by_index(task_ids, s.tasks()))};
    for (const Scenario& r : renumbered) {
      ASSERT_EQ(r, parse_scenario(write_scenario(r), name));
      for (const AllocatorInfo& info : allocators()) {
        SCOPED_TRACE(name + ", " + std::string(info.name));
        FullRecorder log;
        SimOptions o;
        o.max_cycles = 3000;
        const RunResult x = run(r, data(), info.kind, o, 13, &log);
        EXPECT_EQ(static_cast<int>(r.tasks().size()), x.metrics.tasks_total);
        for (const TraceEvent& e : log.events) {
          if (e.robot) {
            ASSERT_LT(static_cast<std::size_t>(e.robot->value), r.robots().size());
          }
          if (e.task) {
            ASSERT_LT(static_cast<std::size_t>(e.task->value), r.tasks().size());
          }
        }
        ++runs;
      }
    }
  }
  EXPECT_EQ(static_cast<int>(scenario_set().size() * 2 * allocators().size()), runs);
}

// KS takes its plan in the order tasks appeared, ties by id, and the route oracle's KS form
// assumes the same order, so KS realises the route plans, route by route, whatever the ids: here
// with many tasks appearing together (ties everywhere) and the task ids reversed against the file.
TEST(Relabel, KsRealisesRoutePlansWhateverTheOrderOfIds) {
  const UtilityFunction utility(UtilityParams{}, data());
  const CapabilitySet bomb{Capability::Bomb};
  Rng rng(derive_seed(99, {5}));
  int plans = 0, realised = 0;
  for (int k = 0; k < 60; ++k) {
    ScenarioBuilder b;
    const int robots = 1 + static_cast<int>(rng.uniform_int(2));
    for (int j = 0; j < robots; ++j) b.robot(0.0, {rng.uniform(0, 800), rng.uniform(0, 600)}, bomb, 4.0);
    // tasks at two times only
    const int tasks = 6 + static_cast<int>(rng.uniform_int(6));
    std::vector<double> times;
    for (int i = 0; i < tasks; ++i) times.push_back(30.0 * static_cast<double>(rng.uniform_int(2)));
    std::sort(times.begin(), times.end());
    for (double t : times) b.task(t, {rng.uniform(0, 800), rng.uniform(0, 600)}, 1 + static_cast<int>(rng.uniform_int(5)), bomb);
    const Scenario r = relabel(b.build(), [](std::int64_t n) { return n; }, [](std::int64_t n) { return 100 - n; });
    OracleOptions o;
    o.model.endurance = 1200;
    o.model.profit = ProfitKind::Priority;
    SimOptions sim;
    sim.endurance = 1200;
    const OracleResult plan = make_oracle_plan(OracleKind::Route, r, utility, o);
    const RunResult result = run_with_plan(r, data(), plan.plan, sim, 1);
    EXPECT_LE(completed_profit(result, ProfitKind::Priority), plan.objective) << k;
    // each robot completes its route's tasks in the route's order
    bool as_planned = true;
    for (std::size_t j = 0; j < r.robots().size(); ++j) {
      std::vector<std::pair<int, TaskId>> done;
      for (const TaskRecord& t : result.tasks) {
        if (t.completed_by == RobotId{static_cast<std::int32_t>(j)}) done.emplace_back(*t.completion_cycle, t.id);
      }
      std::sort(done.begin(), done.end());
      std::vector<TaskId> order;
      for (const auto& d : done) order.push_back(d.second);
      as_planned = as_planned && order == plan.plan.robots[j];
    }
    ++plans;
    realised += as_planned ? 1 : 0;
  }
  EXPECT_GE(realised, plans * 95 / 100) << realised << " of " << plans;
}

}  // namespace
}  // namespace dta
