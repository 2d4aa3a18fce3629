#include "benchmarks/gap_runner.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "model/error.h"
#include "model/file_io.h"
#include "model/lists.h"
#include "model/progress.h"
#include "model/random.h"
#include "model/seed_streams.h"
#include "oracle/oracles.h"
#include "sim/parallel.h"

namespace dta {

namespace {

// one scenario of the study, before it is run
struct GapJob {
  GapRow row;
  std::string file;  // empty: generate
  ScenarioKey key;
  std::uint64_t seed = 0;
};

// the study's scenarios in output order: the files as given, or the generator's keys
std::vector<GapJob> gap_jobs(const GapStudySpec& spec) {
  std::vector<GapJob> jobs;
  if (!spec.files.empty()) {
    if (spec.generate) throw Error("gap: give scenario files or --family, not both");
    for (std::size_t i = 0; i < spec.files.size(); ++i) {
      GapJob j;
      j.file = spec.files[i];
      j.row.name = std::filesystem::path(j.file).filename().string();
      j.row.family = "file";
      j.row.index = static_cast<int>(i);
      jobs.push_back(j);
    }
    return jobs;
  }
  if (!spec.generate) throw Error("gap: give scenario files or --family F (BOMB, ANY, MULTI, ...)");
  const GeneratorOptions& g = *spec.generate;
  g.validate();
  for (const ScenarioKey& k : scenario_keys(g)) {
    GapJob j;
    j.key = k;
    j.seed = scenario_seed(k, g.seed);
    j.row.name = scenario_file_name(k, g.seed);
    j.row.family = g.family.name();
    j.row.tasks = k.tasks;
    j.row.robots = k.robots;
    j.row.index = k.index;
    j.row.central = g.family.central;
    jobs.push_back(j);
  }
  return jobs;
}

}  // namespace

AllocatorColumn parse_column(const std::string& name) {
  if (name.rfind("ks-", 0) == 0) return {AllocatorKind::Knapsack, parse_oracle(name.substr(3))};
  const AllocatorKind k = parse_allocator(name);
  if (k == AllocatorKind::Knapsack) return {k, OracleKind::FirstFit};
  return {k, std::nullopt};
}

SimSetup oracle_setting_of(const OracleFlags& f, std::ostream& err) {
  SimSetup s = read_sim_setup(f.setting, err);
  s.options.validate();
  return s;
}

OracleOptions oracle_options_of(const OracleFlags& f, const SimOptions& setting) {
  OracleOptions o;
  o.model.profit = parse_profit_kind(f.profit);
  o.model.endurance = setting.endurance;
  o.default_speed = setting.default_speed;
  o.model.resolution = f.resolution;
  o.exact.node_limit = f.node_limit;
  o.exact.time_limit_seconds = f.time_limit;
  o.exact.lagrangian_iterations = f.lagrangian_iterations;
  o.exact.integer_iterations = f.integer_iterations;
  o.exact.mkp.node_limit = f.mkp_node_limit;
  o.exact.mkp.time_limit_seconds = f.time_limit;
  o.route.max_tasks = f.route_tasks;
  o.route.max_robots = f.route_robots;
  o.max_cycles = setting.max_cycles;
  o.validate();
  return o;
}

std::string format_oracle_plan(OracleKind kind, const OracleResult& r, const Scenario& s, ProfitKind profit,
                               bool json) {
  const std::string status = kind == OracleKind::FirstFit ? "heuristic" : std::string(solvers::to_string(r.status));
  std::ostringstream out;
  if (json) {
    out << "{\"oracle\": \"" << to_string(kind) << "\", \"profit\": \"" << to_string(profit)
        << "\", \"objective\": " << r.objective << ", \"status\": \"" << status << "\"";
    if (r.upper_bound) out << ", \"upper_bound\": " << *r.upper_bound;
    // plan[j] is the list of robots[j]; robots and tasks by their file ids
    out << ", \"nodes\": " << r.nodes << ", \"robots\": [";
    for (std::size_t j = 0; j < s.robots().size(); ++j) out << (j ? ", " : "") << s.robots()[j].label;
    out << "], \"plan\": [";
    for (std::size_t j = 0; j < r.plan.robots.size(); ++j) {
      out << (j ? ", " : "") << "[";
      for (std::size_t k = 0; k < r.plan.robots[j].size(); ++k) out << (k ? ", " : "") << s.task(r.plan.robots[j][k]).label;
      out << "]";
    }
    out << "]}\n";
    return out.str();
  }
  for (std::size_t j = 0; j < r.plan.robots.size(); ++j) {
    out << robot_name(s.robots()[j]) << ":";
    for (TaskId t : r.plan.robots[j]) out << " " << task_name(s.task(t));
    out << "\n";
  }
  out << "objective: " << r.objective << " (" << to_string(profit) << ", " << r.plan.task_count() << " of "
      << s.tasks().size() << " tasks)\n";
  out << "status: " << status;
  if (r.upper_bound) out << ", upper bound " << *r.upper_bound;
  if (kind == OracleKind::Exact) out << (r.solved_as_mkp ? ", solved as an MKP" : ", solved as a generalised assignment");
  out << ", nodes " << r.nodes << "\n";
  return out.str();
}

GapStudySpec gap_spec_of(const GapFlags& a, std::ostream& err) {
  GapStudySpec spec;
  std::ostream none(nullptr);
  const SimSetup setting = oracle_setting_of(a.model, a.quiet ? none : err);
  spec.sim = setting.options;
  spec.area = setting.area;
  spec.bounds.oracle = oracle_options_of(a.model, spec.sim);
  spec.bounds.mkp.node_limit = a.model.mkp_node_limit;
  spec.bounds.mkp.time_limit_seconds = a.model.time_limit;
  spec.bounds.lp = !a.no_lp;
  spec.allocators = split_names(a.allocators);
  spec.files = a.scenarios;
  spec.run_seed = a.run_seed;
  spec.threads = a.threads;
  spec.progress = !a.no_progress && !a.quiet;
  if (!a.family.empty()) {
    if (!a.scenarios.empty()) throw Error("gap: give scenario files or --family, not both");
    GeneratorOptions g;
    g.family = parse_capability_mode(a.family, a.central, spec.area);
    g.task_counts = parse_count_list(a.tasks, "--tasks");
    g.robot_counts = parse_count_list(a.robots, "--robots");
    g.count = a.count;
    g.seed = a.seed;
    spec.generate = g;
  }
  return spec;
}

namespace {

// the study of `jobs` (gap_jobs of `spec`), each scenario counted by `progress` as it ends
GapStudy run_gap_jobs(const GapStudySpec& spec, const CapabilityData& data, std::vector<GapJob> jobs,
                      ProgressMeter& progress) {
  spec.sim.validate();
  // the runs' utility function: KS's planners rank tasks by it in the runs, so the oracles of the
  // ks- columns and the bounds do too
  const UtilityFunction utility(spec.sim.utility, data);
  const BoundOptions& bo = spec.bounds;

  GapStudy study;
  study.profit = bo.oracle.model.profit;
  study.allocators = spec.allocators;
  if (study.allocators.empty()) throw Error("gap: --allocator is empty");
  std::vector<AllocatorColumn> columns;
  for (const std::string& n : study.allocators) columns.push_back(parse_column(n));

  // every row is a function of its job alone, so the thread count does not change the study
  parallel_for(jobs.size(), spec.threads, [&](std::size_t i) {
    GapJob& job = jobs[i];
    const Scenario s = job.file.empty() ? generate_scenario_from_seed(job.key, job.seed, data)
                                        : read_scenario_file(job.file, spec.area);
    GapRow& row = job.row;
    if (!job.file.empty()) {
      row.tasks = static_cast<int>(s.tasks().size());
      row.robots = static_cast<int>(s.robots().size());
    }
    for (const Task& t : s.tasks()) row.total += task_profit(study.profit, t.priority);
    row.bounds = compute_bounds(s, utility, bo);
    const std::uint64_t run_seed = spec.run_seed ? *spec.run_seed : derive_seed(job.seed, {seed_streams::kGap});
    for (const AllocatorColumn& c : columns) {
      if (c.kind == AllocatorKind::Knapsack && c.oracle == OracleKind::Route &&
          !route_oracle_applies(s, bo.oracle.route)) {
        row.achieved.push_back(std::nullopt);
        continue;
      }
      RunResult r;
      if (c.kind == AllocatorKind::Knapsack) {
        const OracleResult plan = make_oracle_plan(*c.oracle, s, utility, bo.oracle);
        if (*c.oracle == OracleKind::Exact) row.exact_proven = plan.status == solvers::SolveStatus::Optimal;
        r = run_with_plan(s, data, plan.plan, spec.sim, run_seed);
      } else {
        r = run(s, data, c.kind, spec.sim, run_seed);
      }
      row.achieved.push_back(completed_profit(r, study.profit));
    }
    progress.advance();
  });
  for (GapJob& j : jobs) study.rows.push_back(std::move(j.row));
  return study;
}

}  // namespace

GapStudy run_gap_study(const GapStudySpec& spec, const CapabilityData& data) {
  std::vector<GapJob> jobs = gap_jobs(spec);
  ProgressMeter progress("gap", "scenarios", jobs.size(), spec.progress);
  GapStudy study = run_gap_jobs(spec, data, std::move(jobs), progress);
  progress.finish();
  return study;
}

void check_gap_chain(const GapStudy& study) {
  for (const GapRow& r : study.rows) {
    const std::int64_t b = r.bounds.best();
    for (std::size_t a = 0; a < r.achieved.size(); ++a) {
      if (r.achieved[a] && *r.achieved[a] > b) {
        throw Error("gap: " + r.name + ": " + study.allocators[a] + " completed " + std::to_string(*r.achieved[a]) +
                    ", above the bound " + std::to_string(b) + " (" + r.bounds.best_name() + ")");
      }
    }
  }
}

void write_gap_outputs(const GapStudy& study, const std::string& out) {
  if (out.empty()) return;
  make_output_folder(out);
  const std::filesystem::path dir(out);
  write_file_atomically((dir / "gap.csv").string(), gap_csv(study));
  write_file_atomically((dir / "gap.json").string(), gap_json(study));
  write_file_atomically((dir / "gap.md").string(), gap_markdown(study));
}

void run_online_study(const GapStudySpec& spec, const CapabilityData& data, std::ostream& table,
                      const std::string& out) {
  // the same sets with robots placed at random and at the centre, on one progress line
  std::vector<GapStudySpec> parts;
  std::vector<std::vector<GapJob>> part_jobs;
  std::size_t scenarios = 0;
  for (bool central : {false, true}) {
    GapStudySpec s = spec;
    s.allocators = {"uf", "rs", "cnp", "ks-firstfit", "ks-exact"};
    if (s.generate) s.generate->family.central = central;
    part_jobs.push_back(gap_jobs(s));
    scenarios += part_jobs.back().size();
    parts.push_back(std::move(s));
  }
  ProgressMeter progress("hardness online", "scenarios", scenarios, spec.progress);
  GapStudy all;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    GapStudy part = run_gap_jobs(parts[p], data, std::move(part_jobs[p]), progress);
    check_gap_chain(part);
    all.allocators = part.allocators;
    all.profit = part.profit;
    for (GapRow& row : part.rows) all.rows.push_back(std::move(row));
  }
  progress.finish();
  std::vector<std::string> keys;
  for (const GapRow& row : all.rows) {
    char k[64];
    std::snprintf(k, sizeof k, "%s, %6.2f tasks/robot", row.central ? "central" : "random",
                  static_cast<double>(row.tasks) / row.robots);
    keys.push_back(k);
  }
  std::vector<GapGroup> groups = gaps_by(all, keys);
  std::stable_sort(groups.begin(), groups.end(), [](const GapGroup& x, const GapGroup& y) { return x.family < y.family; });
  table << "Mean gap against the best bound by start and tasks per robot (profit " << to_string(all.profit) << ")\n\n"
        << gap_table(all, groups, "start, load");
  if (!out.empty()) {
    make_output_folder(out);
    write_file_atomically((std::filesystem::path(out) / "online.csv").string(), gap_csv(all));
  }
}

}  // namespace dta
