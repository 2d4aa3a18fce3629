#include "benchmarks/harness.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <exception>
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

// whether a row read back (from the log or from another rank) is the row of its job in `plan`
bool row_fits_plan(const BenchPlan& plan, const RunRow& r) {
  const std::size_t nv = plan.meta.variants.size();
  if (r.job >= plan.meta.jobs()) return false;
  const PlannedScenario& s = plan.scenarios[r.job / nv];
  return r.family == s.family && r.run.tasks == s.tasks && r.run.robots == s.robots &&
         r.index == s.index && r.scenario_seed == s.seed && r.run.scenario == s.name &&
         r.run.run_seed == run_seed(s) && r.variant == r.job % nv;
}

// the scenarios still to run, each with its variants not done yet
struct Group {
  std::size_t scenario;
  std::vector<std::size_t> variants;
};

// runs one variant of a planned scenario
RunRow run_job(const BenchPlan& plan, const JobRunner& runner, const Scenario& scenario,
               std::size_t s, std::size_t v) {
  const BenchMeta& meta = plan.meta;
  const PlannedScenario& entry = plan.scenarios[s];
  const std::uint64_t seed = run_seed(entry);
  RunRow row{.job = s * meta.variants.size() + v,
             .family = entry.family,
             .index = entry.index,
             .scenario_seed = entry.seed,
             .variant = v,
             .run = {.scenario = entry.name,
                     .allocator = meta.allocators[v],
                     .run_seed = seed,
                     .tasks = entry.tasks,
                     .robots = entry.robots},
             .values = runner(scenario, v, seed)};
  if (row.values.size() != meta.metrics.size()) {
    throw Error("bench " + meta.suite + ": the runner gave " + std::to_string(row.values.size()) +
                " values for " + std::to_string(meta.metrics.size()) + " metric columns");
  }
  return row;
}

// The messages between the ranks (docs/model.md#distributed-runs), one letter first:
//   to rank 0:  R FINGERPRINT\n ROW\n ROW\n ...   the rows of the last chunk, and a request
//               E FINGERPRINT\n TEXT              a failure, answered by X
//   from it:    C S V V ...\n S V ...\n ...        a chunk: scenarios and their variants to run
//               D                                 no more work: stop
//               X                                 stop, the job failed
std::string encode_chunk(const std::vector<Group>& groups, std::size_t begin, std::size_t end) {
  std::string m = "C";
  for (std::size_t g = begin; g < end; ++g) {
    m += std::to_string(groups[g].scenario);
    for (std::size_t v : groups[g].variants) m += " " + std::to_string(v);
    m += "\n";
  }
  return m;
}

std::vector<Group> decode_chunk(std::string_view m, const BenchPlan& plan, const std::string& who) {
  std::vector<Group> out;
  const auto bad = [&] { return Error(who + ": a malformed chunk from rank 0"); };
  std::size_t pos = 1;
  while (pos < m.size()) {
    const std::size_t eol = m.find('\n', pos);
    if (eol == std::string_view::npos) throw bad();
    std::vector<std::size_t> numbers;
    for (std::size_t p = pos; p < eol;) {
      std::size_t q = m.find(' ', p);
      if (q == std::string_view::npos || q > eol) q = eol;
      std::size_t x = 0;
      const auto [end, ec] = std::from_chars(m.data() + p, m.data() + q, x);
      if (ec != std::errc() || end != m.data() + q) throw bad();
      numbers.push_back(x);
      p = q + 1;
    }
    if (numbers.size() < 2 || numbers[0] >= plan.scenarios.size()) throw bad();
    Group g{numbers[0], {numbers.begin() + 1, numbers.end()}};
    for (std::size_t v : g.variants) {
      if (v >= plan.meta.variants.size()) throw bad();
    }
    out.push_back(std::move(g));
    pos = eol + 1;
  }
  return out;
}

