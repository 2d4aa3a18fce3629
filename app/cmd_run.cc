// `dta run`, `dta verify`, `dta utility`: the simulator from the command line (docs/model.md#simulation, #metrics, #verification-scenarios).
#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/allocator_flags.h"
#include "app/cli_util.h"
#include "app/commands.h"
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


std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", v);
  return buf;
}
std::string num(const std::optional<double>& v) { return v ? num(*v) : std::string(); }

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

// collects the event log of every run as CSV rows
class CsvTrace final : public TraceSink {
 public:
  void start(const std::string& scenario, AllocatorKind allocator) {
    scenario_ = scenario;
    allocator_ = std::string(to_string(allocator));
  }
  void on_event(const TraceEvent& e) override {
    text_ += scenario_ + "," + allocator_ + "," + std::to_string(e.cycle) + "," + std::string(to_string(e.kind)) + "," +
             (e.robot ? std::to_string(e.robot->value) : "") + "," + (e.task ? std::to_string(e.task->value) : "") + "," +
             num(e.position.x) + "," + num(e.position.y) + "\n";
  }
  const std::string& rows() const { return text_; }

 private:
  std::string scenario_, allocator_, text_;
};

std::string csv_header() {
  std::string h =
      "scenario,allocator,seed,tasks_total,tasks_completed,pct_complete,reactivity,distance_per_task,"
      "fleet_distance_per_task,utility_achieved,fairness,messages,messages_dropped,cycles_run";
  for (int t = 0; t < kMessageTypeCount; ++t) h += ",msg_" + std::string(to_string(static_cast<MessageType>(t)));
  return h + ",messages_out_of_range\n";
}

std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::string csv_row(const std::string& scenario, AllocatorKind k, std::uint64_t seed, const Metrics& m) {
  std::string row = csv_quote(scenario) + "," + std::string(to_string(k)) + "," + std::to_string(seed) + "," +
                    std::to_string(m.tasks_total) + "," + std::to_string(m.tasks_completed) + "," +
                    num(m.pct_complete) + "," + num(m.reactivity) + "," + num(m.distance_per_task) + "," +
                    num(m.fleet_distance_per_task) + "," + num(m.utility_achieved) + "," + num(m.fairness) + "," +
                    std::to_string(m.messages) + "," + std::to_string(m.messages_dropped) + "," +
                    std::to_string(m.cycles_run);
  for (std::int64_t c : m.messages_by_type) row += "," + std::to_string(c);
  return row + "," + std::to_string(m.messages_out_of_range) + "\n";
}

