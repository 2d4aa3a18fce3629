// `dta solve kp|mkp|lap FILE` and `dta instance generate`: the pure solvers on instance files.
// One function per problem (solve_kp, solve_mkp, solve_lap).
#include <CLI/CLI.hpp>

#include <array>
#include <charconv>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "app/commands.h"
#include "model/error.h"
#include "model/generator.h"
#include "solvers/assignment.h"
#include "solvers/assignment_io.h"
#include "solvers/instance_generator.h"
#include "solvers/instance_io.h"
#include "solvers/knapsack.h"
#include "solvers/mkp.h"

namespace dta::app {

namespace {

using solvers::SolveStatus;

enum class Format { Text, Json };

// flags shared by every `dta solve` problem
struct SolveFlags {
  std::string file;              // instance file
  double time_limit = 0.0;       // --time-limit, seconds (0: none)
  std::int64_t node_limit = 0;   // --node-limit (0: none)
  std::string format = "text";   // --format text|json
};

Format parse_format(const std::string& name) {
  if (name == "text") return Format::Text;
  if (name == "json") return Format::Json;
  throw Error("--format: expected text or json, got '" + name + "'");
}

// what every solve prints: status, value, bound, the solution, nodes, time
struct Report {
  std::string problem;
  SolveStatus status = SolveStatus::Optimal;
  std::int64_t value = 0;
  std::int64_t bound = 0;
  std::string solution_name;     // "selected" (item indices) or "assignment" (knapsack per item)
  std::vector<int> solution;
  std::int64_t nodes = 0;
  double seconds = 0.0;
};

void print(const Report& r, Format format) {
  if (format == Format::Json) {
    nlohmann::json j;
    j["problem"] = r.problem;
    j["status"] = std::string(solvers::to_string(r.status));
    j["value"] = r.value;
    j["bound"] = r.bound;
    j[r.solution_name] = r.solution;
    j["nodes"] = r.nodes;
    j["seconds"] = r.seconds;
    std::cout << j.dump(2) << "\n";
    return;
  }
  std::ostringstream out;
  out << "problem: " << r.problem << "\n"
      << "status: " << std::string(solvers::to_string(r.status)) << "\n"
      << "value: " << r.value << "\n"
      << "bound: " << r.bound << "\n"
      << r.solution_name << ":";
  for (int v : r.solution) out << ' ' << v;
  out << "\n"
      << "nodes: " << r.nodes << "\n";
  char time[64];
  std::snprintf(time, sizeof time, "time: %.6f s\n", r.seconds);
  out << time;
  std::cout << out.str();
}

// 0-1 knapsack: the core algorithm
void solve_kp(const SolveFlags& flags) {
  const Format format = parse_format(flags.format);
  const solvers::KnapsackInstance kp = solvers::read_knapsack_file(flags.file);
  solvers::KnapsackOptions options;
  options.node_limit = flags.node_limit;
  options.time_limit_seconds = flags.time_limit;
  const solvers::KnapsackResult r = solvers::solve_knapsack(kp, options);
  print({"kp", r.status, r.value, r.upper_bound, "selected", r.selected, r.nodes, r.seconds}, format);
}

// 0-1 multiple knapsack with restrictions: the MKP branch and bound
void solve_mkp_file(const SolveFlags& flags) {
  const Format format = parse_format(flags.format);
  const solvers::MkpInstance mkp = solvers::read_mkp_file(flags.file);
  solvers::MkpOptions options;
  options.node_limit = flags.node_limit;
  options.time_limit_seconds = flags.time_limit;
  const solvers::MkpResult r = solvers::solve_mkp(mkp, options);
  print({"mkp", r.status, r.value, r.upper_bound, "assignment", r.assignment, r.nodes, r.seconds}, format);
}

// linear assignment: value and bound (the certified dual objective) are reals; no limits
struct LapFlags {
  std::string file;            // instance file
  bool maximize = false;       // --maximize
  std::string format = "text"; // --format text|json
};

void solve_lap(const LapFlags& flags) {
  const Format format = parse_format(flags.format);
  solvers::AssignmentInstance lap = solvers::read_assignment_file(flags.file);
  lap.maximize = flags.maximize;
  const solvers::AssignmentResult r = solvers::solve_assignment(lap);
  // an assignment exists (proven optimal, or not certified); its bound holds in exact arithmetic
  const bool assigned = r.status != SolveStatus::Infeasible;
  const double dual = r.dual_bound;
  if (format == Format::Json) {
    nlohmann::json j;
    j["problem"] = "lap";
    j["status"] = std::string(solvers::to_string(r.status));
    j["value"] = assigned ? nlohmann::json(r.total_cost) : nlohmann::json(nullptr);
    j["bound"] = assigned ? nlohmann::json(dual) : nlohmann::json(nullptr);
    j["assignment"] = r.row_to_col;
    j["seconds"] = r.seconds;
    std::cout << j.dump(2) << "\n";
    return;
  }
  // shortest forms that read back to the same doubles
  auto shortest = [](double x) {
    char buffer[64];
    return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, x).ptr);
  };
  std::ostringstream out;
  out << "problem: lap\nstatus: " << std::string(solvers::to_string(r.status)) << "\n";
  if (assigned) {
    out << "value: " << shortest(r.total_cost) << "\nbound: " << shortest(dual) << "\nassignment:";
    for (int c : r.row_to_col) out << ' ' << c;
    out << "\n";
  }
  char time[64];
  std::snprintf(time, sizeof time, "time: %.6f s\n", r.seconds);
  out << time;
  std::cout << out.str();
}

