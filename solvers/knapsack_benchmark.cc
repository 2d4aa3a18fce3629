// Speed of the 0-1 knapsack solvers on the standard classes (Pisinger's test bed): n items,
// range R = 1000, capacity half the weight sum, 10 seeds per cell. Each (class, n, seed) is
// one benchmark; at the end the median over the seeds of every (solver, class, n) is printed.
//
//   build-x/solvers/knapsack_benchmark                       # everything
//   build-x/solvers/knapsack_benchmark --benchmark_filter=core/scor
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "solvers/instance_generator.h"
#include "solvers/knapsack.h"

namespace {

using dta::solvers::GeneratorOptions;
using dta::solvers::InstanceClass;
using dta::solvers::KnapsackInstance;

constexpr int kSeeds = 10;
constexpr std::int64_t kRange = 1000;

KnapsackInstance make(InstanceClass c, int n, int seed) {
  GeneratorOptions g;
  g.instance_class = c;
  g.n = n;
  g.range = kRange;
  g.seed = static_cast<std::uint64_t>(seed);
  return dta::solvers::generate_knapsack(g);
}

void bench_core(benchmark::State& state, InstanceClass c, int n, int seed) {
  const KnapsackInstance kp = make(c, n, seed);
  std::int64_t nodes = 0;
  for (auto _ : state) {
    dta::solvers::KnapsackResult r = dta::solvers::solve_knapsack(kp);
    if (r.status != dta::solvers::SolveStatus::Optimal) state.SkipWithError("not optimal");
    nodes = r.nodes;
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["states"] = static_cast<double>(nodes);
}

void bench_dp(benchmark::State& state, InstanceClass c, int n, int seed) {
  const KnapsackInstance kp = make(c, n, seed);
  for (auto _ : state) {
    dta::solvers::KnapsackResult r = dta::solvers::solve_knapsack_dp(kp);
    benchmark::DoNotOptimize(r.value);
  }
}

void bench_dantzig(benchmark::State& state, InstanceClass c, int n, int seed) {
  const KnapsackInstance kp = make(c, n, seed);
  for (auto _ : state) benchmark::DoNotOptimize(dta::solvers::dantzig_bound(kp));
}

// collects the real time of every run and prints the medians over seeds
class MedianReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& run : runs) {
      if (run.error_occurred) continue;
      std::string name = run.benchmark_name();
      const std::size_t cut = name.rfind("/seed:");
      if (cut == std::string::npos) continue;
      // seconds per iteration, wall and processor
      const double unit = benchmark::GetTimeUnitMultiplier(run.time_unit);
      times_[name.substr(0, cut)].push_back(run.GetAdjustedRealTime() / unit);
      cpu_[name.substr(0, cut)].push_back(run.GetAdjustedCPUTime() / unit);
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    std::printf("\nmedian over seeds (ms; wall time, then processor time, which a loaded machine disturbs less)\n");
    for (auto& [cell, t] : times_) {
      std::vector<double>& c = cpu_[cell];
      std::printf("%-28s seeds %2zu  wall median %9.3f max %9.3f   cpu median %9.3f max %9.3f\n", cell.c_str(), t.size(),
                  1e3 * median(t), 1e3 * *std::max_element(t.begin(), t.end()), 1e3 * median(c),
                  1e3 * *std::max_element(c.begin(), c.end()));
    }
  }

 private:
  static double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const std::size_t k = v.size();
    return k % 2 == 1 ? v[k / 2] : 0.5 * (v[k / 2 - 1] + v[k / 2]);
  }
  std::map<std::string, std::vector<double>> times_;
  std::map<std::string, std::vector<double>> cpu_;
};

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::pair<InstanceClass, const char*>> classes = {
      {InstanceClass::Uncorrelated, "unc"},
      {InstanceClass::WeaklyCorrelated, "wcor"},
      {InstanceClass::StronglyCorrelated, "scor"},
      {InstanceClass::InverseStronglyCorrelated, "iscor"},
      {InstanceClass::SubsetSum, "ss"},
      {InstanceClass::AlmostStronglyCorrelated, "ascor"},
  };
  for (const auto& [c, name] : classes) {
    for (int n : {1000, 10000, 100000}) {
      for (int seed = 1; seed <= kSeeds; ++seed) {
        const std::string suffix = std::string(name) + "/n:" + std::to_string(n) + "/seed:" + std::to_string(seed);
        benchmark::RegisterBenchmark(("core/" + suffix).c_str(), bench_core, c, n, seed)->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark(("dantzig/" + suffix).c_str(), bench_dantzig, c, n, seed)->Unit(benchmark::kMillisecond);
        // the DP is O(n c): only the smallest size
        if (n == 1000) {
          benchmark::RegisterBenchmark(("dp/" + suffix).c_str(), bench_dp, c, n, seed)->Unit(benchmark::kMillisecond);
        }
      }
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  MedianReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
