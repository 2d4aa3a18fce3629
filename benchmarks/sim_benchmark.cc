// Speed of the simulator: whole runs at the study's largest size (10 robots x 100 tasks) and
// at 200 robots x 2,000 tasks in a 4000 x 3000 area, per allocator, and the UF decision step
// alone. Run: build-*/benchmarks/sim_benchmark [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <memory>

#include "model/capability_data.h"
#include "model/generator.h"
#include "model/random.h"
#include "sim/robot_api.h"
#include "sim/run.h"

namespace dta {
namespace {

const CapabilityData& data() {
  static const CapabilityData d = CapabilityData::load(default_data_dir());
  return d;
}

// a scenario of the study's heterogeneous family (or the homogeneous one) at a given size
Scenario make(int tasks, int robots, CapabilityMode mode, Area area, int index) {
  GeneratorFamily family;
  family.mode = mode;
  family.area = area;
  return generate_scenario(ScenarioKey{family, tasks, robots, index}, 1, data());
}

// arguments: allocator, capability mode (0 single BOMB, 1 any); 8 scenarios run in turn
void BM_Run10x100(benchmark::State& state) {
  const auto kind = static_cast<AllocatorKind>(state.range(0));
  const CapabilityMode mode = state.range(1) == 0 ? CapabilityMode::Single : CapabilityMode::Any;
  std::vector<Scenario> scenarios;
  for (int i = 0; i < 8; ++i) scenarios.push_back(make(100, 10, mode, Area{}, i));
  SimOptions options;
  std::size_t i = 0;
  for (auto _ : state) {
    RunResult r = run(scenarios[i % scenarios.size()], data(), kind, options, i);
    benchmark::DoNotOptimize(r.metrics.messages);
    ++i;
  }
  state.SetLabel(std::string(to_string(kind)) + (mode == CapabilityMode::Single ? " bomb" : " any"));
}
BENCHMARK(BM_Run10x100)
    ->ArgsProduct({{0, 1, 2, 3}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

void BM_Run200x2000(benchmark::State& state) {
  const auto kind = static_cast<AllocatorKind>(state.range(0));
  const Scenario s = make(2000, 200, CapabilityMode::Any, Area{4000, 3000}, 0);
  SimOptions options;
  for (auto _ : state) {
    RunResult r = run(s, data(), kind, options, 1);
    benchmark::DoNotOptimize(r.metrics.messages);
  }
  state.SetLabel(std::string(to_string(kind)));
}
BENCHMARK(BM_Run200x2000)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(1);

// a slice of the study's comparison suite (docs/model.md#scenario-generation): every (tasks, robots) pair of the four
// families, scenarios 0..1 of each set, with one allocator; reports the mean time per run
void BM_StudySuiteSlice(benchmark::State& state) {
  const auto kind = static_cast<AllocatorKind>(state.range(0));
  std::vector<Scenario> scenarios;
  for (int family = 0; family < 4; ++family) {
    GeneratorFamily f;
    f.mode = family == 0 ? CapabilityMode::Single : (family == 3 ? CapabilityMode::Multi : CapabilityMode::Any);
    f.central = family == 2;
    for (int tasks : {1, 2, 5, 10, 25, 50, 100}) {
      for (int robots : {1, 2, 5, 10}) {
        for (int index = 0; index < 2; ++index) {
          scenarios.push_back(generate_scenario(ScenarioKey{f, tasks, robots, index}, 1, data()));
        }
      }
    }
  }
  SimOptions options;
  for (auto _ : state) {
    for (std::size_t i = 0; i < scenarios.size(); ++i) {
      RunResult r = run(scenarios[i], data(), kind, options, i);
      benchmark::DoNotOptimize(r.metrics.messages);
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(scenarios.size()));
  state.SetLabel(std::string(to_string(kind)) + ", " + std::to_string(scenarios.size()) + " runs per iteration");
}
BENCHMARK(BM_StudySuiteSlice)->DenseRange(0, 3)->Unit(benchmark::kMillisecond);

// the UF decision of one robot knowing n tasks spread over the default area
class NullOutbox final : public Outbox {
 public:
  void send(const Message&) override {}
};

void BM_UFDecision(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const UtilityModel model(UtilityParams{}, data());
  auto agent = make_agent(AllocatorKind::Utility, AgentConfig{RobotId{0}, {Capability::ElectroOptical}, &model});
  NullOutbox out;
  Rng rng(3);
  for (int i = 0; i < n; ++i) {
    Message m;
    m.type = MessageType::TaskAnnounce;
    m.task = TaskInfo{TaskId{i}, {rng.uniform(0, 800), rng.uniform(0, 600)}, 1 + static_cast<int>(rng.uniform_int(5)),
                      {kAllCapabilities[rng.uniform_int(3)]}, 0.0};
    agent->receive(m, out);
  }
  RobotSelf self{{400, 300}, 1500.0, 0};
  for (auto _ : state) {
    self.position.x = 400 + static_cast<double>(self.cycle % 7);
    agent->decide(self, out);
    benchmark::DoNotOptimize(agent->target());
    ++self.cycle;
  }
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(BM_UFDecision)->Arg(10)->Arg(100)->Arg(2000);

}  // namespace
}  // namespace dta

BENCHMARK_MAIN();
