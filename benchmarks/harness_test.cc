#include "benchmarks/harness.h"

#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "benchmarks/bench_results.h"
#include "benchmarks/transport.h"
#include "model/error.h"
#include "model/test_util.h"
#include "sim/stats.h"

namespace dta {
namespace {

namespace fs = std::filesystem;

const CapabilityData& data() {
  static const CapabilityData d = CapabilityData::load(DTA_DATA_DIR);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void spit(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

struct TempDir {
  fs::path path;
  TempDir() {
    static int n = 0;
    path = fs::temp_directory_path() / ("dta-harness-test-" + std::to_string(::getpid()) + "-" + std::to_string(n++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
  std::string sub(const std::string& name) const { return (path / name).string(); }
};

// a small study: two generated families, 2 x 2 sets of 3 scenarios, three variants
BenchPlan small_plan(std::uint64_t seed = 5) {
  BenchPlan plan;
  plan.meta.suite = "unit";
  plan.meta.title = "unit study";
  plan.meta.families = {{"homogeneous", "Homogeneous"}, {"any", "Any capability"}};
  plan.meta.variants = {"A", "B", "C"};
  plan.meta.allocators = {"UF", "UF", "RS"};
  plan.meta.metrics = {{"first_appear", "first appear", 2, true}, {"robot_count", "robots", 0, false},
                       {"mix", "", 3, false}};
  plan.meta.settings = {{"seed", std::to_string(seed)}};
  GeneratorFamily bomb;
  GeneratorFamily any;
  any.mode = CapabilityMode::Any;
  plan.generators = {bomb, any};
  for (std::size_t f = 0; f < 2; ++f) {
    for (int t : {1, 3}) {
      for (int r : {1, 2}) {
        for (int i = 0; i < 3; ++i) {
          ScenarioKey key{plan.generators[f], t, r, i};
          plan.scenarios.push_back({f, t, r, i, scenario_seed(key, seed), "", scenario_file_name(key, seed)});
        }
      }
    }
  }
  seal_plan(plan);
  return plan;
}

// a stand-in for the simulator: values that depend on the scenario, the variant and the seed;
// A and B agree everywhere (the identical-results note), C differs; "first_appear" is undefined
// for variant C on one-task scenarios (a per-task metric with no completed task)
std::atomic<int> g_calls{0};
std::vector<std::optional<double>> fake_run(const Scenario& s, std::size_t variant, std::uint64_t seed) {
  ++g_calls;
  std::optional<double> first = s.tasks().front().appear_time;
  if (variant == 2 && s.tasks().size() == 1) first.reset();
  const double mix = std::fmod(static_cast<double>(seed % 1000) / 7.0 + (variant == 2 ? 1.0 : 0.0), 10.0);
  return {first, static_cast<double>(s.robots().size()), mix};
}

HarnessOptions options_for(const std::string& dir, int threads = 1) {
  HarnessOptions o;
  o.out_dir = dir;
  o.threads = threads;
  o.progress = false;
  return o;
}

const std::vector<std::string> kOutputs = {"runs.csv", "aggregates.json", "tables.md", "bench.json"};

void expect_same_outputs(const std::string& a, const std::string& b) {
  for (const std::string& f : kOutputs) EXPECT_EQ(slurp(fs::path(a) / f), slurp(fs::path(b) / f)) << f;
}

TEST(Harness, WritesEveryOutputWithOneRowPerJob) {
  TempDir tmp;
  BenchPlan plan = small_plan();
  g_calls = 0;
  HarnessReport r = run_bench(plan, data(), fake_run, options_for(tmp.sub("a")));
  EXPECT_EQ(2u * 2 * 2 * 3 * 3, r.jobs);
  EXPECT_EQ(r.jobs, r.ran);
  EXPECT_EQ(0u, r.resumed);
  EXPECT_EQ(static_cast<int>(r.jobs), g_calls.load());
  const std::string csv = slurp(tmp.path / "a" / "runs.csv");
  EXPECT_EQ(r.outputs.runs_csv, csv);
  EXPECT_EQ(r.jobs + 1, static_cast<std::size_t>(std::count(csv.begin(), csv.end(), '\n')));
  EXPECT_EQ(0u, csv.find("job,family,index,scenario_seed,variant,scenario,allocator,run_seed,tasks,robots,"
                         "first_appear,robot_count,mix\n0,homogeneous,0,"));
  EXPECT_NE(csv.find(",A,bomb_t1_r1_i000_s5.txt,UF,"), std::string::npos) << csv.substr(0, 400);
  // the tables: one per family, the per-metric summaries and the identical-results note
  const std::string md = slurp(tmp.path / "a" / "tables.md");
  EXPECT_NE(md.find("## Homogeneous"), std::string::npos);
  EXPECT_NE(md.find("## Any capability"), std::string::npos);
  EXPECT_NE(md.find("### first appear"), std::string::npos);
  EXPECT_NE(md.find("On homogeneous, A, B gave identical results in every run."), std::string::npos) << md;
  EXPECT_EQ(md.find("A, B, C gave identical"), std::string::npos);
  EXPECT_TRUE(fs::exists(tmp.path / "a" / "aggregates.json"));
}

TEST(Harness, AggregatesAreTheStatisticsOfTheRows) {
  TempDir tmp;
  BenchPlan plan = small_plan();
  HarnessReport r = run_bench(plan, data(), fake_run, options_for(tmp.sub("a")));
  const nlohmann::json agg = nlohmann::json::parse(r.outputs.aggregates_json);
  // overall, variant A: 24 scenarios, half with one robot and half with two -> mean 1.5
  const auto& a = agg.at("overall").at(0);
  EXPECT_EQ("A", a.at("variant"));
  EXPECT_EQ(24, a.at("runs"));
  std::vector<double> robots;
  for (int k = 0; k < 12; ++k) robots.push_back(1.0);
  for (int k = 0; k < 12; ++k) robots.push_back(2.0);
  const Summary expected = summarize(robots);
  EXPECT_DOUBLE_EQ(1.5, a.at("metrics").at("robot_count").at("mean").get<double>());
  EXPECT_DOUBLE_EQ(*expected.sd, a.at("metrics").at("robot_count").at("sd").get<double>());
  EXPECT_DOUBLE_EQ(*expected.ci_low(), a.at("metrics").at("robot_count").at("ci95_low").get<double>());
  EXPECT_EQ(24, a.at("metrics").at("robot_count").at("count"));
  // variant C: first_appear is undefined on the 12 one-task scenarios, so 12 runs count
  const auto& c = agg.at("overall").at(2);
  EXPECT_EQ("C", c.at("variant"));
  EXPECT_EQ(12, c.at("metrics").at("first_appear").at("undefined"));
  EXPECT_EQ(12, c.at("metrics").at("first_appear").at("count"));
  // per family: 2 families x 3 variants; per set: 2 families x 4 sets x 3 variants, 3 runs each
  EXPECT_EQ(2u * 3, agg.at("families").size());
  ASSERT_EQ(2u * 4 * 3, agg.at("sets").size());
  const auto& set0 = agg.at("sets").at(0);
  EXPECT_EQ("homogeneous", set0.at("family"));
  EXPECT_EQ(1, set0.at("tasks"));
  EXPECT_EQ(1, set0.at("robots"));
  EXPECT_EQ(3, set0.at("runs"));
  EXPECT_DOUBLE_EQ(1.0, set0.at("metrics").at("robot_count").at("mean").get<double>());
  EXPECT_DOUBLE_EQ(0.0, set0.at("metrics").at("robot_count").at("sd").get<double>());
}

TEST(Harness, OneAndTwoThreadsGiveTheSameBytes) {
  TempDir tmp;
  BenchPlan plan = small_plan();
  run_bench(plan, data(), fake_run, options_for(tmp.sub("one"), 1));
  run_bench(plan, data(), fake_run, options_for(tmp.sub("two"), 2));
  expect_same_outputs(tmp.sub("one"), tmp.sub("two"));
}

TEST(Harness, ResumesFromALogCutAnywhere) {
  TempDir tmp;
  BenchPlan plan = small_plan();
  run_bench(plan, data(), fake_run, options_for(tmp.sub("full")));
  const std::string log = slurp(tmp.path / "full" / "runs.log");
  // cut the log at many points: inside the header, at line ends, inside lines (a torn line)
  int checked = 0;
  for (std::size_t cut = 0; cut <= log.size(); cut += 1 + log.size() / 37) {
    const std::string dir = tmp.sub("cut" + std::to_string(cut));
    fs::create_directories(dir);
    spit(fs::path(dir) / "runs.log", log.substr(0, cut));
    const std::string kept = log.substr(0, cut);
    const std::size_t header_end = log.find('\n');
    std::size_t complete = 0;
    if (cut > header_end) complete = static_cast<std::size_t>(std::count(kept.begin(), kept.end(), '\n')) - 1;
    g_calls = 0;
    HarnessReport r = run_bench(plan, data(), fake_run, options_for(dir, 2));
    EXPECT_EQ(complete, r.resumed) << "cut at " << cut;
    EXPECT_EQ(r.jobs - complete, static_cast<std::size_t>(g_calls.load())) << "cut at " << cut;
    expect_same_outputs(tmp.sub("full"), dir);
    ++checked;
  }
  EXPECT_GE(checked, 30);
  // a second run over a finished folder runs nothing and writes the same bytes
  g_calls = 0;
  HarnessReport again = run_bench(plan, data(), fake_run, options_for(tmp.sub("full")));
  EXPECT_EQ(0, g_calls.load());
  EXPECT_EQ(again.jobs, again.resumed);
}

TEST(Harness, DropsACorruptLineAndRedoesItsJob) {
  TempDir tmp;
  BenchPlan plan = small_plan();
  run_bench(plan, data(), fake_run, options_for(tmp.sub("full")));
  std::string log = slurp(tmp.path / "full" / "runs.log");
  // change one digit in the middle of the tenth line: its checksum no longer matches
  std::size_t pos = 0;
  for (int i = 0; i < 10; ++i) pos = log.find('\n', pos) + 1;
  const std::size_t digit = log.find_first_of("0123456789", pos + 20);
  log[digit] = log[digit] == '1' ? '2' : '1';
  fs::create_directories(tmp.sub("bad"));
  spit(tmp.path / "bad" / "runs.log", log);
  g_calls = 0;
  HarnessReport r = run_bench(plan, data(), fake_run, options_for(tmp.sub("bad")));
  EXPECT_EQ(1u, r.dropped_lines);
  EXPECT_EQ(1, g_calls.load());
  expect_same_outputs(tmp.sub("full"), tmp.sub("bad"));
}

TEST(Harness, RefusesAFolderOfAnotherStudy) {
  TempDir tmp;
  run_bench(small_plan(5), data(), fake_run, options_for(tmp.sub("a")));
  EXPECT_THROW(run_bench(small_plan(6), data(), fake_run, options_for(tmp.sub("a"))), Error);
}

// runs.log of the format before docs/model.md#result-schema: refused, saying why
TEST(Harness, RefusesTheLogOfAnOlderFormat) {
  TempDir tmp;
  const BenchPlan plan = small_plan();
  fs::create_directories(tmp.sub("old"));
  spit(tmp.path / "old" / "runs.log", "#dta-bench-log 1 " + plan.meta.fingerprint +
                                          "\n0,homogeneous,1,1,0,5,A,0.5,1,2,0123456789abcdef\n");
  try {
    run_bench(plan, data(), fake_run, options_for(tmp.sub("old")));
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("written by an older dta (#dta-bench-log 1)"), std::string::npos) << e.what();
  }
}

TEST(Harness, RefusesAFolderInUseByAnotherRun) {
  TempDir tmp;
  fs::create_directories(tmp.sub("busy"));
  // another process holds the folder's lock
  const int fd = ::open((tmp.path / "busy" / ".lock").c_str(), O_WRONLY | O_CREAT, 0644);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(0, ::flock(fd, LOCK_EX));
  try {
    run_bench(small_plan(), data(), fake_run, options_for(tmp.sub("busy")));
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("another dta bench is running"), std::string::npos) << e.what();
  }
  ::close(fd);
  EXPECT_NO_THROW(run_bench(small_plan(), data(), fake_run, options_for(tmp.sub("busy"))));
}

TEST(Harness, ShardsMergedEqualOneProcess) {
  TempDir tmp;
  BenchPlan plan = small_plan();
  run_bench(plan, data(), fake_run, options_for(tmp.sub("single")));
  std::vector<std::string> dirs;
  std::size_t total = 0;
  for (int i = 0; i < 3; ++i) {
    HarnessOptions o = options_for(tmp.sub("shard" + std::to_string(i)));
    o.shard = Shard{i, 3};
    total += run_bench(plan, data(), fake_run, o).jobs;
    dirs.push_back(o.out_dir);
  }
  EXPECT_EQ(plan.meta.jobs(), total);
  // in any order
  BenchOutputs merged = merge_results({dirs[2], dirs[0], dirs[1]});
  fs::create_directories(tmp.sub("merged"));
  write_outputs(tmp.sub("merged"), merged);
  expect_same_outputs(tmp.sub("single"), tmp.sub("merged"));
  // a missing shard is an error naming how many runs are missing
  try {
    merge_results({dirs[0], dirs[1]});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("runs are missing"), std::string::npos) << e.what();
  }
  // shards of another study do not merge
  HarnessOptions o = options_for(tmp.sub("other"));
  o.shard = Shard{0, 3};
  run_bench(small_plan(9), data(), fake_run, o);
  EXPECT_THROW(merge_results({dirs[0], dirs[1], dirs[2], tmp.sub("other")}), Error);
}

TEST(Harness, ARunnerErrorKeepsTheFinishedRows) {
  TempDir tmp;
  BenchPlan plan = small_plan();
  std::atomic<int> calls{0};
  JobRunner failing = [&](const Scenario& s, std::size_t v, std::uint64_t seed) {
    if (++calls == 20) throw Error("simulated failure");
    return fake_run(s, v, seed);
  };
  EXPECT_THROW(run_bench(plan, data(), failing, options_for(tmp.sub("a"))), Error);
  g_calls = 0;
  HarnessReport r = run_bench(plan, data(), fake_run, options_for(tmp.sub("a")));
  EXPECT_EQ(19u, r.resumed);
  EXPECT_EQ(r.jobs - 19, static_cast<std::size_t>(g_calls.load()));
  run_bench(plan, data(), fake_run, options_for(tmp.sub("b")));
  expect_same_outputs(tmp.sub("a"), tmp.sub("b"));
}

// A job of `ranks` ranks over in-process threads (the transport of benchmarks/transport.h):
// every rank calls run_bench with its plan and runner; what each returned or threw.
struct RankOutcome {
  HarnessReport report;
  std::string error;  // empty: it returned
};

std::vector<RankOutcome> run_over_ranks(int ranks, const std::string& dir,
                                        const std::function<JobRunner(int)>& runner_of,
                                        const std::function<BenchPlan(int)>& plan_of = {}) {
  ThreadTransportHub hub(ranks);
  std::vector<RankOutcome> out(static_cast<std::size_t>(ranks));
  std::vector<std::thread> threads;
  for (int r = 0; r < ranks; ++r) {
    threads.emplace_back([&, r] {
      std::unique_ptr<Transport> t = hub.endpoint(r);
      const BenchPlan plan = plan_of ? plan_of(r) : small_plan();
      HarnessOptions o = options_for(dir);
      o.transport = t.get();
      try {
        out[static_cast<std::size_t>(r)].report = run_bench(plan, data(), runner_of(r), o);
      } catch (const Error& e) {
        out[static_cast<std::size_t>(r)].error = e.what();
      }
    });
  }
  for (std::thread& t : threads) t.join();
  return out;
}

// fake_run, slowed so that every rank gets work
std::vector<std::optional<double>> slow_fake_run(const Scenario& s, std::size_t variant,
                                                 std::uint64_t seed) {
  std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return fake_run(s, variant, seed);
}

using testing_util::sorted_lines;

TEST(HarnessRanks, AnyNumberOfRanksWritesTheBytesOfOneProcess) {
  TempDir tmp;
  const BenchPlan plan = small_plan();
  run_bench(plan, data(), fake_run, options_for(tmp.sub("one")));
  for (int ranks : {2, 3, 5}) {
    const std::string dir = tmp.sub("ranks" + std::to_string(ranks));
    const std::vector<RankOutcome> out =
        run_over_ranks(ranks, dir, [](int) { return JobRunner(slow_fake_run); });
    std::size_t ran = 0;
    for (const RankOutcome& o : out) {
      EXPECT_EQ("", o.error);
      EXPECT_EQ(ranks, o.report.ranks);
      ran += o.report.ran;
    }
    // rank 0 counts every rank's runs; the others ran some of them
    EXPECT_EQ(plan.meta.jobs(), out[0].report.ran) << ranks << " ranks";
    EXPECT_LT(ran - out[0].report.ran, plan.meta.jobs());  // the others ran part, rank 0 the rest
    EXPECT_GT(out[0].report.chunks, 0u);
    for (int r = 1; r < ranks; ++r) {
      EXPECT_TRUE(out[static_cast<std::size_t>(r)].report.outputs.runs_csv.empty());
      EXPECT_GT(out[static_cast<std::size_t>(r)].report.ran, 0u) << "rank " << r << " of " << ranks;
    }
    expect_same_outputs(tmp.sub("one"), dir);
    EXPECT_EQ(sorted_lines(slurp(tmp.path / "one" / "runs.log")),
              sorted_lines(slurp(fs::path(dir) / "runs.log")));
  }
}

TEST(HarnessRanks, ResumesTheLogOfOneProcess) {
  TempDir tmp;
  const BenchPlan plan = small_plan();
  run_bench(plan, data(), fake_run, options_for(tmp.sub("one")));
  const std::string log = slurp(tmp.path / "one" / "runs.log");
  // the header and 20 rows, then a torn row
  std::size_t cut = 0;
  for (int lines = 0; lines < 21; ++lines) cut = log.find('\n', cut) + 1;
  const std::string dir = tmp.sub("resumed");
  fs::create_directories(dir);
  spit(fs::path(dir) / "runs.log", log.substr(0, cut + 9));
  const std::vector<RankOutcome> out =
      run_over_ranks(3, dir, [](int) { return JobRunner(slow_fake_run); });
  EXPECT_EQ("", out[0].error);
  EXPECT_EQ(20u, out[0].report.resumed);
  EXPECT_EQ(1u, out[0].report.dropped_lines);
  EXPECT_EQ(plan.meta.jobs() - 20, out[0].report.ran);
  expect_same_outputs(tmp.sub("one"), dir);
}

TEST(HarnessRanks, ARankThatFailsStopsTheJobAndItsLogResumes) {
  TempDir tmp;
  const BenchPlan plan = small_plan();
  run_bench(plan, data(), fake_run, options_for(tmp.sub("one")));
  const std::string dir = tmp.sub("failed");
  const std::vector<RankOutcome> out = run_over_ranks(3, dir, [](int rank) {
    if (rank != 2) return JobRunner(slow_fake_run);
    auto calls = std::make_shared<std::atomic<int>>(0);
    return JobRunner([calls](const Scenario& s, std::size_t v, std::uint64_t seed) {
      if (++*calls == 4) throw Error("simulated failure");
      return slow_fake_run(s, v, seed);
    });
  });
  // rank 0 names the rank and its error; every rank stops with an error
  EXPECT_NE(std::string::npos, out[0].error.find("rank 2: simulated failure")) << out[0].error;
  EXPECT_NE(std::string::npos, out[1].error.find("rank 1 stopped")) << out[1].error;
  EXPECT_NE(std::string::npos, out[2].error.find("simulated failure")) << out[2].error;
  EXPECT_FALSE(fs::exists(fs::path(dir) / "runs.csv"));
  // the same study again, on one process, finishes from the log with the same bytes
  const HarnessReport r = run_bench(plan, data(), fake_run, options_for(dir));
  EXPECT_GT(r.resumed, 0u);
  EXPECT_EQ(0u, r.dropped_lines);
  expect_same_outputs(tmp.sub("one"), dir);
}

TEST(HarnessRanks, ARankOfAnotherStudyStopsTheJob) {
  TempDir tmp;
  const std::vector<RankOutcome> out = run_over_ranks(
      2, tmp.sub("mixed"), [](int) { return JobRunner(slow_fake_run); },
      [](int rank) { return small_plan(rank == 0 ? 5 : 6); });
  EXPECT_NE(std::string::npos, out[0].error.find("rank 1 runs another study")) << out[0].error;
  EXPECT_NE(std::string::npos, out[1].error.find("rank 1 stopped")) << out[1].error;
  EXPECT_FALSE(fs::exists(fs::path(tmp.sub("mixed")) / "runs.csv"));
}

TEST(HarnessRanks, RankZeroFailingBeforeItHandsOutWorkReleasesTheOthers) {
  TempDir tmp;
  // the folder holds another study's log: rank 0 refuses it before any chunk
  run_bench(small_plan(6), data(), fake_run, options_for(tmp.sub("other")));
  const std::vector<RankOutcome> out =
      run_over_ranks(3, tmp.sub("other"), [](int) { return JobRunner(slow_fake_run); });
  EXPECT_NE(std::string::npos, out[0].error.find("holds runs of another study")) << out[0].error;
  EXPECT_NE(std::string::npos, out[1].error.find("rank 1 stopped")) << out[1].error;
  EXPECT_NE(std::string::npos, out[2].error.find("rank 2 stopped")) << out[2].error;
}

TEST(ThreadTransport, KeepsTheOrderOfOneSendersMessages) {
  ThreadTransportHub hub(3);
  std::unique_ptr<Transport> a = hub.endpoint(1), b = hub.endpoint(2), zero = hub.endpoint(0);
  EXPECT_EQ(3, zero->size());
  EXPECT_EQ(2, b->rank());
  a->send(0, "a1");
  b->send(0, "b1");
  a->send(0, "a2");
  std::vector<std::string> from_a;
  for (int i = 0; i < 3; ++i) {
    const TransportMessage m = receive_blocking(*zero);
    if (m.from == 1)
      from_a.push_back(m.bytes);
    else
      EXPECT_EQ("b1", m.bytes);
  }
  EXPECT_EQ((std::vector<std::string>{"a1", "a2"}), from_a);
  EXPECT_FALSE(zero->receive(std::chrono::milliseconds(1)).has_value());
  EXPECT_THROW(a->send(3, "x"), Error);
  EXPECT_THROW(hub.endpoint(-1), Error);
  EXPECT_THROW(ThreadTransportHub(0), Error);
}

TEST(BenchResults, RowsRoundTrip) {
  BenchPlan plan = small_plan();
  RunRow row;
  row.job = 7;
  row.family = 1;
  row.index = 1;
  row.scenario_seed = 12345678901234567ULL;
  row.variant = 1;
  row.run.scenario = "a,\"b\".txt";  // quoted in the row
  row.run.allocator = "UF";
  row.run.run_seed = 42;
  row.run.tasks = 3;
  row.run.robots = 2;
  row.values = {0.1, std::nullopt, 1e-300};
  const std::string line = format_row(plan.meta, row);
  EXPECT_EQ("7,any,1,12345678901234567,B,\"a,\"\"b\"\".txt\",UF,42,3,2,0.1,,1e-300", line);
  EXPECT_EQ(row, parse_row(plan.meta, line, "here"));
  EXPECT_THROW(parse_row(plan.meta, "7,any,1,5,B,s,UF,42,3,2,0.1,", "here"), Error);    // a field short
  EXPECT_THROW(parse_row(plan.meta, "7,none,1,5,B,s,UF,42,3,2,0.1,,1", "here"), Error);  // unknown family
  EXPECT_THROW(parse_row(plan.meta, "8,any,1,5,B,s,UF,42,3,2,0.1,,1", "here"), Error);   // job of another variant
  EXPECT_THROW(parse_row(plan.meta, "7,any,1,5,B,s,RS,42,3,2,0.1,,1", "here"), Error);   // not B's allocator
  EXPECT_THROW(parse_row(plan.meta, "7,any,1,5,B,s,UF,42,3,2,x,,1", "here"), Error);     // not a number
  EXPECT_THROW(parse_row(plan.meta, "7,any,1,5,B,\"s,UF,42,3,2,0.1,,1", "here"), Error); // a quote not closed
}

// bench.json of the format before docs/model.md#result-schema: refused, saying why
TEST(BenchResults, RefusesTheDescriptionOfAnOlderFormat) {
  const BenchPlan plan = small_plan();
  std::string json = meta_to_json(plan.meta, Shard{}, 0);
  EXPECT_EQ(plan.meta.allocators, meta_from_json(json, "bench.json").first.allocators);
  const std::size_t at = json.find("\"dta-bench-2\"");
  ASSERT_NE(at, std::string::npos) << json;
  json.replace(at, 13, "\"dta-bench-1\"");
  try {
    meta_from_json(json, "old/bench.json");
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("old/bench.json: written by an older dta (format dta-bench-1"), std::string::npos)
        << e.what();
  }
}

TEST(BenchResults, ShardText) {
  EXPECT_EQ((Shard{2, 5}), parse_shard("2/5"));
  EXPECT_EQ("2/5", to_string(Shard{2, 5}));
  EXPECT_THROW(parse_shard("5/5"), Error);
  EXPECT_THROW(parse_shard("1"), Error);
  EXPECT_THROW(parse_shard("a/3"), Error);
}

}  // namespace
}  // namespace dta
