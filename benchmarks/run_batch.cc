#include "benchmarks/run_batch.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <optional>

#include "benchmarks/result_schema.h"
#include "model/format.h"
#include "model/progress.h"
#include "model/scenario.h"
#include "sim/allocator_registry.h"
#include "sim/parallel.h"

namespace dta {

using ojson = nlohmann::ordered_json;

namespace {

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

// a run's key (docs/model.md#result-schema)
RunKey run_key(const std::string& file, const Scenario& s, AllocatorKind k, std::uint64_t seed) {
  return RunKey{.scenario = file,
                .allocator = std::string(allocator_info(k).label),
                .run_seed = seed,
                .tasks = static_cast<int>(s.tasks().size()),
                .robots = static_cast<int>(s.robots().size())};
}

// a value as JSON: null when undefined, an integer when it is one (counts), else the double
ojson value_json(const std::optional<double>& v) {
  if (!v) return nullptr;
  if (std::trunc(*v) == *v && std::fabs(*v) < 9007199254740992.0) return static_cast<std::int64_t>(*v);
  return *v;
}

template <typename T>
ojson opt_json(const std::optional<T>& v) {
  return v ? ojson(*v) : ojson(nullptr);
}

// one run as a JSON object: the columns of its CSV row, then every task's and robot's record
// (by file id); `columns`: run_metric_columns(), built once per batch
ojson run_json(const RunKey& key, const std::vector<MetricColumn>& columns, const Scenario& s, const RunResult& r) {
  ojson j;
  j["scenario"] = key.scenario;
  j["allocator"] = key.allocator;
  j["run_seed"] = key.run_seed;
  j["tasks"] = key.tasks;
  j["robots"] = key.robots;
  const std::vector<std::optional<double>> values = run_metric_values(r);
  for (std::size_t c = 0; c < columns.size(); ++c) j[columns[c].name] = value_json(values[c]);
  ojson tasks = ojson::array();
  for (const TaskRecord& t : r.tasks) {
    tasks.push_back({{"id", s.task(t.id).label},
                     {"priority", t.priority},
                     {"appear_time", t.appear_time},
                     {"appear_cycle", opt_json(t.appear_cycle)},
                     {"start_cycle", opt_json(t.start_cycle)},
                     {"completion_cycle", opt_json(t.completion_cycle)},
                     {"completed_by", t.completed_by ? ojson(s.robot(*t.completed_by).label) : ojson(nullptr)},
                     {"distance", t.distance}});
  }
  j["task_records"] = tasks;
  ojson robots = ojson::array();
  for (const RobotRecord& rr : r.robots) {
    robots.push_back({{"id", s.robot(rr.id).label},
                      {"entered", rr.entered},
                      {"distance_moved", rr.distance_moved},
                      {"energy_left", rr.energy_left},
                      {"tasks_completed", rr.tasks_completed},
                      {"failed", rr.failed}});
  }
  j["robot_records"] = robots;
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
  const std::vector<MetricColumn> columns = run_metric_columns();
  std::string csv = run_columns_header(columns) + "\n";
  ojson json = ojson::array();
  if (spec.trace) out.trace = "scenario,allocator,cycle,event,robot,task,x,y\n";
  for (const Job& job : jobs) {
    const RunKey key = run_key(spec.files[job.scenario], scenarios[job.scenario], job.allocator, spec.seed);
    if (spec.json) {
      json.push_back(run_json(key, columns, scenarios[job.scenario], job.result));
    } else {
      csv += format_run_fields(key, run_metric_values(job.result)) + "\n";
    }
    if (spec.trace) out.trace += job.trace.rows();
  }
  out.results = spec.json ? json.dump(2) + "\n" : csv;
  return out;
}

}  // namespace dta