// A rank other than 0: asks rank 0 for chunks, runs them and sends the rows back, until told
// to stop. It touches no file.
HarnessReport run_worker_rank(const BenchPlan& plan, const CapabilityData& data,
                              const JobRunner& runner, const HarnessOptions& options,
                              Transport& transport) {
  const auto t0 = Clock::now();
  const BenchMeta& meta = plan.meta;
  const std::string who = "bench " + meta.suite + ": rank " + std::to_string(transport.rank());
  const std::string head = meta.fingerprint + "\n";
  HarnessReport report;
  report.ranks = transport.size();
  std::string rows = "R" + head;
  for (;;) {
    transport.send(0, rows);
    const TransportMessage m = receive_blocking(transport);
    if (m.bytes == "D") break;
    if (m.bytes == "X") throw Error(who + " stopped: the job failed (rank 0 says why)");
    if (m.bytes.empty() || m.bytes[0] != 'C') throw Error(who + ": an unknown message from rank 0");
    const std::vector<Group> chunk = decode_chunk(m.bytes, plan, who);
    std::vector<std::string> texts(chunk.size());
    try {
      parallel_for(chunk.size(), options.threads, [&](std::size_t i) {
        const Group& g = chunk[i];
        const Scenario scenario = make_scenario(plan, plan.scenarios[g.scenario], data);
        for (std::size_t v : g.variants)
          texts[i] += format_row(meta, run_job(plan, runner, scenario, g.scenario, v)) + "\n";
      });
    } catch (const std::exception& e) {
      transport.send(0, "E" + head + "rank " + std::to_string(transport.rank()) + ": " + e.what());
      receive_blocking(transport);  // rank 0's X: it has the message
      throw;
    }
    rows = "R" + head;
    for (const std::string& t : texts) rows += t;
    for (const Group& g : chunk) report.ran += g.variants.size();
    report.jobs = report.ran;
    ++report.chunks;
  }
  report.run_seconds = report.wall_seconds = seconds_since(t0);
  return report;
}

// Answers the next message of every other rank with X (the job failed); best effort, as it
// runs while an error is on its way out.
void release_ranks(Transport& transport) noexcept {
  try {
    for (int told = 1; told < transport.size(); ++told) {
      const TransportMessage m = receive_blocking(transport);
      transport.send(m.from, "X");
    }
  } catch (...) {  // the transport itself failed: the launcher ends the job
  }
}

