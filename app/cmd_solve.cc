// `dta solve kp|mkp|lap FILE` and `dta instance generate`: the pure solvers on instance files.
// One function per problem (solve_kp, solve_mkp, solve_lap).
#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <string>

#include "app/commands.h"
#include "model/error.h"
#include "model/file_io.h"
#include "solvers/assignment_io.h"
#include "solvers/instance_generator.h"
#include "solvers/instance_io.h"
#include "solvers/result_format.h"

namespace dta::app {

namespace {

// flags shared by every `dta solve` problem
struct SolveFlags {
  std::string file;              // instance file
  double time_limit = 0.0;       // --time-limit, seconds (0: none)
  std::int64_t node_limit = 0;   // --node-limit (0: none)
  std::string format = "text";   // --format text|json
};

// true for json, false for text
bool parse_format(const std::string& name) {
  if (name == "text" || name == "json") return name == "json";
  throw Error("--format: expected text or json, got '" + name + "'");
}

// 0-1 knapsack: the core algorithm
void solve_kp(const SolveFlags& flags) {
  const bool json = parse_format(flags.format);
  const solvers::KnapsackInstance kp = solvers::read_knapsack_file(flags.file);
  solvers::KnapsackOptions options;
  options.node_limit = flags.node_limit;
  options.time_limit_seconds = flags.time_limit;
  std::cout << solvers::format_knapsack_result(solvers::solve_knapsack(kp, options), json);
}

// 0-1 multiple knapsack with restrictions: the MKP branch and bound
void solve_mkp_file(const SolveFlags& flags) {
  const bool json = parse_format(flags.format);
  const solvers::MkpInstance mkp = solvers::read_mkp_file(flags.file);
  solvers::MkpOptions options;
  options.node_limit = flags.node_limit;
  options.time_limit_seconds = flags.time_limit;
  std::cout << solvers::format_mkp_result(solvers::solve_mkp(mkp, options), json);
}

// linear assignment: value and bound (the certified dual objective) are reals; no limits
struct LapFlags {
  std::string file;            // instance file
  bool maximize = false;       // --maximize
  std::string format = "text"; // --format text|json
};

void solve_lap(const LapFlags& flags) {
  const bool json = parse_format(flags.format);
  solvers::AssignmentInstance lap = solvers::read_assignment_file(flags.file);
  lap.maximize = flags.maximize;
  std::cout << solvers::format_assignment_result(solvers::solve_assignment(lap), json);
}

void add_lap_problem(CLI::App& solve) {
  auto flags = std::make_shared<LapFlags>();
  CLI::App* cmd = solve.add_subcommand("lap", "linear assignment, rectangular, forbidden pairs (Jonker-Volgenant)");
  cmd->add_option("FILE", flags->file, "instance file (format: docs/solvers.md#instance-files)")->required();
  cmd->add_flag("--maximize", flags->maximize, "maximise the total instead of minimising it");
  cmd->add_option("--format", flags->format, "output: text or json")->check(CLI::IsMember({"text", "json"}));
  cmd->callback([flags] { solve_lap(*flags); });
}

// registers `dta solve <problem> FILE [limits] [--format]` with its solver
void add_problem(CLI::App& solve, const std::string& name, const std::string& help,
                 void (*run)(const SolveFlags&)) {
  auto flags = std::make_shared<SolveFlags>();
  CLI::App* cmd = solve.add_subcommand(name, help);
  cmd->add_option("FILE", flags->file, "instance file (format: docs/solvers.md#instance-files)")->required();
  cmd->add_option("--time-limit", flags->time_limit, "stop after this many seconds (0: no limit)")
      ->check(CLI::Range(0.0, 1e12));
  cmd->add_option("--node-limit", flags->node_limit, "stop after this many nodes / states (0: no limit)")
      ->check(CLI::Range(0.0, 1e12));
  cmd->add_option("--format", flags->format, "output: text or json")->check(CLI::IsMember({"text", "json"}));
  cmd->callback([flags, run] { run(*flags); });
}

// flags of `dta instance generate`: the names, and the generator's numbers in place
struct GenerateFlags {
  solvers::InstanceFileSpec spec;
  std::string out;  // empty: standard output
};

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
  solvers::InstanceFileSpec& s = flags->spec;
  solvers::GeneratorOptions& g = s.options;
  CLI::App* gen = instance->add_subcommand("generate", "random instance of a standard class (docs/solvers.md#using-them)");
  gen->add_option("--problem", s.problem, "kp, mkp or lap")->check(CLI::IsMember({"kp", "mkp", "lap"}));
  gen->add_option("--class", s.instance_class, solvers::instance_class_names());
  gen->add_option("--capacities", s.capacities, solvers::capacity_kind_names() + " (mkp)");
  // the readers' limits: every generated file reads back
  gen->add_option("--n", g.n, "items (lap: rows), at most 10^8 (lap: 10^6)")
      ->check(CLI::Range(std::int64_t{1}, solvers::kMaxFileItems));
  gen->add_option("--m", g.m, "knapsacks (1 for kp), at most 10^6 (lap: columns)")
      ->check(CLI::Range(std::int64_t{1}, solvers::kMaxFileKnapsacks));
  gen->add_option("--range", g.range, "R: weights and profits in about [10, R] (lap: integer costs in [0, R)), R in [10, 10^12]")
      ->check(CLI::Range(std::int64_t{10}, std::int64_t{1'000'000'000'000}));
  gen->add_option("--allow-probability", g.allow_probability,
                  "mkp: probability that an item may use a knapsack (1: no restrictions)");
  gen->add_option("--costs", s.costs, "lap: int (in [0, R)) or real (in [0, 1))")->check(CLI::IsMember({"int", "real"}));
  gen->add_option("--seed", g.seed, "random seed");
  gen->add_option("--out", flags->out, "output file (default: standard output)");
  gen->callback([flags] {
    const std::string text = solvers::generate_instance_text(flags->spec);
    if (flags->out.empty()) std::cout << text;
    else write_file_atomically(flags->out, text);
  });
}

}  // namespace dta::app
