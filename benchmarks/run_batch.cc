#include "benchmarks/run_batch.h"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "model/format.h"
#include "model/progress.h"
#include "model/scenario.h"
#include "sim/parallel.h"

namespace dta {

namespace {

// an undefined metric is an empty field
std::string number_or_empty(const std::optional<double>& v) { return v ? number_12g(*v) : std::string(); }

// collects the event log of one run as CSV rows, robots and tasks by their file ids
class CsvTrace final : public TraceSink {
 public:
  void start(const std::string& name, const Scenario& scenario, AllocatorKind allocator) {
    name_ = name;
    scenario_ = &scenario;
    allocator_ = std::string(to_string(allocator));
  }
  void on_event(const TraceEvent& e) override {
    text_ += name_ + "," + allocator_ + "," + std::to_string(e.cycle) + "," + std::string(to_string(e.kind)) + "," +
             (e.robot ? std::to_string(scenario_->robot(*e.robot).label) : "") + "," +
             (e.task ? std::to_string(scenario_->task(*e.task).label) : "") + "," + number_12g(e.position.x) + "," +
             number_12g(e.position.y) + "\n";
  }
  const std::string& rows() const { return text_; }

 private:
  std::string name_, allocator_, text_;
  const Scenario* scenario_ = nullptr;
};

// the CSV header: the metrics of docs/model.md#metrics, then the deliveries per message type
std::string csv_header() {
  std::string h =
      "scenario,allocator,seed,tasks_total,tasks_completed,pct_complete,reactivity,distance_per_task,"
      "fleet_distance_per_task,utility_achieved,fairness,messages,messages_dropped,cycles_run";
  for (int t = 0; t < kMessageTypeCount; ++t) h += ",msg_" + std::string(to_string(static_cast<MessageType>(t)));
  return h + ",messages_out_of_range\n";
}

// a CSV field, quoted when it holds a comma, a quote or a line break
std::string csv_quote(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

// one run's CSV row; an undefined metric is an empty field
std::string csv_row(const std::string& scenario, AllocatorKind k, std::uint64_t seed, const Metrics& m) {
  std::string row = csv_quote(scenario) + "," + std::string(to_string(k)) + "," + std::to_string(seed) + "," +
                    std::to_string(m.tasks_total) + "," + std::to_string(m.tasks_completed) + "," +
                    number_or_empty(m.pct_complete) + "," + number_or_empty(m.reactivity) + "," + number_or_empty(m.distance_per_task) + "," +
                    number_or_empty(m.fleet_distance_per_task) + "," + number_or_empty(m.utility_achieved) + "," + number_or_empty(m.fairness) + "," +
                    std::to_string(m.messages) + "," + std::to_string(m.messages_dropped) + "," +
                    std::to_string(m.cycles_run);
  for (std::int64_t c : m.messages_by_type) row += "," + std::to_string(c);
  return row + "," + std::to_string(m.messages_out_of_range) + "\n";
}

template <typename T>
nlohmann::json opt_json(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

// one run as a JSON object: the metrics, and every task's and robot's record (by file id)
nlohmann::json run_json(const std::string& scenario, const Scenario& s, AllocatorKind k, std::uint64_t seed,
                        const RunResult& r) {
  const Metrics& m = r.metrics;
  nlohmann::json j;
  j["scenario"] = scenario;
  j["allocator"] = std::string(to_string(k));
  j["seed"] = seed;
  j["tasks_total"] = m.tasks_total;
  j["tasks_completed"] = m.tasks_completed;
  j["pct_complete"] = opt_json(m.pct_complete);
  j["reactivity"] = opt_json(m.reactivity);
  j["distance_per_task"] = opt_json(m.distance_per_task);
  j["fleet_distance_per_task"] = opt_json(m.fleet_distance_per_task);
  j["utility_achieved"] = opt_json(m.utility_achieved);
  j["fairness"] = opt_json(m.fairness);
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
    tasks.push_back({{"id", s.task(t.id).label},
                     {"priority", t.priority},
                     {"appear_time", t.appear_time},
                     {"appear_cycle", opt_json(t.appear_cycle)},
                     {"start_cycle", opt_json(t.start_cycle)},
                     {"completion_cycle", opt_json(t.completion_cycle)},
                     {"completed_by", t.completed_by ? nlohmann::json(s.robot(*t.completed_by).label) : nlohmann::json(nullptr)},
                     {"distance", t.distance}});
  }
  j["tasks"] = tasks;
  nlohmann::json robots = nlohmann::json::array();
  for (const RobotRecord& rr : r.robots) {
    robots.push_back({{"id", s.robot(rr.id).label},
                      {"entered", rr.entered},
                      {"distance_moved", rr.distance_moved},
                      {"energy_left", rr.energy_left},
                      {"tasks_completed", rr.tasks_completed},
                      {"failed", rr.failed}});
  }
  j["robots"] = robots;
  return j;
}

}  // namespace

std::vector<AllocatorKind> choose_allocators(const std::string& list, const std::vector<std::string>& from_config) {
  if (!list.empty()) return parse_allocator_list(list);
  std::vector<AllocatorKind> out;
  for (const std::string& a : from_config) out.push_back(parse_allocator(a));
  if (out.empty()) out.assign(kAllAllocators.begin(), kAllAllocators.end());
  return out;
}

RunBatchOutput run_batch(const RunBatchSpec& spec, const CapabilityData& data) {
  std::vector<Scenario> scenarios;
  for (const std::string& file : spec.files) scenarios.push_back(read_scenario_file(file, spec.area));
  struct Job {
    std::size_t scenario;
    AllocatorKind allocator;
    RunResult result;
    CsvTrace trace;
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    for (AllocatorKind k : spec.allocators) jobs.push_back(Job{i, k, {}, {}});
  }
  // every job writes only its own slot, so the thread count does not change the output
  // one file's runs are quick: the line is for many
  ProgressMeter progress("run", "runs", jobs.size(), spec.progress && spec.files.size() > 1);
  parallel_for(jobs.size(), spec.threads, [&](std::size_t j) {
    Job& job = jobs[j];
    job.trace.start(spec.files[job.scenario], scenarios[job.scenario], job.allocator);
    job.result = run(scenarios[job.scenario], data, job.allocator, spec.options, spec.seed,
                     spec.trace ? &job.trace : nullptr);
    progress.advance();
  });
  progress.finish();

  RunBatchOutput out;
  std::string csv = csv_header();
  nlohmann::json json = nlohmann::json::array();
  if (spec.trace) out.trace = "scenario,allocator,cycle,event,robot,task,x,y\n";
  for (const Job& job : jobs) {
    if (spec.json) {
      json.push_back(run_json(spec.files[job.scenario], scenarios[job.scenario], job.allocator, spec.seed, job.result));
    } else {
      csv += csv_row(spec.files[job.scenario], job.allocator, spec.seed, job.result.metrics);
    }
    if (spec.trace) out.trace += job.trace.rows();
  }
  out.results = spec.json ? json.dump(2) + "\n" : csv;
  return out;
}

}  // namespace dta
