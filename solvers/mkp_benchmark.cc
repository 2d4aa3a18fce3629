// Speed of the exact 0-1 multiple knapsack solver on its regimes (many, few items per knapsack).
//
// Google Benchmark cases (one instance per case, seed 1):
//   mkp_benchmark --benchmark_filter=Many    regime (a): many items per knapsack
//   mkp_benchmark --benchmark_filter=Few     regime (b): few items per knapsack
// Tables (median and max over seeds per cell, proven optimal or not), run by hand (--help
// lists the flags; a bad value exits with status 2 naming the flag):
//   mkp_benchmark --grid=many [--seeds=10] [--time-limit=60]
//   mkp_benchmark --grid=few  [--seeds=3]  [--time-limit=60]
// (restrict a table with --class=unc --cap=sim --n=20 --m=10; --lr-node=K sets the lagrangian
// iterations per node, --lr-node-dw=K those after a converged root column generation,
// --dw-rounds=K its rounds (0: off), --no-dw-fixing turns its reduced-cost fixing off,
// --dw-pricing=auto|core|dp how its pricing knapsacks are solved (DwPricing);
// --verbose prints a line per instance; --dump=DIR writes every instance into DIR as
// CLASS-CAP-N-M-SEED.mkp)
// Instances come from the shared generator (instance_generator.h), range R = 1000.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "solvers/instance_generator.h"
#include "solvers/instance_io.h"
#include "solvers/mkp.h"

namespace {

using dta::solvers::CapacityKind;
using dta::solvers::InstanceClass;

constexpr InstanceClass kClasses[] = {
    InstanceClass::Uncorrelated, InstanceClass::WeaklyCorrelated, InstanceClass::StronglyCorrelated,
    InstanceClass::InverseStronglyCorrelated, InstanceClass::SubsetSum};
constexpr CapacityKind kCaps[] = {CapacityKind::Similar, CapacityKind::Dissimilar};

dta::solvers::MkpInstance make(InstanceClass cls, CapacityKind cap, int n, int m,
                               std::uint64_t seed) {
  dta::solvers::GeneratorOptions g;
  g.instance_class = cls;
  g.capacities = cap;
  g.n = n;
  g.m = m;
  g.range = 1000;
  g.seed = seed;
  return dta::solvers::generate_mkp(g);
}

// one benchmark case: args = class index, capacity index, n, m
void BM_Mkp(benchmark::State& state) {
  const auto cls = kClasses[state.range(0)];
  const auto cap = kCaps[state.range(1)];
  const auto in =
      make(cls, cap, static_cast<int>(state.range(2)), static_cast<int>(state.range(3)), 1);
  dta::solvers::MkpResult r;
  for (auto _ : state) {
    r = dta::solvers::solve_mkp(in);
    benchmark::DoNotOptimize(r.value);
  }
  state.counters["optimal"] = r.status == dta::solvers::SolveStatus::Optimal ? 1 : 0;
  state.counters["nodes"] = static_cast<double>(r.nodes);
  state.SetLabel(std::string(dta::solvers::to_string(cls)) + "/" +
                 std::string(dta::solvers::to_string(cap)));
}

void many_args(benchmark::internal::Benchmark* b) {
  for (int c = 0; c < 5; ++c) {
    for (int n : {100, 1000, 10000, 100000}) {
      for (int m : {2, 10}) b->Args({c, 0, n, m});
    }
  }
}

void few_args(benchmark::internal::Benchmark* b) {
  for (int c = 0; c < 5; ++c) {
    for (int k = 0; k < 2; ++k) {
      for (int n : {20, 30, 40}) {
        for (int m : {5, 10}) b->Args({c, k, n, m});
      }
    }
  }
}

BENCHMARK(BM_Mkp)->Name("Many")->Apply(many_args)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Mkp)->Name("Few")->Apply(few_args)->Unit(benchmark::kMillisecond);

// the table of one regime: median and max seconds over the seeds of every cell
struct GridFilter {
  std::string cls, cap;  // empty: all
  int n = 0, m = 0;      // 0: all
  int lr_node = -1;      // lagrangian iterations per node (-1: default)
  int lr_node_dw = -1;   // the same after a converged root column generation (-1: default)
  int dw_rounds = -1;    // column generation rounds at the root (-1: default, 0: off)
  bool dw_fixing = true;  // reduced-cost fixing after the root's column generation
  dta::solvers::DwPricing dw_pricing = dta::solvers::DwPricing::Auto;  // its pricing knapsacks
  bool verbose = false;  // one line per instance: seed, value, bound, nodes, seconds
  std::string dump;      // folder to write each instance into (CLASS-CAP-N-M-SEED.mkp), or empty
};

