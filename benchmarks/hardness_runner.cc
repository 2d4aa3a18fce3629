#include "benchmarks/hardness_runner.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "model/error.h"
#include "model/file_io.h"
#include "model/generator.h"
#include "model/lists.h"
#include "model/progress.h"
#include "model/random.h"
#include "oracle/oracles.h"
#include "oracle/reduction.h"
#include "solvers/gap.h"
#include "solvers/instance_generator.h"
#include "solvers/instance_io.h"
#include "solvers/mkp.h"

namespace dta {

namespace {

// the seed of instance k of the cell (class, n, m)
std::uint64_t instance_seed(std::uint64_t seed, solvers::InstanceClass c, int n, int m, int k) {
  return derive_seed(seed, {static_cast<std::uint64_t>(c), static_cast<std::uint64_t>(n), static_cast<std::uint64_t>(m),
                            static_cast<std::uint64_t>(k)});
}

void write_csv(const std::string& out, const std::string& name, const std::string& text) {
  if (out.empty()) return;
  make_output_folder(out);
  write_file_atomically((std::filesystem::path(out) / name).string(), text);
}

// the solvers `dta hardness growth` measures
enum class GrowthSolver {
  Mkp,  // mkp: solvers::solve_mkp (bound and bound, bin completion)
  Gap,  // gap: solvers::solve_gap's own search on the same instance (no hand-off to solve_mkp)
};

GrowthSolver parse_growth_solver(const std::string& name) {
  if (name == "mkp") return GrowthSolver::Mkp;
  if (name == "gap") return GrowthSolver::Gap;
  throw Error("growth: unknown solver '" + name + "' (expected mkp or gap)");
}

// one solve of the growth study: how it ended and what it cost
struct GrowthSolve {
  solvers::SolveStatus status = solvers::SolveStatus::Optimal;
  std::int64_t value = 0;
  std::int64_t upper_bound = 0;
  std::int64_t nodes = 0;
  double seconds = 0.0;
};

GrowthSolve growth_solve(GrowthSolver solver, const solvers::MkpInstance& mkp, const GrowthStudySpec& a) {
  if (solver == GrowthSolver::Mkp) {
    solvers::MkpOptions o;
    o.node_limit = a.node_limit;
    o.time_limit_seconds = a.time_limit;
    const solvers::MkpResult r = solvers::solve_mkp(mkp, o);
    return {r.status, r.value, r.upper_bound, r.nodes, r.seconds};
  }
  solvers::GapOptions o;
  o.node_limit = a.node_limit;
  o.time_limit_seconds = a.time_limit;
  o.use_mkp = false;
  const solvers::GapResult r = solvers::solve_gap(solvers::mkp_to_gap(mkp), o);
  return {r.status, r.value, r.upper_bound, r.nodes, r.seconds};
}

}  // namespace

void run_reduction_file(const std::string& file, const std::string& scenario_out, const CapabilityData& data,
                        std::ostream& out) {
  const UtilityFunction utility(UtilityParams{}, data);
  const solvers::MkpInstance mkp = solvers::read_mkp_file(file);
  const ReducedScenario red = scenario_from_mkp(mkp);
  if (!scenario_out.empty()) {
    std::string caps;
    for (double x : red.options.model.capacities) caps += " " + std::to_string(static_cast<long long>(x));
    write_file_atomically(scenario_out, "# from " + file + "; capacities per robot:" + caps + "\n" +
                                            write_scenario(red.scenario, red.scenario.area()));
  }
  const OracleResult o = oracle_exact(red.scenario, utility, red.options);
  const solvers::MkpResult direct = solvers::solve_mkp(mkp);
  out << "mkp optimum: " << direct.value << " (" << std::string(solvers::to_string(direct.status)) << ")\n";
  out << "exact oracle on the scenario: " << o.objective * red.profit_unit << " ("
      << std::string(solvers::to_string(o.status)) << ", " << to_string(red.options.model.profit) << ")\n";
  if (o.objective * red.profit_unit != direct.value) throw Error("reduction: the values differ");
  out << "equal: yes\n";
}

void run_reduction_study(const ReductionStudySpec& a, const CapabilityData& data, std::ostream& table) {
  const UtilityFunction utility(UtilityParams{}, data);
  std::ostringstream csv;
  csv << "class,n,m,seed,mkp_value,oracle_value,equal,mkp_seconds,oracle_seconds\n";
  table << "| class | n | m | instances | equal | mean MKP optimum |\n|---|---:|---:|---:|---:|---:|\n";
  ProgressMeter progress("hardness reduce", "instances",
                         a.classes.size() * a.n.size() * a.m.size() * static_cast<std::size_t>(std::max(0, a.count)),
                         a.progress);
  int mismatches = 0;
  for (const std::string& cn : a.classes) {
    const solvers::InstanceClass c = solvers::instance_class_of_flag(cn, "--class");
    for (int n : a.n) {
      for (int m : a.m) {
        int equal = 0;
        double sum = 0.0;
        for (int k = 0; k < a.count; ++k) {
          solvers::GeneratorOptions g;
          g.instance_class = c;
          g.n = n;
          g.m = m;
          g.range = a.range;
          g.seed = instance_seed(a.seed, c, n, m, k);
          solvers::MkpInstance mkp = solvers::generate_mkp(g);
          Rng rng(g.seed);
          for (std::int64_t& p : mkp.profits) {
            p = a.priority ? task_profit(ProfitKind::Priority, 1 + static_cast<int>(rng.uniform_int(5))) : 1;
          }
          const ReducedScenario red = scenario_from_mkp(mkp);
          const OracleResult o = oracle_exact(red.scenario, utility, red.options);
          const solvers::MkpResult d = solvers::solve_mkp(mkp);
          const bool same = o.objective * red.profit_unit == d.value && o.status == solvers::SolveStatus::Optimal &&
                            d.status == solvers::SolveStatus::Optimal;
          equal += same ? 1 : 0;
          mismatches += same ? 0 : 1;
          sum += static_cast<double>(d.value);
          csv << cn << ',' << n << ',' << m << ',' << g.seed << ',' << d.value << ',' << o.objective * red.profit_unit
              << ',' << (same ? 1 : 0) << ',' << d.seconds << ',' << o.seconds << '\n';
          progress.advance();
        }
        char mean[32];
        std::snprintf(mean, sizeof mean, "%.2f", a.count > 0 ? sum / a.count : 0.0);
        progress.clear();  // the row goes where the progress line was, on a shared terminal
        table << "| " << cn << " | " << n << " | " << m << " | " << a.count << " | " << equal << " | " << mean << " |\n";
      }
    }
  }
  progress.finish();
  write_csv(a.out, "reduction.csv", csv.str());
  if (mismatches > 0) {
    throw Error("reduction: " + std::to_string(mismatches) + " instances where the exact oracle and the MKP solver differ");
  }
  table << "every instance: the exact oracle on the scenario returned the MKP optimum\n";
}

void run_growth_study(const GrowthStudySpec& a, std::ostream& table) {
  if (a.node_limit < 0) throw Error("growth: --node-limit must be >= 0");
  if (!(a.time_limit >= 0.0)) throw Error("growth: --time-limit must be >= 0");
  std::ostringstream csv;
  csv << "solver,class,capacities,n,m,seed,status,value,upper_bound,nodes,seconds\n";
  table << "| solver | class | n | m | instances | proven | limit hit | mean nodes | median seconds | max seconds | "
           "mean gap to bound |\n"
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  const auto cap = solvers::parse_capacity_kind(a.capacities);
  if (!cap) throw Error("unknown capacities '" + a.capacities + "' (expected " + solvers::capacity_kind_names() + ")");
  std::vector<GrowthSolver> solver_list;
  for (const std::string& sn : a.solvers) solver_list.push_back(parse_growth_solver(sn));
  if (solver_list.empty()) throw Error("growth: --solver is empty");
  ProgressMeter progress("hardness growth", "solves",
                         solver_list.size() * a.classes.size() * a.n.size() * a.m.size() *
                             static_cast<std::size_t>(std::max(0, a.count)),
                         a.progress);
  for (GrowthSolver solver : solver_list) {
    const char* sname = solver == GrowthSolver::Mkp ? "mkp" : "gap";
    for (const std::string& cn : a.classes) {
      const solvers::InstanceClass c = solvers::instance_class_of_flag(cn, "--class");
      for (int n : a.n) {
        for (int m : a.m) {
          std::vector<double> secs;
          double nodes = 0.0, gap = 0.0;
          int proven = 0;
          for (int k = 0; k < a.count; ++k) {
            solvers::GeneratorOptions g;
            g.instance_class = c;
            g.capacities = *cap;
            g.n = n;
            g.m = m;
            g.range = a.range;
            g.seed = instance_seed(a.seed, c, n, m, k);
            solvers::MkpInstance mkp;
            try {
              mkp = solvers::generate_mkp(g);
            } catch (const Error&) {
              // no instance of this shape exists for the generator (too few items per knapsack)
              progress.skip(static_cast<std::size_t>(a.count - k));
              break;
            }
            const GrowthSolve r = growth_solve(solver, mkp, a);
            secs.push_back(r.seconds);
            nodes += static_cast<double>(r.nodes);
            proven += r.status == solvers::SolveStatus::Optimal ? 1 : 0;
            gap += r.upper_bound > 0 ? static_cast<double>(r.upper_bound - r.value) / static_cast<double>(r.upper_bound) : 0.0;
            csv << sname << ',' << cn << ',' << a.capacities << ',' << n << ',' << m << ',' << g.seed << ','
                << std::string(solvers::to_string(r.status)) << ',' << r.value << ',' << r.upper_bound << ',' << r.nodes
                << ',' << r.seconds << '\n';
            progress.advance();
          }
          progress.clear();  // the row goes where the progress line was, on a shared terminal
          if (secs.empty()) {
            table << "| " << sname << " | " << cn << " | " << n << " | " << m
                  << " | 0 | - | - | - | - | - | - |  (the generator has no instance)\n";
            continue;
          }
          std::sort(secs.begin(), secs.end());
          const double count = static_cast<double>(secs.size());
          char line[200];
          std::snprintf(line, sizeof line, " %d | %d | %.0f | %.4f | %.4f | %.2f%% |", proven,
                        static_cast<int>(secs.size()) - proven, nodes / count, secs[secs.size() / 2], secs.back(),
                        100.0 * gap / count);
          // flushed: a long study shows each cell as it ends
          table << "| " << sname << " | " << cn << " | " << n << " | " << m << " | " << secs.size() << " |" << line
                << std::endl;
        }
      }
    }
  }
  progress.finish();
  write_csv(a.out, "growth.csv", csv.str());
}

void run_reduction_command(const ReductionFlags& a, const CapabilityData& data, std::ostream& out) {
  if (!a.file.empty()) {
    run_reduction_file(a.file, a.write_scenario, data, out);
    return;
  }
  ReductionStudySpec s;
  s.priority = parse_profit_kind(a.profit) == ProfitKind::Priority;
  s.classes = split_names(a.classes);
  s.n = parse_count_list(a.n, "--n");
  s.m = parse_count_list(a.m, "--m");
  s.count = a.count;
  s.seed = a.seed;
  s.range = a.range;
  s.out = a.out;
  s.progress = !a.no_progress && !a.quiet;
  run_reduction_study(s, data, out);
}

void run_growth_command(const GrowthFlags& a, std::ostream& table) {
  GrowthStudySpec s;
  s.solvers = split_names(a.solvers);
  s.classes = split_names(a.classes);
  s.capacities = a.capacities;
  s.n = parse_count_list(a.n, "--n");
  s.m = parse_count_list(a.m, "--m");
  s.count = a.count;
  s.seed = a.seed;
  s.range = a.range;
  s.node_limit = a.node_limit;
  s.time_limit = a.time_limit;
  s.out = a.out;
  s.progress = !a.no_progress && !a.quiet;
  run_growth_study(s, table);
}

}  // namespace dta