void add_lap_problem(CLI::App& solve) {
  auto flags = std::make_shared<LapFlags>();
  CLI::App* cmd = solve.add_subcommand("lap", "linear assignment, rectangular, forbidden pairs (Jonker-Volgenant)");
  cmd->add_option("FILE", flags->file, "instance file (format: solvers/assignment_io.h)")->required();
  cmd->add_flag("--maximize", flags->maximize, "maximise the total instead of minimising it");
  cmd->add_option("--format", flags->format, "output: text or json")->check(CLI::IsMember({"text", "json"}));
  cmd->callback([flags] { solve_lap(*flags); });
}

// registers `dta solve <problem> FILE [limits] [--format]` with its solver
void add_problem(CLI::App& solve, const std::string& name, const std::string& help,
                 void (*run)(const SolveFlags&)) {
  auto flags = std::make_shared<SolveFlags>();
  CLI::App* cmd = solve.add_subcommand(name, help);
  cmd->add_option("FILE", flags->file, "instance file (format: solvers/instance_io.h)")->required();
  cmd->add_option("--time-limit", flags->time_limit, "stop after this many seconds (0: no limit)")
      ->check(CLI::Range(0.0, 1e12));
  cmd->add_option("--node-limit", flags->node_limit, "stop after this many nodes / states (0: no limit)")
      ->check(CLI::Range(0.0, 1e12));
  cmd->add_option("--format", flags->format, "output: text or json")->check(CLI::IsMember({"text", "json"}));
  cmd->callback([flags, run] { run(*flags); });
}

// flags of `dta instance generate`
struct GenerateFlags {
  std::string problem = "kp";
  std::string instance_class = "unc";
  std::string capacities = "sim";
  int n = 100;
  int m = 1;
  std::int64_t range = 1000;
  double allow_probability = 1.0;
  std::uint64_t seed = 1;
  std::string costs = "int";  // lap: int (in [0, R)) or real (in [0, 1))
  std::string out;  // empty: standard output
};