int run_grid(const std::string& which, int seeds, double time_limit, const GridFilter& filter) {
  std::vector<int> ns, ms;
  std::vector<CapacityKind> caps;
  if (which == "many") {
    ns = {100, 1000, 10000, 100000};
    ms = {2, 10};
    caps = {CapacityKind::Similar, CapacityKind::Dissimilar};
  } else if (which == "few") {
    ns = {20, 30, 40};
    ms = {5, 10};
    caps = {CapacityKind::Similar, CapacityKind::Dissimilar};
  } else {
    std::fprintf(stderr, "--grid must be many or few\n");
    return 2;
  }
  // wall seconds as the solver reports them, and process CPU seconds (steadier on a busy machine)
  std::printf("%-6s %-4s %7s %3s  %10s %10s  %10s %10s  %8s %12s\n", "class", "cap", "n", "m",
              "median_s", "max_s", "med_cpu_s", "max_cpu_s", "optimal", "max_nodes");
  std::vector<double> all, all_cpu;
  int unproven = 0;
  for (InstanceClass cls : kClasses) {
    for (CapacityKind cap : caps) {
      for (int n : ns) {
        for (int m : ms) {
          if (!filter.cls.empty() && filter.cls != dta::solvers::to_string(cls)) continue;
          if (!filter.cap.empty() && filter.cap != dta::solvers::to_string(cap)) continue;
          if ((filter.n > 0 && filter.n != n) || (filter.m > 0 && filter.m != m)) continue;
          std::vector<double> t, cpu;
          int optimal = 0;
          std::int64_t max_nodes = 0;
          for (int s = 1; s <= seeds; ++s) {
            const auto in = make(cls, cap, n, m, static_cast<std::uint64_t>(s));
            if (!filter.dump.empty()) {
              dta::solvers::write_mkp_file(
                  filter.dump + "/" + std::string(dta::solvers::to_string(cls)) + "-" +
                      std::string(dta::solvers::to_string(cap)) + "-" + std::to_string(n) + "-" +
                      std::to_string(m) + "-" + std::to_string(s) + ".mkp",
                  in);
            }
            dta::solvers::MkpOptions o;
            o.time_limit_seconds = time_limit;
            if (filter.lr_node >= 0) o.lagrangian_node_iterations = filter.lr_node;
            if (filter.lr_node_dw >= 0) o.lagrangian_node_iterations_dw = filter.lr_node_dw;
            if (filter.dw_rounds >= 0) o.dw_root_rounds = filter.dw_rounds;
            o.dw_fixing = filter.dw_fixing;
            o.dw_pricing = filter.dw_pricing;
            const std::clock_t c0 = std::clock();
            const auto r = dta::solvers::solve_mkp(in, o);
            cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
            t.push_back(r.seconds);
            all.push_back(r.seconds);
            all_cpu.push_back(cpu.back());
            optimal += r.status == dta::solvers::SolveStatus::Optimal ? 1 : 0;
            max_nodes = std::max(max_nodes, r.nodes);
            if (filter.verbose) {
              std::printf("  seed %d: value %lld bound %lld nodes %lld %.5f s%s\n", s,
                          static_cast<long long>(r.value), static_cast<long long>(r.upper_bound),
                          static_cast<long long>(r.nodes), r.seconds,
                          r.status == dta::solvers::SolveStatus::Optimal ? "" : " (not proven)");
            }
          }
          unproven += seeds - optimal;
          auto median = [](std::vector<double>& v) {
            std::sort(v.begin(), v.end());
            return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
          };
          const double med = median(t), med_cpu = median(cpu);
          std::printf("%-6s %-4s %7d %3d  %10.5f %10.5f  %10.5f %10.5f  %4d/%-3d %12lld\n",
                      std::string(dta::solvers::to_string(cls)).c_str(),
                      std::string(dta::solvers::to_string(cap)).c_str(), n, m, med, t.back(),
                      med_cpu, cpu.back(), optimal, seeds, static_cast<long long>(max_nodes));
          std::fflush(stdout);
        }
      }
    }
  }
  if (all.empty()) {
    std::fprintf(stderr, "mkp_benchmark: no cell of the %s grid matches --class, --cap, --n and --m\n",
                 which.c_str());
    return 2;
  }
  std::sort(all.begin(), all.end());
  std::sort(all_cpu.begin(), all_cpu.end());
  std::printf(
      "all %zu instances: median %.5f s, max %.5f s (wall); median %.5f s, max %.5f s "
      "(processor); not proven optimal: %d\n",
      all.size(), all[all.size() / 2], all.back(), all_cpu[all_cpu.size() / 2], all_cpu.back(),
      unproven);
  return 0;
}

}  // namespace