// Rank 0 of a job of several ranks: hands the groups out in their order, one at a time to its
// own `threads` workers (run_local) and in chunks to the other ranks, whose rows it checks and
// gives to `store`, until every rank has been told to stop. Returns the chunks handed out.
// A failure anywhere stops the handing out; every other rank is told so at its next request,
// and the failure is thrown once all have been.
std::size_t coordinate(const BenchPlan& plan, const std::vector<Group>& groups, int threads,
                       Transport& transport, const std::function<void(const Group&)>& run_local,
                       const std::function<void(std::string_view text, RunRow row)>& store) {
  const BenchMeta& meta = plan.meta;
  const std::size_t nv = meta.variants.size();
  const int others = transport.size() - 1;
  const int local = worker_count(threads);
  const std::size_t takers = static_cast<std::size_t>(others + local);
  std::mutex mu;  // guards next, failed, failure
  std::size_t next = 0;
  bool failed = false;
  std::string failure;
  // guided: a quarter of an even share of what is left, so the chunks shrink toward the end
  // and a rank that finishes early takes more; at most 64 scenarios, so a lost rank loses little
  const auto take = [&](bool remote) {
    const std::lock_guard lock(mu);
    if (failed) return std::pair<std::size_t, std::size_t>{0, 0};
    const std::size_t rest = groups.size() - next;
    const std::size_t n = std::min(
        rest, remote ? std::clamp<std::size_t>(rest / (4 * takers), 1, 64) : std::size_t{1});
    next += n;
    return std::pair<std::size_t, std::size_t>{next - n, next};
  };
  const auto fail = [&](const std::string& text) {
    const std::lock_guard lock(mu);
    if (!failed) failure = text;
    failed = true;
  };
  const auto has_failed = [&] {
    const std::lock_guard lock(mu);
    return failed;
  };

  std::exception_ptr local_error;
  std::thread local_thread([&] {
    try {
      run_workers(local, [&](int /*worker*/) {
        for (;;) {
          const auto [a, b] = take(false);
          if (a == b) break;
          try {
            run_local(groups[a]);
          } catch (const std::exception& e) {
            fail(std::string("rank 0: ") + e.what());
            throw;
          }
        }
      });
    } catch (...) {
      local_error = std::current_exception();
      fail("rank 0 failed");
    }
  });

  std::vector<std::vector<std::size_t>> held(
      static_cast<std::size_t>(transport.size()));  // jobs out, sorted
  std::size_t chunks = 0;
  int active = others;  // ranks not told to stop yet
  try {
    while (active > 0) {
      const std::optional<TransportMessage> m = transport.receive(std::chrono::milliseconds(250));
      if (!m) continue;
      const int from = m->from;
      const std::string rank = "rank " + std::to_string(from);
      const std::string_view bytes = m->bytes;
      const std::size_t eol = bytes.find('\n');
      const char kind = bytes.empty() ? '?' : bytes[0];
      if ((kind != 'R' && kind != 'E') || eol == std::string_view::npos) {
        fail(rank + " sent a message that is not dta's");
      } else if (bytes.substr(1, eol - 1) != meta.fingerprint) {
        fail(rank + " runs another study (plan " +
             std::string(bytes.substr(1, std::min<std::size_t>(eol - 1, 16))) + ", rank 0's is " +
             meta.fingerprint + "): every rank needs the same command, files and data");
      } else if (kind == 'E') {
        fail(std::string(bytes.substr(eol + 1)));
      } else if (!has_failed()) {
        try {
          std::vector<std::size_t>& out = held[static_cast<std::size_t>(from)];
          std::vector<bool> back(out.size(), false);
          std::size_t returned = 0;
          for (std::size_t pos = eol + 1; pos < bytes.size();) {
            const std::size_t end = bytes.find('\n', pos);
            if (end == std::string_view::npos) throw Error(rank + " sent a torn row");
            const std::string_view text = bytes.substr(pos, end - pos);
            RunRow row = parse_row(meta, text, rank);
            const auto it = std::lower_bound(out.begin(), out.end(), row.job);
            if (it == out.end() || *it != row.job ||
                back[static_cast<std::size_t>(it - out.begin())] || !row_fits_plan(plan, row)) {
              throw Error(rank + " sent a row that is not one of the runs it was handed: " +
                          std::string(text.substr(0, 80)));
            }
            back[static_cast<std::size_t>(it - out.begin())] = true;
            ++returned;
            store(text, std::move(row));
            pos = end + 1;
          }
          if (returned != out.size()) {
            throw Error(rank + " returned " + std::to_string(returned) + " of the " +
                        std::to_string(out.size()) + " runs it was handed");
          }
          out.clear();
        } catch (const Error& e) {
          fail(e.what());
        }
      }
      if (kind == 'R' && !has_failed()) {
        const auto [a, b] = take(true);
        if (a < b) {
          std::vector<std::size_t>& out = held[static_cast<std::size_t>(from)];
          for (std::size_t g = a; g < b; ++g) {
            for (std::size_t v : groups[g].variants) out.push_back(groups[g].scenario * nv + v);
          }
          std::sort(out.begin(), out.end());
          transport.send(from, encode_chunk(groups, a, b));
          ++chunks;
          continue;
        }
      }
      transport.send(from, has_failed() ? "X" : "D");
      --active;
    }
  } catch (const std::exception& e) {
    fail(e.what());
    local_thread.join();
    throw;
  }
  local_thread.join();
  if (local_error) std::rethrow_exception(local_error);
  if (failed) throw Error("bench " + meta.suite + ": " + failure);
  return chunks;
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
  Transport* const transport =
      options.transport != nullptr && options.transport->size() > 1 ? options.transport : nullptr;
  if (transport != nullptr && transport->rank() != 0)
    return run_worker_rank(plan, data, runner, options, *transport);
  // rank 0 failing before it hands out work (a folder of another study, a lock held) still
  // answers every other rank, which waits for its first chunk, so that none waits forever
  struct ReleaseRanks {
    Transport* transport;
    bool done;
    ~ReleaseRanks() {
      if (!done) release_ranks(*transport);
    }
  } release{transport, transport == nullptr};
  const BenchMeta& meta = plan.meta;
  const std::size_t nv = meta.variants.size();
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
      if (!row_fits_plan(plan, r) || slots[r.job]) return false;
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
  std::vector<Group> groups;
  HarnessReport report;
  report.ranks = transport != nullptr ? transport->size() : 1;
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

  // one finished run, here or on another rank: its log line, its slot, the meter
  const auto record = [&](std::string_view text, RunRow row) {
    log.append(text);
    const std::size_t job = row.job;
    slots[job] = std::move(row);
    progress.advance();
  };
  // the parallel part: workers take the next scenario group until none is left
  const auto run_group = [&](const Group& g) {
    const Scenario scenario = make_scenario(plan, plan.scenarios[g.scenario], data);
    for (std::size_t v : g.variants) {
      RunRow row = run_job(plan, runner, scenario, g.scenario, v);
      const std::string text = format_row(meta, row);  // before the row moves into the call
      record(text, std::move(row));
    }
  };
  try {
    if (transport == nullptr) {
      parallel_for(groups.size(), options.threads, [&](std::size_t gi) { run_group(groups[gi]); });
    } else {
      release.done = true;  // from here the coordinator answers them, failure or not
      report.chunks = coordinate(plan, groups, options.threads, *transport, run_group, record);
    }
  } catch (...) {
    finish_monitor();
    throw;  // the meter ends its line as it goes
  }
  finish_monitor();
  report.run_seconds = seconds_since(t_run);
  report.ran = progress.done() - report.resumed;  // the meter counts every recorded run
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
