// Speed of the linear assignment solver on dense random matrices:
// 1000 x 1000 and 4000 x 4000 square, 1000 x 4000 and 4000 x 1000 rectangular, integer costs
// in [0, 1000) and real costs in [0, 1), 10 seeds per cell. Each (cell, seed) is one
// benchmark; at the end the median over the seeds of every cell is printed, in wall seconds
// (as the solver reports them) and in processor seconds of the solve (steadier when the
// machine is shared).
// SciPy side by side: benchmarks/lap_vs_scipy.py.
//
//   build-x/solvers/assignment_benchmark                            # everything
//   build-x/solvers/assignment_benchmark --benchmark_filter=1000x1000
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <map>
#include <string>
#include <vector>

#include "solvers/assignment.h"
#include "solvers/instance_generator.h"

namespace {

using dta::solvers::AssignmentInstance;

constexpr int kSeeds = 10;
constexpr std::int64_t kRange = 1000;

// solve times per cell, over the seeds: wall, and processor time
std::map<std::string, std::vector<double>>& cell_times() {
  static std::map<std::string, std::vector<double>> times;
  return times;
}
std::map<std::string, std::vector<double>>& cell_cpu_times() {
  static std::map<std::string, std::vector<double>> times;
  return times;
}

// processor time of this thread, seconds
double thread_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median_of(std::vector<double>& v) {
  std::sort(v.begin(), v.end());
  const std::size_t k = v.size();
  return k % 2 == 1 ? v[k / 2] : 0.5 * (v[k / 2 - 1] + v[k / 2]);
}

void bench_lap(benchmark::State& state, const std::string& cell, int rows, int cols, bool real, int seed) {
  dta::solvers::GeneratorOptions g;
  g.n = rows;
  g.m = cols;
  g.range = kRange;
  g.real_costs = real;
  g.seed = static_cast<std::uint64_t>(seed);
  const AssignmentInstance lap = dta::solvers::generate_assignment(g);
  double best = 0.0;
  double best_cpu = 0.0;
  bool first = true;
  for (auto _ : state) {
    const double c0 = thread_cpu_seconds();
    const dta::solvers::AssignmentResult r = dta::solvers::solve_assignment(lap);
    const double cpu = thread_cpu_seconds() - c0;
    if (r.status != dta::solvers::SolveStatus::Optimal) state.SkipWithError("not optimal");
    state.SetIterationTime(r.seconds);
    best = first ? r.seconds : std::min(best, r.seconds);
    best_cpu = first ? cpu : std::min(best_cpu, cpu);
    first = false;
    benchmark::DoNotOptimize(r.total_cost);
  }
  cell_times()[cell].push_back(best);
  cell_cpu_times()[cell].push_back(best_cpu);
}

}  // namespace

int main(int argc, char** argv) {
  struct Cell {
    int rows;
    int cols;
    bool real;
  };
  const Cell cells[] = {{1000, 1000, false}, {1000, 1000, true}, {4000, 4000, false}, {4000, 4000, true},
                        {1000, 4000, false}, {1000, 4000, true}, {4000, 1000, false}, {4000, 1000, true}};
  for (const Cell& c : cells) {
    const std::string cell = std::to_string(c.rows) + "x" + std::to_string(c.cols) + (c.real ? "/real" : "/int");
    for (int seed = 1; seed <= kSeeds; ++seed) {
      benchmark::RegisterBenchmark(("lap/" + cell + "/seed:" + std::to_string(seed)).c_str(), bench_lap, cell, c.rows,
                                   c.cols, c.real, seed)
          ->UseManualTime()
          ->Unit(benchmark::kMillisecond)
          ->Iterations(c.rows * c.cols > 4'000'000 ? 1 : 5);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();

  // the median over the seeds of each cell (best of the iterations of each seed)
  std::printf("\n%-22s %6s %10s %10s %10s %12s %12s\n", "cell", "seeds", "median_s", "min_s", "max_s",
              "med_cpu_s", "max_cpu_s");
  for (auto& [cell, times] : cell_times()) {
    std::vector<double>& cpu = cell_cpu_times()[cell];
    const double median = median_of(times);
    const double median_cpu = median_of(cpu);
    std::printf("%-22s %6zu %10.4f %10.4f %10.4f %12.4f %12.4f\n", cell.c_str(), times.size(), median, times.front(),
                times.back(), median_cpu, cpu.back());
  }
  return 0;
}