constexpr const char* kUsage =
    "mkp_benchmark: Google Benchmark cases (--benchmark_filter=Many|Few, the flags below), or\n"
    "a table of median and max times per cell over seeds (--grid=...):\n"
    "  --grid=many|few      the many-items or the few-items grid\n"
    "  --seeds=K            seeds 1..K per cell (10 for many, 3 for few)\n"
    "  --time-limit=S       wall seconds per instance (60; 0: none)\n"
    "  --class=C --cap=sim|dis --n=N --m=M   only the cells that match\n"
    "  --lr-node=K          lagrangian iterations per node\n"
    "  --lr-node-dw=K       the same after a converged root column generation\n"
    "  --dw-rounds=K        root column generation rounds (0: off)\n"
    "  --no-dw-fixing       no reduced-cost fixing after it\n"
    "  --dw-pricing=auto|core|dp   how its pricing knapsacks are solved\n"
    "  --verbose            a line per instance\n"
    "  --dump=DIR           write every instance to DIR/CLASS-CAP-N-M-SEED.mkp\n";

// the integer of a flag's value, or exit 2 naming the flag
int int_flag(const char* flag, const char* value, int lowest) {
  char* end = nullptr;
  const long v = std::strtol(value, &end, 10);
  if (end == value || *end != '\0' || v < lowest || v > 1'000'000'000) {
    std::fprintf(stderr, "mkp_benchmark: %s must be an integer >= %d, got '%s'\n", flag, lowest, value);
    std::exit(2);
  }
  return static_cast<int>(v);
}

int main(int argc, char** argv) {
  std::string grid;
  int seeds = 0;
  double time_limit = 60.0;
  std::vector<char*> rest;
  GridFilter filter;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--class=", 8) == 0) {
      filter.cls = argv[i] + 8;
    } else if (std::strncmp(argv[i], "--cap=", 6) == 0) {
      filter.cap = argv[i] + 6;
    } else if (std::strncmp(argv[i], "--n=", 4) == 0) {
      filter.n = int_flag("--n", argv[i] + 4, 1);
    } else if (std::strncmp(argv[i], "--m=", 4) == 0) {
      filter.m = int_flag("--m", argv[i] + 4, 1);
    } else if (std::strncmp(argv[i], "--lr-node=", 10) == 0) {
      filter.lr_node = int_flag("--lr-node", argv[i] + 10, 0);
    } else if (std::strncmp(argv[i], "--lr-node-dw=", 13) == 0) {
      filter.lr_node_dw = int_flag("--lr-node-dw", argv[i] + 13, 0);
    } else if (std::strncmp(argv[i], "--dw-rounds=", 12) == 0) {
      filter.dw_rounds = int_flag("--dw-rounds", argv[i] + 12, 0);
    } else if (std::strcmp(argv[i], "--no-dw-fixing") == 0) {
      filter.dw_fixing = false;
    } else if (std::strncmp(argv[i], "--dw-pricing=", 13) == 0) {
      const std::string v = argv[i] + 13;
      if (v == "auto") {
        filter.dw_pricing = dta::solvers::DwPricing::Auto;
      } else if (v == "core") {
        filter.dw_pricing = dta::solvers::DwPricing::Core;
      } else if (v == "dp") {
        filter.dw_pricing = dta::solvers::DwPricing::Dp;
      } else {
        std::fprintf(stderr, "--dw-pricing must be auto, core or dp, got '%s'\n", v.c_str());
        return 2;
      }
    } else if (std::strncmp(argv[i], "--dump=", 7) == 0) {
      filter.dump = argv[i] + 7;
    } else if (std::strcmp(argv[i], "--verbose") == 0) {
      filter.verbose = true;
    } else if (std::strncmp(argv[i], "--grid=", 7) == 0) {
      grid = argv[i] + 7;
    } else if (std::strncmp(argv[i], "--seeds=", 8) == 0) {
      seeds = int_flag("--seeds", argv[i] + 8, 1);
    } else if (std::strncmp(argv[i], "--time-limit=", 13) == 0) {
      char* end = nullptr;
      time_limit = std::strtod(argv[i] + 13, &end);
      if (end == argv[i] + 13 || *end != '\0' || !(time_limit >= 0.0) || time_limit > 1e9) {
        std::fprintf(stderr, "mkp_benchmark: --time-limit must be a number of seconds >= 0, got '%s'\n",
                     argv[i] + 13);
        return 2;
      }
    } else if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      rest.push_back(argv[i]);
    } else {
      rest.push_back(argv[i]);
    }
  }
  if (!grid.empty() && grid != "many" && grid != "few") {
    std::fprintf(stderr, "mkp_benchmark: --grid must be many or few, got '%s'\n", grid.c_str());
    return 2;
  }
  if (!grid.empty())
    return run_grid(grid, seeds > 0 ? seeds : (grid == "many" ? 10 : 3), time_limit, filter);
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