void generate(const GenerateFlags& f) {
  solvers::GeneratorOptions g;
  const auto c = solvers::parse_instance_class(f.instance_class);
  if (!c) throw Error("--class: expected " + solvers::instance_class_names() + ", got '" + f.instance_class + "'");
  const auto k = solvers::parse_capacity_kind(f.capacities);
  if (!k) throw Error("--capacities: expected " + solvers::capacity_kind_names() + ", got '" + f.capacities + "'");
  g.instance_class = *c;
  g.capacities = *k;
  g.n = f.n;
  g.m = f.m;
  g.range = f.range;
  g.allow_probability = f.allow_probability;
  g.seed = f.seed;
  // the total weight, about n (R + 10), must stay far inside 64-bit integers
  if (static_cast<double>(f.n) * static_cast<double>(f.range + 10) > 1e17) {
    throw Error("--n, --range: n * (R + 10) must be at most 10^17, got n = " + std::to_string(f.n) + ", R = " +
                std::to_string(f.range));
  }
  // each problem: generate, then write to the file (temporary name, then rename) or standard output
  std::ostringstream text;
  if (f.problem == "kp") {
    if (f.allow_probability < 1.0) throw Error("--allow-probability: restrictions need --problem mkp");
    const solvers::KnapsackInstance kp = solvers::generate_knapsack(g);
    solvers::write_knapsack(text, kp);
  } else if (f.problem == "mkp") {
    if (f.allow_probability < 1.0 && static_cast<long long>(f.n) * f.m > solvers::kMaxFileAllowEntries) {
      throw Error("--n, --m: restrictions (--allow-probability below 1) on " + std::to_string(static_cast<long long>(f.n) * f.m) +
                  " pairs exceed the " + std::to_string(solvers::kMaxFileAllowEntries) + " entries a file may list");
    }
    const solvers::MkpInstance mkp = solvers::generate_mkp(g);
    solvers::write_mkp(text, mkp);
  } else if (f.problem == "lap") {
    if (f.costs != "int" && f.costs != "real") throw Error("--costs: expected int or real, got '" + f.costs + "'");
    if (static_cast<long long>(f.n) * f.m > solvers::kMaxFileCells || f.n > solvers::kMaxFileSide) {
      throw Error("--n, --m: a lap instance has at most " + std::to_string(solvers::kMaxFileSide) + " rows and " +
                  std::to_string(solvers::kMaxFileCells) + " cells (rows x columns), got " + std::to_string(f.n) + " x " +
                  std::to_string(f.m));
    }
    g.real_costs = f.costs == "real";
    const solvers::AssignmentInstance lap = solvers::generate_assignment(g);
    solvers::write_assignment(text, lap);
  } else {
    throw Error("--problem: expected kp, mkp or lap, got '" + f.problem + "'");
  }
  if (f.out.empty()) std::cout << text.str();
  else write_file_atomically(f.out, text.str());
}

}  // namespace

void add_solve_commands(CLI::App& root, const GlobalOptions& /*global*/) {
  CLI::App* solve = root.add_subcommand("solve", "solve a knapsack, multiple knapsack or assignment instance file");
  solve->require_subcommand(1);
  add_problem(*solve, "kp", "0-1 knapsack (expanding-core algorithm)", solve_kp);
  add_problem(*solve, "mkp", "0-1 multiple knapsack with restrictions (branch and bound)", solve_mkp_file);
  add_lap_problem(*solve);

  CLI::App* instance = root.add_subcommand("instance", "instance files of the pure solvers");
  instance->require_subcommand(1);
  auto flags = std::make_shared<GenerateFlags>();
  CLI::App* gen = instance->add_subcommand("generate", "random instance of a standard class (solvers/instance_generator.h)");
  gen->add_option("--problem", flags->problem, "kp, mkp or lap")->check(CLI::IsMember({"kp", "mkp", "lap"}));
  gen->add_option("--class", flags->instance_class, solvers::instance_class_names());
  gen->add_option("--capacities", flags->capacities, solvers::capacity_kind_names() + " (mkp)");
  // the readers' limits: every generated file reads back
  gen->add_option("--n", flags->n, "items (lap: rows), at most 10^8 (lap: 10^6)")
      ->check(CLI::Range(std::int64_t{1}, solvers::kMaxFileItems));
  gen->add_option("--m", flags->m, "knapsacks (1 for kp), at most 10^6 (lap: columns)")
      ->check(CLI::Range(std::int64_t{1}, solvers::kMaxFileKnapsacks));
  gen->add_option("--range", flags->range, "R: weights and profits in about [10, R] (lap: integer costs in [0, R)), R in [10, 10^12]")
      ->check(CLI::Range(std::int64_t{10}, std::int64_t{1'000'000'000'000}));
  gen->add_option("--allow-probability", flags->allow_probability,
                  "mkp: probability that an item may use a knapsack (1: no restrictions)");
  gen->add_option("--costs", flags->costs, "lap: int (in [0, R)) or real (in [0, 1))")->check(CLI::IsMember({"int", "real"}));
  gen->add_option("--seed", flags->seed, "random seed");
  gen->add_option("--out", flags->out, "output file (default: standard output)");
  gen->callback([flags] { generate(*flags); });
}

}  // namespace dta::app
