// `dta run`, `dta verify`, `dta utility`: the simulator from the command line (docs/model.md#simulation, #metrics, #verification-scenarios).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/allocator_flags.h"
#include "app/cli_util.h"
#include "app/commands.h"
#include "benchmarks/run_batch.h"
#include "model/capability_data.h"
#include "model/config.h"
#include "model/error.h"
#include "model/generator.h"
#include "model/scenario.h"
#include "sim/run.h"
#include "sim/simulation.h"
#include "sim/verification.h"

namespace dta::app {

namespace {

// "%.12g": the numbers of the utility table
std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read the file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// writes to a temporary name beside the file, then renames it over the file (a device such as
// /dev/stdout is written in place)
void write_atomically(const std::string& path, const std::string& text) { write_file_atomically(path, text); }

// the simulator flags shared by the three commands; a config file sets defaults, flags win
struct SimFlags {
  std::string config;
  std::optional<int> max_cycles;
  std::optional<double> message_loss;
  bool private_transmissions = false;
  bool normalize_weights = false;
  bool no_early_stop = false;
  AllocatorFlags allocator;           // communication range and every allocator's own options
};

void add_sim_flags(CLI::App* cmd, SimFlags& f) {
  cmd->add_option("--config", f.config, "a study configuration file (weights, components, speed, endurance, cycles, area)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--max-cycles", f.max_cycles, "cycles to simulate (default 10000)");
  cmd->add_option("--message-loss", f.message_loss, "probability that one delivery is dropped, in [0, 1)");
  cmd->add_flag("--private-transmissions", f.private_transmissions,
                "a task transmitted to a robot stays with it (default: it relays it)");
  cmd->add_flag("--normalize-weights", f.normalize_weights, "scale configured weights to sum to 1");
  cmd->add_flag("--no-early-stop", f.no_early_stop, "simulate every cycle to the horizon");
  add_allocator_flags(cmd, f.allocator);
}

struct Setup {
  SimOptions options;
  Area area;
  std::vector<std::string> allocators_from_config;  // names (empty: none given)
  std::vector<std::string> scenarios_from_config;   // resolved paths
};

Setup make_setup(const SimFlags& f) {
  Setup s;
  if (!f.config.empty()) {
    const StudyConfig cfg = read_config_file(f.config, ConfigOptions{f.normalize_weights});
    s.options.utility = cfg.utility;
    s.options.default_speed = cfg.default_speed;
    s.options.endurance = cfg.endurance;
    s.options.max_cycles = cfg.max_cycles;
    s.area = cfg.area;
    for (const Located& a : cfg.allocators) {
      try {
        parse_allocator(a.value);
      } catch (const Error& e) {
        throw Error(a.where + ": " + e.what());
      }
      s.allocators_from_config.push_back(a.value);
    }
    const std::filesystem::path base = std::filesystem::path(f.config).parent_path();
    for (const std::string& file : cfg.scenario_files) s.scenarios_from_config.push_back((base / file).string());
    if (!cfg.ignored_keys.empty()) {
      std::string keys;
      for (const std::string& k : cfg.ignored_keys) keys += (keys.empty() ? "" : ", ") + k;
      std::cerr << "dta: note: " << f.config << ": ignored keys with no meaning here: " << keys << "\n";
    }
  }
  if (f.max_cycles) s.options.max_cycles = *f.max_cycles;
  if (f.message_loss) s.options.message_loss = *f.message_loss;
  if (f.private_transmissions) s.options.transmitted_private = true;
  if (f.no_early_stop) s.options.early_stop = false;
  apply_allocator_flags(f.allocator, s.options);
  s.options.validate();
  return s;
}

// ---------------------------------------------------------------------------------------------
// dta run

struct RunFlags {
  std::vector<std::string> scenarios;
  std::string allocators;
  std::uint64_t seed = 1;
  int threads = 1;
  std::string format = "csv";
  std::string out;
  std::string trace;
  SimFlags sim;
};

void do_run(const RunFlags& f, const GlobalOptions& global) {
  if (f.format != "csv" && f.format != "json") throw Error("--format must be csv or json, not '" + f.format + "'");
  const Setup setup = make_setup(f.sim);
  RunBatchSpec spec;
  spec.files = f.scenarios.empty() ? setup.scenarios_from_config : f.scenarios;
  if (spec.files.empty()) throw Error("no scenario: name scenario files, or a --config with ScenarioFileName.N keys");
  if (!f.allocators.empty()) {
    spec.allocators = parse_allocator_list(f.allocators);
  } else if (!setup.allocators_from_config.empty()) {
    for (const std::string& a : setup.allocators_from_config) spec.allocators.push_back(parse_allocator(a));
  } else {
    spec.allocators.assign(kAllAllocators.begin(), kAllAllocators.end());
  }
  const CapabilityData data = load_data(global);
  spec.area = setup.area;
  spec.options = setup.options;
  spec.seed = f.seed;
  spec.threads = f.threads;
  spec.json = f.format == "json";
  spec.trace = !f.trace.empty();
  const RunBatchOutput out = run_batch(spec, data);
  if (f.out.empty()) {
    std::cout << out.results;
  } else {
    write_atomically(f.out, out.results);
  }
  if (spec.trace) write_atomically(f.trace, out.trace);
}

// ---------------------------------------------------------------------------------------------
// dta verify

struct VerifyFlags {
  std::string dir;
  SimFlags sim;
};

void do_verify(const VerifyFlags& f, const GlobalOptions& global) {
  const Setup setup = make_setup(f.sim);
  const std::string dir = f.dir.empty() ? data_dir(global) + "/verification" : f.dir;
  const CapabilityData data = load_data(global);
  int failed = 0;
  for (const std::string& name : verification_names()) {
    const std::string path = dir + "/" + name + ".txt";
    try {
      const std::string text = read_text(path);
      const Scenario scenario = parse_scenario(text, path, setup.area);
      const VerificationResult v = check_verification(scenario, parse_expectations(text, path), data, setup.options);
      if (v.pass) {
        std::cout << "PASS " << name << "\n";
      } else {
        ++failed;
        std::cout << "FAIL " << name;
        for (const std::string& why : v.failures) std::cout << ": " << why;
        std::cout << "\n";
      }
    } catch (const Error& e) {
      ++failed;
      std::cout << "FAIL " << name << ": " << e.what() << "\n";
    }
  }
  std::cout.flush();
  if (failed > 0) {
    throw Error(std::to_string(failed) + " of " + std::to_string(verification_names().size()) +
                " verification scenarios failed");
  }
}

// ---------------------------------------------------------------------------------------------
// dta utility

struct UtilityFlags {
  std::string scenario;
  int robot = 0;
  int time = 0;
  std::string allocator = "uf";
  std::uint64_t seed = 1;
  SimFlags sim;
};

void do_utility(const UtilityFlags& f, const GlobalOptions& global) {
  const Setup setup = make_setup(f.sim);
  const AllocatorKind kind = parse_allocator(f.allocator);
  const CapabilityData data = load_data(global);
  const Scenario scenario = read_scenario_file(f.scenario, setup.area);
  if (f.robot < 0 || static_cast<std::size_t>(f.robot) >= scenario.robots().size()) {
    throw Error("--robot " + std::to_string(f.robot) + ": the scenario has robots 0.." +
                std::to_string(static_cast<int>(scenario.robots().size()) - 1));
  }
  const RobotId id{f.robot};
  Simulation sim(scenario, data, kind, setup.options, f.seed);
  sim.run_to_decision(f.time, id);
  if (!sim.present(id)) {
    throw Error("UAV<" + std::to_string(f.robot) + "> has not entered by cycle " + std::to_string(f.time));
  }
  const RobotSelf self = sim.self(id, f.time);
  const RobotAgent& agent = sim.agent(id);
  const CapabilitySet caps = scenario.robot(id).capabilities;
  const std::optional<TaskId> target = agent.target();

  std::cout << "UAV<" << f.robot << "> (" << to_file_list(caps) << "), " << to_string(kind) << ", at cycle " << f.time
            << " after its decision: position (" << num(self.position.x) << ", " << num(self.position.y)
            << "), energy " << num(self.energy) << (sim.failed(id) ? ", FAILED" : "") << ", target "
            << (target ? "T<" + std::to_string(target->value) + ">" : std::string("none")) << "\n";
  const UtilityFunction& u = sim.utility_model().function();
  const UtilityWeights& w = u.params().weights;
  std::cout << "U = " << num(w.proximity) << " D + " << num(w.priority) << " P + " << num(w.suitability) << " S + "
            << num(w.rarity) << " R (0 if not eligible)\n";
  std::printf("%-2s %-8s %-4s %-22s %10s %9s %9s %9s %9s %10s  %s\n", "", "task", "p", "requires", "distance", "D", "P",
              "S", "R", "U", "eligibility");
  int shown = 0;
  for (const TaskInfo& t : agent.known_tasks()) {
    if (!sim.task_active(t.id)) continue;
    const double d = travel_distance(self.position, t.position);
    const UtilityTerms terms = u.evaluate(caps, t.required, t.priority, d, self.energy);
    const bool is_target = target && *target == t.id;
    const std::string name = "T<" + std::to_string(t.id.value) + ">";
    std::printf("%-2s %-8s %-4d %-22s %10.4f %9.6f %9.6f %9.6f %9.6f %10.6f  %s\n", is_target ? "*" : "", name.c_str(),
                t.priority, to_file_list(t.required).c_str(), d, terms.proximity, terms.priority, terms.suitability,
                terms.rarity, terms.total, std::string(to_string(terms.eligibility)).c_str());
    ++shown;
  }
  if (shown == 0) std::cout << "(it knows of no task active at cycle " << f.time << ")\n";
  std::fflush(stdout);
}

}  // namespace

void add_run_commands(CLI::App& root, const GlobalOptions& global) {
  // dta run
  {
    auto f = std::make_shared<RunFlags>();
    CLI::App* cmd = root.add_subcommand("run", "simulate scenarios with allocators; one row (CSV) or object (JSON) per run");
    cmd->add_option("SCENARIO", f->scenarios, "scenario files (default: the config's ScenarioFileName.N)");
    cmd->add_option("--allocator", f->allocators,
                    "allocators, comma separated, or all (the study's four: uf, rs, cnp, ks); by name or the "
                    "study's class name:" + allocators_help());
    cmd->add_option("--seed", f->seed, "run seed (RS streams, message loss)")->default_val(1);
    cmd->add_option("--threads", f->threads, "runs at once (results are the same for any count)")
        ->default_val(1)
        ->check(CLI::Range(1, 4096));
    cmd->add_option("--format", f->format, "csv or json")->default_val("csv");
    cmd->add_option("--out", f->out, "write the results here (default: standard output)");
    cmd->add_option("--trace", f->trace, "write the event log (cycle, event, robot, task, x, y) as CSV here");
    add_sim_flags(cmd, f->sim);
    cmd->callback([f, &global] { do_run(*f, global); });
  }
  // dta verify
  {
    auto f = std::make_shared<VerifyFlags>();
    CLI::App* cmd = root.add_subcommand("verify", "run the eight verification scenarios of docs/model.md#verification-scenarios with UF; PASS/FAIL each");
    cmd->add_option("--dir", f->dir, "folder with the scenario files (default: DATA_DIR/verification)")
        ->check(CLI::ExistingDirectory);
    add_sim_flags(cmd, f->sim);
    cmd->callback([f, &global] { do_verify(*f, global); });
  }
  // dta utility
  {
    auto f = std::make_shared<UtilityFlags>();
    CLI::App* cmd = root.add_subcommand("utility", "a robot's utility table at one cycle: every term, eligibility, target");
    cmd->add_option("--scenario", f->scenario, "scenario file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--robot", f->robot, "robot id (UAV<n>)")->required();
    cmd->add_option("--time", f->time, "cycle: the table is the robot's decision in that cycle")->required();
    cmd->add_option("--allocator", f->allocator, "whose run to replay up to that cycle (default uf):" + allocators_help());
    cmd->add_option("--seed", f->seed, "run seed")->default_val(1);
    add_sim_flags(cmd, f->sim);
    cmd->callback([f, &global] { do_utility(*f, global); });
  }
}

}  // namespace dta::app
