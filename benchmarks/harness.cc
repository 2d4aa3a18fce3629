#include "benchmarks/harness.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <filesystem>
#include <mutex>
#include <thread>

#include "model/error.h"
#include "model/file_io.h"
#include "model/hash.h"
#include "model/progress.h"
#include "model/random.h"
#include "model/results_log.h"
#include "model/seed_streams.h"
#include "sim/parallel.h"

namespace dta {

namespace {

using Clock = std::chrono::steady_clock;

// 2: rows in the result schema of docs/model.md#result-schema
const char* const kLogMagic = "#dta-bench-log 2 ";

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

void seal_plan(BenchPlan& plan) {
  BenchMeta& m = plan.meta;
  m.scenarios = plan.scenarios.size();
  m.validate();
  if (plan.generators.size() != m.families.size()) {
    throw Error("bench " + m.suite + ": " + std::to_string(m.families.size()) + " families but " +
                std::to_string(plan.generators.size()) + " generators");
  }
  if (plan.scenarios.empty()) throw Error("bench " + m.suite + ": no scenarios to run");
  // the fingerprint: the description (without itself) and every scenario's key and source
  m.fingerprint.clear();
  std::uint64_t h = fnv1a(meta_to_json(m, Shard{}, 0));
  for (const PlannedScenario& s : plan.scenarios) {
    if (s.family >= m.families.size()) throw Error("bench " + m.suite + ": a scenario names a family out of range");
    if (s.tasks < 1 || s.robots < 1) throw Error("bench " + m.suite + ": a scenario has fewer than one task or robot");
    const std::string key = std::to_string(s.family) + "," + std::to_string(s.tasks) + "," + std::to_string(s.robots) +
                            "," + std::to_string(s.index) + "," + std::to_string(s.seed) + "," + s.file + ";";
    h = fnv1a(key, h);
  }
  for (const GeneratorFamily& g : plan.generators) {
    h = fnv1a(g.name() + "@" + std::to_string(g.area.width) + "x" + std::to_string(g.area.height) + ";", h);
  }
  h = fnv1a("file_area " + std::to_string(plan.file_area.width) + "x" + std::to_string(plan.file_area.height), h);
  m.fingerprint = hex64(h);
}

Scenario make_scenario(const BenchPlan& plan, const PlannedScenario& entry, const CapabilityData& data) {
  if (!entry.file.empty()) {
    Scenario s = read_scenario_file(entry.file, plan.file_area);
    // the manifest's counts label the rows, so they must be the file's
    if (s.tasks().size() != static_cast<std::size_t>(entry.tasks) ||
        s.robots().size() != static_cast<std::size_t>(entry.robots)) {
      throw Error(entry.file + ": has " + std::to_string(s.tasks().size()) + " tasks and " +
                  std::to_string(s.robots().size()) + " robots, but the manifest says " + std::to_string(entry.tasks) +
                  " and " + std::to_string(entry.robots));
    }
    return s;
  }
  const ScenarioKey key{plan.generators[entry.family], entry.tasks, entry.robots, entry.index};
  return generate_scenario_from_seed(key, entry.seed, data);
}

std::uint64_t run_seed(const PlannedScenario& entry) { return seed_streams::run_seed(entry.seed); }

void HarnessOptions::validate() const {
  if (threads < 0) throw Error("--threads must be >= 0 (0: one per core), got " + std::to_string(threads));
  shard.validate();
  if (out_dir.empty()) throw Error("bench: the output folder (--out) is empty");
  if (!(sync_seconds > 0.0)) throw Error("bench: sync_seconds must be > 0");
}

HarnessReport run_bench(const BenchPlan& plan, const CapabilityData& data, const JobRunner& runner,
                        const HarnessOptions& options) {
  const auto t0 = Clock::now();
  options.validate();
  if (plan.meta.fingerprint.empty() || plan.meta.scenarios != plan.scenarios.size()) {
    throw Error("bench " + plan.meta.suite + ": the plan is not sealed (call seal_plan)");
  }
  const BenchMeta& meta = plan.meta;
  const std::size_t nv = meta.variants.size();
  const std::size_t nm = meta.metrics.size();
  make_output_folder(options.out_dir);
  const std::string log_path = options.out_dir + "/runs.log";

  // one process per folder: a second `dta bench` on the same folder would append the same runs
  const std::string lock_path = options.out_dir + "/.lock";
  const int lock_fd = ::open(lock_path.c_str(), O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
  if (lock_fd < 0) throw Error(lock_path + ": cannot open: " + std::strerror(errno));
  if (::flock(lock_fd, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd);
    throw Error(options.out_dir + ": another dta bench is running on this folder");
  }
  struct LockGuard {
    int fd;
    ~LockGuard() { ::close(fd); }  // closing releases the lock
  } lock_guard{lock_fd};

  // what is done already: the log of an earlier, interrupted run of the same plan; a torn or
  // corrupt line, a row of another scenario or a second row of a job is dropped (its job is
  // run again)
  std::vector<std::optional<RunRow>> slots(meta.jobs());
  const auto keep_row = [&](std::string_view text, int line_no) {
    try {
      RunRow r = parse_row(meta, text, log_path + ":" + std::to_string(line_no));
      const PlannedScenario& s = plan.scenarios[r.job / nv];
      if (r.family != s.family || r.run.tasks != s.tasks || r.run.robots != s.robots || r.index != s.index ||
          r.scenario_seed != s.seed || r.run.scenario != s.name || r.run.run_seed != run_seed(s) || slots[r.job]) {
        return false;
      }
      slots[r.job] = std::move(r);
      return true;
    } catch (const Error&) {
      return false;
    }
  };
  const auto other_study = [&](std::string_view first_line) {
    if (first_line.starts_with("#dta-bench-log ") && !first_line.starts_with(kLogMagic)) {
      return log_path + ": written by an older dta (" + std::string(first_line.substr(0, 16)) +
             "), before the result schema of docs/model.md#result-schema; use another --out or delete the folder";
    }
    return log_path + ": this folder holds runs of another study (" + std::string(first_line.substr(0, 80)) +
           "); use another --out or delete the folder";
  };
  ResultsLog log(log_path, kLogMagic + meta.fingerprint, ResultsLog::BadLine::Drop, keep_row, other_study);

  // the shard's jobs: slots indexed by job, filled from the log or by running
  struct Group {
    std::size_t scenario;
    std::vector<std::size_t> variants;  // not done yet
  };
  std::vector<Group> groups;
  HarnessReport report;
  for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
    if (static_cast<int>(s % static_cast<std::size_t>(options.shard.count)) != options.shard.index) continue;
    Group g{s, {}};
    for (std::size_t v = 0; v < nv; ++v) {
      ++report.jobs;
      if (slots[s * nv + v]) ++report.resumed;
      else g.variants.push_back(v);
    }
    if (!g.variants.empty()) groups.push_back(std::move(g));
  }
  report.dropped_lines = log.dropped();
  // the largest scenarios first, so no long run is left alone at the end
  std::stable_sort(groups.begin(), groups.end(), [&](const Group& a, const Group& b) {
    const PlannedScenario& x = plan.scenarios[a.scenario];
    const PlannedScenario& y = plan.scenarios[b.scenario];
    return static_cast<long>(x.tasks) * (x.robots + 1) > static_cast<long>(y.tasks) * (y.robots + 1);
  });

  // a monitor thread: progress on a terminal, and fdatasync of the log at intervals
  std::atomic<std::size_t> ran{0};
  std::atomic<bool> stop{false};
  std::mutex mu;
  std::condition_variable cv;
  ProgressMeter progress("bench", "runs", report.jobs, options.progress);
  progress.skip(report.resumed);
  const auto t_run = Clock::now();
  std::thread monitor([&] {
    auto last_sync = Clock::now();
    std::unique_lock lock(mu);
    while (!stop.load()) {
      cv.wait_for(lock, std::chrono::milliseconds(250));
      progress.tick();
      if (seconds_since(last_sync) >= options.sync_seconds) {
        log.sync();
        last_sync = Clock::now();
      }
    }
  });
  auto finish_monitor = [&] {
    {
      std::lock_guard lock(mu);
      stop = true;
    }
    cv.notify_all();
    monitor.join();
    log.sync();
  };

  // the parallel part: workers take the next scenario group until none is left
  try {
    parallel_for(groups.size(), options.threads, [&](std::size_t gi) {
      const Group& g = groups[gi];
      const PlannedScenario& entry = plan.scenarios[g.scenario];
      const Scenario scenario = make_scenario(plan, entry, data);
      const std::uint64_t seed = run_seed(entry);
      for (std::size_t v : g.variants) {
        RunRow row{.job = g.scenario * nv + v,
                   .family = entry.family,
                   .index = entry.index,
                   .scenario_seed = entry.seed,
                   .variant = v,
                   .run = {.scenario = entry.name, .allocator = meta.allocators[v], .run_seed = seed,
                           .tasks = entry.tasks, .robots = entry.robots},
                   .values = runner(scenario, v, seed)};
        if (row.values.size() != nm) {
          throw Error("bench " + meta.suite + ": the runner gave " + std::to_string(row.values.size()) +
                      " values for " + std::to_string(nm) + " metric columns");
        }
        log.append(format_row(meta, row));
        slots[row.job] = std::move(row);
        ran.fetch_add(1, std::memory_order_relaxed);
        progress.advance();
      }
    });
  } catch (...) {
    finish_monitor();
    throw;  // the meter ends its line as it goes
  }
  finish_monitor();
  report.run_seconds = seconds_since(t_run);
  report.ran = ran.load();
  progress.finish();
  log.close();

  // the outputs, from the shard's rows in job order
  std::vector<RunRow> rows;
  rows.reserve(report.jobs);
  for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
    if (static_cast<int>(s % static_cast<std::size_t>(options.shard.count)) != options.shard.index) continue;
    for (std::size_t v = 0; v < nv; ++v) {
      std::optional<RunRow>& slot = slots[s * nv + v];
      if (!slot) throw Error("bench: internal error: job " + std::to_string(s * nv + v) + " has no result");
      rows.push_back(std::move(*slot));
    }
  }
  report.outputs = make_outputs(meta, rows, options.shard);
  write_outputs(options.out_dir, report.outputs);
  report.wall_seconds = seconds_since(t0);
  return report;
}

}  // namespace dta
