// The column generation route bound (solvers/route_cg.h) on the scenarios `dta gap` generates,
// beside the bound-model MKP bound (docs/model.md#upper-bounds), per (tasks, robots) set: mean
// MKP bound, mean new bound, mean best plan, mean certificate gap (bound - plan) / bound, how
// many closed (bound == plan), and the time per scenario. Not a ctest; the table for
// docs/gaps.md (docs/model.md#route-bound-by-column-generation).
//
//   route_cg_study --family ANY --tasks 25,50,100 --robots 1,2,5,10 --count 3
//       [--central] [--seed 1] [--data DIR] [--label-limit N] [--time-limit S] [--ng N]
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "benchmarks/gap_runner.h"
#include "model/capability_data.h"
#include "model/error.h"
#include "model/generator.h"
#include "oracle/bounds.h"
#include "oracle/oracles.h"
#include "solvers/route_cg.h"

namespace {

std::string value_of(int argc, char** argv, int& i) {
  if (i + 1 >= argc) throw dta::Error(std::string(argv[i]) + " needs a value");
  return argv[++i];
}

long long number_of(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  long long v = 0;
  try {
    v = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || text.empty() || v < 0) {
    throw dta::Error(flag + " must be an integer >= 0, got '" + text + "'");
  }
  return v;
}

int run(int argc, char** argv) {
  dta::GapFlags flags;
  flags.tasks = "25,50,100";
  flags.robots = "1,2,5,10";
  flags.count = 3;
  flags.quiet = true;
  std::string data_dir = DTA_DATA_DIR;
  dta::solvers::RouteCgOptions cg;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--family") {
      flags.family = value_of(argc, argv, i);
    } else if (a == "--central") {
      flags.central = true;
    } else if (a == "--tasks") {
      flags.tasks = value_of(argc, argv, i);
    } else if (a == "--robots") {
      flags.robots = value_of(argc, argv, i);
    } else if (a == "--count") {
      flags.count = static_cast<int>(number_of(a, value_of(argc, argv, i)));
    } else if (a == "--seed") {
      flags.seed = static_cast<std::uint64_t>(number_of(a, value_of(argc, argv, i)));
    } else if (a == "--data") {
      data_dir = value_of(argc, argv, i);
    } else if (a == "--label-limit") {
      cg.label_limit = number_of(a, value_of(argc, argv, i));
    } else if (a == "--ng") {
      cg.ng_size = static_cast<int>(number_of(a, value_of(argc, argv, i)));
    } else if (a == "--time-limit") {
      const std::string t = value_of(argc, argv, i);
      try {
        cg.time_limit_seconds = std::stod(t);
      } catch (const std::exception&) {
        throw dta::Error("--time-limit must be a number of seconds, got '" + t + "'");
      }
    } else {
      throw dta::Error("unknown argument '" + a + "'");
    }
  }
  if (flags.family.empty()) throw dta::Error("--family is required (BOMB, ANY, MULTI, ...)");
  cg.validate();
  const dta::CapabilityData data = dta::CapabilityData::load(data_dir);
  std::ostream none(nullptr);
  dta::GapStudySpec spec = dta::gap_spec_of(flags, none);
  spec.bounds.lp = false;
  spec.bounds.matching = false;
  spec.bounds.route = false;
  const dta::UtilityFunction utility(spec.sim.utility, data);
  const dta::GeneratorOptions& g = *spec.generate;
  std::printf(
      "| tasks | robots | n | MKP bound | CG bound | plan | (bound-plan)/bound | closed | limit | "
      "mean s | max s |\n");
  std::printf("|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int tasks : g.task_counts) {
    for (int robots : g.robot_counts) {
      double mkp = 0, bound = 0, plan = 0, rel = 0, secs = 0, max_secs = 0;
      int closed = 0, limited = 0;
      for (int index = 0; index < g.count; ++index) {
        const dta::ScenarioKey key{g.family, tasks, robots, index};
        const dta::Scenario s =
            dta::generate_scenario_from_seed(key, dta::scenario_seed(key, g.seed), data);
        const dta::BoundReport b = dta::compute_bounds(s, utility, spec.bounds);
        const dta::solvers::RouteInstance ri =
            dta::route_model(s, utility, spec.bounds.oracle, dta::RouteSemantics::Relaxed);
        const dta::solvers::RouteCgResult r = dta::solvers::route_cg_bound(ri, cg);
        mkp += static_cast<double>(b.mkp);
        bound += static_cast<double>(r.bound);
        plan += static_cast<double>(r.plan_value);
        rel += r.bound > 0
                   ? static_cast<double>(r.bound - r.plan_value) / static_cast<double>(r.bound)
                   : 0.0;
        secs += r.seconds;
        max_secs = std::max(max_secs, r.seconds);
        closed += r.status == dta::solvers::RouteCgStatus::Proven ? 1 : 0;
        limited += r.status == dta::solvers::RouteCgStatus::Limit ? 1 : 0;
      }
      const double c = g.count;
      std::printf("| %d | %d | %d | %.2f | %.2f | %.2f | %.1f%% | %d | %d | %.2f | %.2f |\n", tasks,
                  robots, g.count, mkp / c, bound / c, plan / c, 100.0 * rel / c, closed, limited,
                  secs / c, max_secs);
      std::fflush(stdout);
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "route_cg_study: " << e.what() << "\n";
    return 2;
  }
}
