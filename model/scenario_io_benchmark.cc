// Speed of the scenario file parser and writer (docs/model.md#scenario-files): commands per second on files of
// growing size, and bytes per second on one 50 MB line, to show both are linear.
//   build-*/model/scenario_io_benchmark --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <string>

#include "model/random.h"
#include "model/scenario.h"

namespace {

// a valid file: one robot per ten commands, the rest tasks, random positions and capabilities
std::string make_file(int commands) {
  dta::Rng rng(dta::derive_seed(1, {static_cast<std::uint64_t>(commands)}));
  const char* caps[] = {"ELECTRO_OPTICAL", "INFRA_RED", "SAR_RADAR", "CHEMICAL",
                        "RADIATION",       "BOMB",      "MISSILE"};
  std::string text;
  int robots = 0, tasks = 0;
  double t = 0.0;
  for (int i = 0; i < commands; ++i) {
    t += rng.uniform(0.0, 2.0);
    const std::string at = "pt<" + std::to_string(rng.uniform(0, 800)) + ", " +
                           std::to_string(rng.uniform(0, 600)) + ">";
    if (i % 10 == 0) {
      text += std::to_string(t) + ": UAV<" + std::to_string(robots++) + "> enters at " + at +
              " heading<" + std::to_string(rng.uniform(0, 360)) +
              "> with speed<1.0> and capability<" + caps[rng.uniform_int(7)] + "> and rank<0>.\n";
    } else {
      text += std::to_string(t) + ": T<" + std::to_string(tasks++) + "> appears at " + at +
              " with priority<" + std::to_string(1 + rng.uniform_int(5)) +
              "> requiring capability<" + caps[rng.uniform_int(7)] + ">.\n";
    }
  }
  return text;
}

void BM_Parse(benchmark::State& state) {
  const std::string text = make_file(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(dta::parse_scenario(text, "bench"));
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_Parse)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMillisecond);

void BM_Write(benchmark::State& state) {
  const dta::Scenario s = dta::parse_scenario(make_file(static_cast<int>(state.range(0))), "bench");
  for (auto _ : state) benchmark::DoNotOptimize(dta::write_scenario(s));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Write)->RangeMultiplier(10)->Range(100, 100000)->Unit(benchmark::kMillisecond);

// one command whose point holds 50 MB of spaces: the parser walks it once
void BM_HugeLine(benchmark::State& state) {
  const std::string text = "1: UAV<0> enters at pt<1," + std::string(50u << 20, ' ') +
                           "1> heading<0> with speed<1> and capability<EO> and rank<0>.\n";
  for (auto _ : state) benchmark::DoNotOptimize(dta::parse_scenario(text, "bench"));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(text.size()));
}
BENCHMARK(BM_HugeLine)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
