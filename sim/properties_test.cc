// Invariants over many random scenarios (every event kind, capabilities nobody has, tight
// energy): what each allocator may and may not do, early stopping against the full horizon,
// determinism across repeats and threads, message loss.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <thread>

#include "model/generator.h"
#include "oracle/firstfit.h"
#include "sim/simulation.h"
#include "sim/sim_test_util.h"

namespace dta {
namespace {

using testing::data;
using testing::random_scenario;
using testing::RandomScenarioOptions;
using testing::Recorder;

std::vector<Scenario> random_set(std::uint64_t seed, int n, RandomScenarioOptions o = {}) {
  Rng rng(seed);
  std::vector<Scenario> out;
  for (int i = 0; i < n; ++i) {
    o.robots = 1 + static_cast<int>(rng.uniform_int(6));
    o.tasks = static_cast<int>(rng.uniform_int(25));
    out.push_back(random_scenario(rng, o));
  }
  return out;
}

double suitability(const Scenario& s, RobotId r, TaskId t) {
  static const UtilityFunction f(UtilityParams{}, data());
  return f.suitability(s.robot(r).capabilities, s.task(t).required);
}

// RS picks only tasks it suits; every allocator completes only suitable tasks, on the spot
TEST(SimProperties, TargetsAndCompletionsAreSuitable) {
  SimOptions o;
  o.max_cycles = 2000;
  for (const Scenario& s : random_set(11, 60)) {
    for (AllocatorKind k : kAllAllocators) {
      Recorder rec;
      const RunResult r = run(s, data(), k, o, 5, &rec);
      for (const TraceEvent& e : rec.events) {
        if (e.kind == TraceKind::TargetSet && k == AllocatorKind::Random) {
          EXPECT_GT(suitability(s, *e.robot, *e.task), 0.0);
        }
        if (e.kind == TraceKind::TaskCompleted) {
          EXPECT_GT(suitability(s, *e.robot, *e.task), 0.0);
          EXPECT_EQ(e.position, s.task(*e.task).position);
        }
      }
      for (const TaskRecord& t : r.tasks) {
        if (!t.completion_cycle) continue;
        EXPECT_LE(*t.appear_cycle, *t.start_cycle);
        EXPECT_LE(*t.start_cycle, *t.completion_cycle);
      }
    }
  }
}

// KS takes only tasks of its own plan
TEST(SimProperties, KnapsackNeverLeavesItsPlan) {
  SimOptions o;
  o.max_cycles = 2000;
  o.endurance = 700;
  const UtilityFunction f(o.utility, data());
  for (const Scenario& s : random_set(12, 60)) {
    const Plan plan = plan_firstfit(s, f, o.endurance);
    Recorder rec;
    run(s, data(), AllocatorKind::Knapsack, o, 5, &rec);
    for (const TraceEvent& e : rec.events) {
      if (e.kind != TraceKind::TargetSet && e.kind != TraceKind::TaskCompleted) continue;
      const std::vector<TaskId>& mine = plan.robots[static_cast<std::size_t>(e.robot->value)];
      EXPECT_NE(std::find(mine.begin(), mine.end(), *e.task), mine.end())
          << "robot " << e.robot->value << " took task " << e.task->value << " off its plan";
    }
  }
}

// replaying the moves of the event log: no move without energy, none beyond the endurance or
// the speed, none after a failure; the records agree with the log
TEST(SimProperties, EnergyAndFailureRules) {
  SimOptions o;
  o.max_cycles = 2000;
  o.endurance = 300;
  for (const Scenario& s : random_set(13, 50)) {
    for (AllocatorKind k : kAllAllocators) {
      Recorder rec;
      const RunResult r = run(s, data(), k, o, 5, &rec);
      std::map<int, Vec2> at;
      std::map<int, double> energy, moved;
      std::set<int> failed;
      for (const TraceEvent& e : rec.events) {
        if (!e.robot) continue;
        const int id = e.robot->value;
        if (e.kind == TraceKind::RobotEnters) {
          at[id] = e.position;
          energy[id] = o.endurance;
        } else if (e.kind == TraceKind::RobotFails) {
          failed.insert(id);
        } else if (e.kind == TraceKind::Move) {
          EXPECT_FALSE(failed.count(id)) << "failed robot " << id << " moved at cycle " << e.cycle;
          EXPECT_GT(energy[id], 0.0) << "robot " << id << " moved without energy";
          const double len = distance(at[id], e.position);
          EXPECT_LE(len, s.robot(*e.robot).speed.value_or(o.default_speed) + 1e-9);
          energy[id] -= len;
          moved[id] += len;
          EXPECT_GE(energy[id], -1e-9);
          at[id] = e.position;
        } else if (e.kind == TraceKind::TaskCompleted || e.kind == TraceKind::TargetSet) {
          EXPECT_FALSE(failed.count(id)) << "failed robot " << id << " acted at cycle " << e.cycle;
        }
      }
      for (const RobotRecord& rr : r.robots) {
        EXPECT_LE(rr.distance_moved, o.endurance + 1e-9);
        EXPECT_GE(rr.energy_left, 0.0);
        EXPECT_NEAR(rr.energy_left, o.endurance - rr.distance_moved, 1e-9);
        EXPECT_NEAR(rr.distance_moved, moved[rr.id.value], 1e-6);
        EXPECT_EQ(rr.failed, failed.count(rr.id.value) == 1);
      }
    }
  }
}

// the UF decision (with its pruning) equals a plain scan of the full utility over every known
// task in id order, U > 0, a later task winning only by more than the tie tolerance
TEST(SimProperties, UtilityDecisionEqualsPlainScan) {
  Rng pick(21);
  int checked = 0;
  for (const Scenario& s : random_set(14, 80)) {
    if (s.robots().empty()) continue;
    SimOptions o;
    o.max_cycles = 1000;
    const RobotId robot{static_cast<std::int32_t>(pick.uniform_int(s.robots().size()))};
    const int cycle = static_cast<int>(pick.uniform_int(700));
    Simulation sim(s, data(), AllocatorKind::Utility, o, 1);
    sim.run_to_decision(cycle, robot);
    if (!sim.present(robot) || sim.failed(robot)) continue;
    const RobotSelf self = sim.self(robot, cycle);
    const UtilityFunction& f = sim.utility_model().function();
    std::optional<TaskId> best;
    double best_u = 0.0;
    for (const TaskInfo& t : sim.agent(robot).known_tasks()) {
      const double u = f.evaluate(s.robot(robot).capabilities, t.required, t.priority,
                                  travel_distance(self.position, t.position), self.energy)
                           .total;
      if (best ? u > best_u + kUtilityTieTolerance : u > 0.0) {
        best = t.id;
        best_u = u;
      }
    }
    EXPECT_EQ(sim.agent(robot).target(), best) << "cycle " << cycle << " robot " << robot.value;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

// early stopping changes nothing: every metric, record and message count, and the event log
TEST(SimProperties, EarlyStopEqualsFullHorizon) {
  std::vector<SimOptions> variants(4);
  variants[1].message_loss = 0.2;
  variants[2].cnp_completion_timeout = 60;
  variants[2].transmitted_private = true;
  variants[3].endurance = 250;
  variants[3].cnp_auction_period = 7;
  int stopped_early = 0;
  for (const Scenario& s : random_set(15, 30)) {
    for (SimOptions o : variants) {
      o.max_cycles = 2500;
      for (AllocatorKind k : kAllAllocators) {
        SCOPED_TRACE(std::string(to_string(k)));
        Recorder fast_log, full_log;
        o.early_stop = true;
        const RunResult fast = run(s, data(), k, o, 9, &fast_log);
        o.early_stop = false;
        const RunResult full = run(s, data(), k, o, 9, &full_log);
        testing::expect_same(fast, full);
        EXPECT_EQ(testing::hash_run(fast, fast_log.events), testing::hash_run(full, full_log.events));
        EXPECT_EQ(full.cycles_simulated, o.max_cycles);
        stopped_early += fast.cycles_simulated < o.max_cycles ? 1 : 0;
      }
    }
  }
  EXPECT_GT(stopped_early, 100);
  // the study's sizes at the study's horizon
  GeneratorFamily any;
  any.mode = CapabilityMode::Any;
  for (int i = 0; i < 3; ++i) {
    const Scenario s = generate_scenario(ScenarioKey{any, 50, 5, i}, 3, data());
    for (AllocatorKind k : kAllAllocators) {
      SimOptions o;
      const RunResult fast = run(s, data(), k, o, 2);
      o.early_stop = false;
      const RunResult full = run(s, data(), k, o, 2);
      testing::expect_same(fast, full);
    }
  }
}

// the golden hash of a fixed set of runs: the same on every repeat and on 1 and 2 threads
std::vector<std::uint64_t> hashes(const std::vector<Scenario>& set, int threads) {
  std::vector<SimOptions> variants(2);
  variants[1].message_loss = 0.1;
  const std::size_t per = kAllAllocators.size() * variants.size();
  std::vector<std::uint64_t> out(set.size() * per);
  auto work = [&](int t) {
    for (std::size_t i = static_cast<std::size_t>(t); i < out.size(); i += static_cast<std::size_t>(threads)) {
      const Scenario& s = set[i / per];
      const AllocatorKind k = kAllAllocators[(i % per) / variants.size()];
      SimOptions o = variants[i % variants.size()];
      o.max_cycles = 3000;
      Recorder rec;
      const RunResult r = run(s, data(), k, o, 77, &rec);
      out[i] = testing::hash_run(r, rec.events);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < threads; ++t) pool.emplace_back(work, t);
  for (std::thread& th : pool) th.join();
  return out;
}

TEST(SimProperties, GoldenHashAcrossRepeatsAndThreads) {
  const std::vector<Scenario> set = random_set(16, 10);
  const std::vector<std::uint64_t> one = hashes(set, 1);
  EXPECT_EQ(one, hashes(set, 1));
  EXPECT_EQ(one, hashes(set, 2));
  testing::Fnv all;
  for (std::uint64_t h : one) all.u64(h);
  // pinned: a change of behaviour anywhere in a run changes this number (the set's first
  // scenario has no task: its % complete and fairness are hashed as undefined)
  EXPECT_EQ(all.value(), 0x7ad445658eaa9be9ULL) << std::hex << "golden hash 0x" << all.value();
}

// each delivery is dropped with the given probability, from the run's own stream
TEST(SimProperties, MessageLoss) {
  RandomScenarioOptions big;
  big.events = false;
  big.homogeneous = true;
  Rng rng(17);
  std::int64_t sent = 0, dropped = 0;
  for (int i = 0; i < 5; ++i) {
    big.robots = 10;
    big.tasks = 50;
    const Scenario s = random_scenario(rng, big);
    SimOptions o;
    o.message_loss = 0.3;
    const RunResult a = run(s, data(), AllocatorKind::Utility, o, 100 + static_cast<std::uint64_t>(i));
    const RunResult b = run(s, data(), AllocatorKind::Utility, o, 100 + static_cast<std::uint64_t>(i));
    testing::expect_same(a, b);
    sent += a.metrics.messages;
    dropped += a.metrics.messages_dropped;
    o.message_loss = 0.0;
    EXPECT_EQ(run(s, data(), AllocatorKind::Utility, o, 1).metrics.messages_dropped, 0);
  }
  ASSERT_GT(sent, 2000);
  EXPECT_NEAR(static_cast<double>(dropped) / static_cast<double>(sent), 0.3, 0.03);
}

// RS: the seed drives the choices (per robot streams), the same seed repeats them
TEST(SimProperties, RandomSelectionFollowsTheSeed) {
  RandomScenarioOptions o;
  o.events = false;
  o.homogeneous = true;
  o.robots = 3;
  o.tasks = 30;
  o.task_window = 10;
  Rng rng(18);
  const Scenario s = random_scenario(rng, o);
  const RunResult a = run(s, data(), AllocatorKind::Random, SimOptions{}, 1);
  testing::expect_same(a, run(s, data(), AllocatorKind::Random, SimOptions{}, 1));
  bool differs = false;
  for (std::uint64_t seed = 2; seed < 10 && !differs; ++seed) {
    const RunResult b = run(s, data(), AllocatorKind::Random, SimOptions{}, seed);
    for (std::size_t i = 0; i < a.tasks.size(); ++i) differs |= a.tasks[i].completed_by != b.tasks[i].completed_by ||
                                                                a.tasks[i].completion_cycle != b.tasks[i].completion_cycle;
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace dta