nlohmann::json opt_json(const std::optional<double>& v) { return v ? nlohmann::json(*v) : nlohmann::json(nullptr); }
template <typename T>
nlohmann::json opt_int(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json run_json(const std::string& scenario, AllocatorKind k, std::uint64_t seed, const RunResult& r) {
  const Metrics& m = r.metrics;
  nlohmann::json j;
  j["scenario"] = scenario;
  j["allocator"] = std::string(to_string(k));
  j["seed"] = seed;
  j["tasks_total"] = m.tasks_total;
  j["tasks_completed"] = m.tasks_completed;
  j["pct_complete"] = m.pct_complete;
  j["reactivity"] = opt_json(m.reactivity);
  j["distance_per_task"] = opt_json(m.distance_per_task);
  j["fleet_distance_per_task"] = opt_json(m.fleet_distance_per_task);
  j["utility_achieved"] = opt_json(m.utility_achieved);
  j["fairness"] = m.fairness;
  j["messages"] = m.messages;
  j["messages_dropped"] = m.messages_dropped;
  j["messages_out_of_range"] = m.messages_out_of_range;
  j["cycles_run"] = m.cycles_run;
  nlohmann::json by_type = nlohmann::json::object();
  for (int t = 0; t < kMessageTypeCount; ++t) {
    by_type[std::string(to_string(static_cast<MessageType>(t)))] = m.messages_by_type[static_cast<std::size_t>(t)];
  }
  j["messages_by_type"] = by_type;
  nlohmann::json tasks = nlohmann::json::array();
  for (const TaskRecord& t : r.tasks) {
    tasks.push_back({{"id", t.id.value},
                     {"priority", t.priority},
                     {"appear_time", t.appear_time},
                     {"appear_cycle", opt_int(t.appear_cycle)},
                     {"start_cycle", opt_int(t.start_cycle)},
                     {"completion_cycle", opt_int(t.completion_cycle)},
                     {"completed_by", t.completed_by ? nlohmann::json(t.completed_by->value) : nlohmann::json(nullptr)},
                     {"distance", t.distance}});
  }
  j["tasks"] = tasks;
  nlohmann::json robots = nlohmann::json::array();
  for (const RobotRecord& rr : r.robots) {
    robots.push_back({{"id", rr.id.value},
                      {"entered", rr.entered},
                      {"distance_moved", rr.distance_moved},
                      {"energy_left", rr.energy_left},
                      {"tasks_completed", rr.tasks_completed},
                      {"failed", rr.failed}});
  }
  j["robots"] = robots;
  return j;
}

void do_run(const RunFlags& f, const GlobalOptions& global) {
  if (f.format != "csv" && f.format != "json") throw Error("--format must be csv or json, not '" + f.format + "'");
  const Setup setup = make_setup(f.sim);
  std::vector<std::string> files = f.scenarios.empty() ? setup.scenarios_from_config : f.scenarios;
  if (files.empty()) throw Error("no scenario: name scenario files, or a --config with ScenarioFileName.N keys");
  std::vector<AllocatorKind> kinds;
  if (!f.allocators.empty()) {
    kinds = parse_allocator_list(f.allocators);
  } else if (!setup.allocators_from_config.empty()) {
    for (const std::string& a : setup.allocators_from_config) kinds.push_back(parse_allocator(a));
  } else {
    kinds.assign(kAllAllocators.begin(), kAllAllocators.end());
  }
  const CapabilityData data = load_data(global);

  // every (scenario, allocator) pair is one job; jobs run on --threads workers, results are
  // written in job order whatever the thread count
  std::vector<Scenario> scenarios;
  for (const std::string& file : files) scenarios.push_back(read_scenario_file(file, setup.area));
  struct Job {
    std::size_t scenario;
    AllocatorKind allocator;
    RunResult result;
    CsvTrace trace;
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    for (AllocatorKind k : kinds) jobs.push_back(Job{i, k, {}, {}});
  }
  const bool tracing = !f.trace.empty();
  auto work = [&](std::size_t first, std::size_t stride) {
    for (std::size_t j = first; j < jobs.size(); j += stride) {
      Job& job = jobs[j];
      job.trace.start(files[job.scenario], job.allocator);
      job.result = run(scenarios[job.scenario], data, job.allocator, setup.options, f.seed, tracing ? &job.trace : nullptr);
    }
  };
  const std::size_t threads = std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(f.threads), jobs.size()));
  if (threads == 1) {
    work(0, 1);
  } else {
    // a run throws only on bad options, checked above; keep the first error anyway
    std::vector<std::thread> pool;
    std::vector<std::exception_ptr> errors(threads);
    for (std::size_t t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        try {
          work(t, threads);
        } catch (...) {
          errors[t] = std::current_exception();
        }
      });
    }
    for (std::thread& th : pool) th.join();
    for (const std::exception_ptr& e : errors) {
      if (e) std::rethrow_exception(e);
    }
  }

  std::string csv = csv_header();
  nlohmann::json json = nlohmann::json::array();
  std::string trace_text = "scenario,allocator,cycle,event,robot,task,x,y\n";
  for (const Job& job : jobs) {
    if (f.format == "csv") {
      csv += csv_row(files[job.scenario], job.allocator, f.seed, job.result.metrics);
    } else {
      json.push_back(run_json(files[job.scenario], job.allocator, f.seed, job.result));
    }
    if (tracing) trace_text += job.trace.rows();
  }
  const std::string text = f.format == "csv" ? csv : json.dump(2) + "\n";
  if (f.out.empty()) {
    std::cout << text;
  } else {
    write_atomically(f.out, text);
  }
  if (tracing) write_atomically(f.trace, trace_text);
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
