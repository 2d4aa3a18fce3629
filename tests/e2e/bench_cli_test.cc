// End-to-end tests of `dta generate`, `dta bench` and `dta merge` with the real binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>

#include "tests/e2e/run_dta.h"

namespace dta::testing {
namespace {

namespace fs = std::filesystem;

std::map<std::string, std::string> folder(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out[e.path().filename().string()] = read_file(e.path().string());
  return out;
}

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

const std::vector<std::string> kOutputs = {"runs.csv", "aggregates.json", "tables.md", "bench.json"};

void expect_same_outputs(const std::string& a, const std::string& b) {
  for (const std::string& f : kOutputs) EXPECT_EQ(read_file(a + "/" + f), read_file(b + "/" + f)) << f;
}

TEST(GenerateCli, PositionalAndFlagFormsWriteTheSameFiles) {
  const std::string a = temp_dir() + "/a", b = temp_dir() + "/b";
  CommandResult r1 = run_dta({"generate", "1,2,5", "1,2", "BOMB", "0", "--count", "3", "--out", a});
  ASSERT_EQ(0, r1.exit_code) << r1.err;
  EXPECT_NE(r1.out.find("wrote 18 scenarios"), std::string::npos) << r1.out;
  CommandResult r2 = run_dta(
      {"generate", "--tasks", "1,2,5", "--robots", "1,2", "--family", "BOMB", "--count", "3", "--out", b, "--quiet"});
  ASSERT_EQ(0, r2.exit_code) << r2.err;
  EXPECT_EQ("", r2.out + r2.err);  // --quiet: the files, nothing printed
  auto fa = folder(a), fb = folder(b);
  EXPECT_EQ(fa, fb);
  ASSERT_EQ(3u * 2 * 3 + 1, fa.size());
  // the manifest lists every file with its parameters and seed
  const std::string manifest = fa["manifest.csv"];
  EXPECT_EQ(0u, manifest.find("file,family,tasks,robots,index,seed\nbomb_t1_r1_i000_s1.txt,bomb,1,1,0,"));
  EXPECT_EQ(18u + 1, lines(manifest));
  EXPECT_NE(fa["bomb_t5_r2_i002_s1.txt"].find("capability<BOMB>"), std::string::npos);
}

TEST(GenerateCli, CentralMultiAreaAndSeeds) {
  const std::string a = temp_dir() + "/a", b = temp_dir() + "/b", c = temp_dir() + "/c";
  ASSERT_EQ(0, run_dta({"generate", "2", "3", "MULTI", "1", "--count", "2", "--seed", "9", "--out", a}).exit_code);
  ASSERT_EQ(0, run_dta({"generate", "--tasks", "2", "--robots", "3", "--family", "MULTI", "--central", "--count", "2",
                        "--seed", "9", "--out", b}).exit_code);
  EXPECT_EQ(folder(a), folder(b));
  const std::string s = read_file(a + "/multi_central_t2_r3_i000_s9.txt");
  EXPECT_NE(s.find("pt<400.0, 300.0>"), std::string::npos) << s;
  // another seed, other contents; a larger area is written into the files
  ASSERT_EQ(0, run_dta({"generate", "--tasks", "2", "--robots", "3", "--family", "ANY", "--count", "1", "--seed", "10",
                        "--area", "2000x1000", "--out", c}).exit_code);
  EXPECT_EQ(0u, read_file(c + "/any_t2_r3_i000_s10.txt").find("area<2000"));
}

TEST(GenerateCli, BadInputIsAClearError) {
  CommandResult r = run_dta({"generate", "1,2", "1", "LASER", "0", "--out", temp_dir()});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(r.err.find("capability mode 'LASER'"), std::string::npos) << r.err;
  r = run_dta({"generate", "1,x", "1", "ANY", "0", "--out", temp_dir()});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(r.err.find("tasks: 'x'"), std::string::npos) << r.err;
  r = run_dta({"generate", "1", "1", "ANY", "2", "--out", temp_dir()});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(r.err.find("CENTRAL must be 0 or 1"), std::string::npos) << r.err;
  r = run_dta({"generate", "1", "1", "ANY", "0", "--family", "ANY", "--out", temp_dir()});
  EXPECT_EQ(1, r.exit_code);
  r = run_dta({"generate", "--family", "ANY", "--area", "800by600", "--out", temp_dir()});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(r.err.find("WIDTHxHEIGHT"), std::string::npos) << r.err;
}

// the study's comparison, reduced to 2 scenarios per set: 4 families x 7 x 4 sets x 2 x 4 allocators
TEST(BenchCli, ComparisonReducedWritesEveryOutput) {
  const std::string out = temp_dir() + "/cmp";
  CommandResult r = run_dta({"bench", "comparison", "--count", "2", "--threads", "2", "--out", out});
  ASSERT_EQ(0, r.exit_code) << r.err;
  const std::size_t runs = 4u * 7 * 4 * 2 * 4;
  EXPECT_EQ(runs + 1, lines(read_file(out + "/runs.csv")));
  EXPECT_EQ(0u, read_file(out + "/runs.csv")
                    .find("job,family,index,scenario_seed,variant,scenario,allocator,run_seed,tasks,robots,reactivity,"));
  EXPECT_NE(read_file(out + "/runs.csv").find("\n0,homogeneous,0,"), std::string::npos);
  EXPECT_NE(read_file(out + "/aggregates.json").find("\"sets\""), std::string::npos);
  EXPECT_NE(read_file(out + "/bench.json").find("\"suite\": \"comparison\""), std::string::npos);
  const std::string md = read_file(out + "/tables.md");
  for (const char* heading : {"## Homogeneous (BOMB)", "## Heterogeneous, randomly placed (ANY)",
                              "## Heterogeneous, centrally located", "## Heterogeneous, multi-capable (MULTI)",
                              "### reactivity (cycles)", "### fairness"}) {
    EXPECT_NE(md.find(heading), std::string::npos) << heading;
  }
  for (const char* row : {"| UF |", "| RS |", "| CNP |", "| KS |"}) EXPECT_NE(md.find(row), std::string::npos) << row;
  // the tables go to stdout, then the final line with runs, wall time and rate
  EXPECT_NE(r.out.find("## Homogeneous (BOMB)"), std::string::npos);
  EXPECT_NE(r.out.find("bench comparison: 896 runs (896 run now, 0 resumed) in "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("runs/s"), std::string::npos);
  // the same command again resumes: nothing left to run, same bytes
  const std::string before = read_file(out + "/runs.csv");
  r = run_dta({"bench", "comparison", "--count", "2", "--threads", "1", "--out", out, "--quiet"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_NE(r.out.find("896 runs (0 run now, 896 resumed)"), std::string::npos) << r.out;
  EXPECT_EQ(before, read_file(out + "/runs.csv"));
}

TEST(BenchCli, OneAndTwoThreadsGiveTheSameBytes) {
  const std::string a = temp_dir() + "/t1", b = temp_dir() + "/t2";
  ASSERT_EQ(0, run_dta({"bench", "weights", "--count", "1", "--threads", "1", "--out", a, "--quiet"}).exit_code);
  ASSERT_EQ(0, run_dta({"bench", "weights", "--count", "1", "--threads", "2", "--out", b, "--quiet"}).exit_code);
  expect_same_outputs(a, b);
}

TEST(BenchCli, ShardsMergedEqualOneProcess) {
  const std::string root = temp_dir();
  const std::vector<std::string> common = {"bench", "knapsack", "--count", "2", "--quiet"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = common;
    args.insert(args.end(), extra.begin(), extra.end());
    return run_dta(args);
  };
  ASSERT_EQ(0, with({"--out", root + "/single"}).exit_code);
  for (int i = 0; i < 3; ++i) {
    CommandResult r = with({"--shard", std::to_string(i) + "/3", "--out", root + "/s" + std::to_string(i)});
    ASSERT_EQ(0, r.exit_code) << r.err;
  }
  CommandResult m = run_dta({"merge", root + "/s1", root + "/s0", root + "/s2", "--out", root + "/merged", "--quiet"});
  ASSERT_EQ(0, m.exit_code) << m.err;
  EXPECT_NE(m.out.find("merged 112 runs from 3 folders"), std::string::npos) << m.out;
  expect_same_outputs(root + "/single", root + "/merged");
  // a missing shard is refused
  m = run_dta({"merge", root + "/s0", root + "/s1", "--out", root + "/partial"});
  EXPECT_EQ(1, m.exit_code);
  EXPECT_NE(m.err.find("runs are missing"), std::string::npos) << m.err;
}

TEST(BenchCli, ScenariosFromAFolderGiveTheRunsOfGeneration) {
  const std::string root = temp_dir();
  ASSERT_EQ(0, run_dta({"generate", "--family", "BOMB", "--count", "1", "--out", root + "/scen"}).exit_code);
  ASSERT_EQ(0, run_dta({"bench", "knapsack", "--scenarios", root + "/scen", "--out", root + "/files", "--quiet"}).exit_code);
  ASSERT_EQ(0, run_dta({"bench", "knapsack", "--count", "1", "--out", root + "/gen", "--quiet"}).exit_code);
  // the same scenarios (same seeds, same family) read back from text give the same rows; the
  // scenario column names a generated scenario by the file `dta generate` writes for it
  std::string files = read_file(root + "/files/runs.csv");
  const std::string prefix = "," + root + "/scen/";
  ASSERT_NE(files.find(prefix + "bomb_t1_r1_i000_s1.txt,UF,"), std::string::npos) << files.substr(0, 600);
  for (std::size_t at; (at = files.find(prefix)) != std::string::npos;) files.replace(at, prefix.size(), ",");
  EXPECT_EQ(read_file(root + "/gen/runs.csv"), files);
  // a manifest whose counts are not the file's is refused, naming the file
  std::string manifest = read_file(root + "/scen/manifest.csv");
  const std::string row = "bomb_t2_r1_i000_s1.txt,bomb,2,1,";
  ASSERT_NE(manifest.find(row), std::string::npos);
  manifest.replace(manifest.find(row), row.size(), "bomb_t2_r1_i000_s1.txt,bomb,5,1,");
  write_file(root + "/scen/manifest.csv", manifest);
  CommandResult r = run_dta({"bench", "knapsack", "--scenarios", root + "/scen", "--out", root + "/bad", "--quiet"});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(r.err.find("bomb_t2_r1_i000_s1.txt: has 2 tasks and 1 robots, but the manifest says 5 and 1"),
            std::string::npos)
      << r.err;
}

TEST(BenchCli, TheDefaultConfigGivesTheDefaultRuns) {
  const std::string root = temp_dir();
  CommandResult r = run_dta({"bench", "knapsack", "--count", "1", "--config",
                             std::string(DTA_DATA_DIR) + "/configs/default.cfg", "--out", root + "/cfg", "--no-progress"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_NE(r.err.find("MobileRobotType is ignored"), std::string::npos) << r.err;
  // --quiet drops the notes
  r = run_dta({"bench", "knapsack", "--count", "1", "--config", std::string(DTA_DATA_DIR) + "/configs/default.cfg",
               "--out", root + "/cfg", "--quiet"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_EQ("", r.err);
  ASSERT_EQ(0, run_dta({"bench", "knapsack", "--count", "1", "--out", root + "/plain", "--quiet"}).exit_code);
  EXPECT_EQ(read_file(root + "/plain/runs.csv"), read_file(root + "/cfg/runs.csv"));
  // the configuration is part of the study's identity
  EXPECT_NE(read_file(root + "/cfg/bench.json").find("default.cfg"), std::string::npos);
}

TEST(BenchCli, ProximitySuiteNotesIdenticalSettings) {
  const std::string out = temp_dir() + "/prox";
  CommandResult r = run_dta({"bench", "proximity", "--count", "1", "--out", out, "--quiet"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  const std::string md = read_file(out + "/tables.md");
  EXPECT_NE(md.find("## Notes"), std::string::npos);
  EXPECT_NE(md.find("docs/model.md#utility-function"), std::string::npos);
  EXPECT_NE(md.find("| UF sigmoid m=166.67 s=150 |"), std::string::npos);
}

TEST(BenchCli, BadInputIsAClearError) {
  CommandResult r = run_dta({"bench", "nosuch", "--out", temp_dir()});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(r.err.find("unknown suite 'nosuch'; the suites are comparison, weights, proximity, knapsack"),
            std::string::npos)
      << r.err;
  r = run_dta({"bench", "knapsack", "--shard", "3/3", "--out", temp_dir()});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(r.err.find("shard"), std::string::npos) << r.err;
  // a folder holding another study's runs is refused, not mixed
  const std::string out = temp_dir() + "/x";
  ASSERT_EQ(0, run_dta({"bench", "knapsack", "--count", "1", "--out", out, "--quiet"}).exit_code);
  r = run_dta({"bench", "knapsack", "--count", "1", "--seed", "2", "--out", out, "--quiet"});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(r.err.find("another study"), std::string::npos) << r.err;
}

TEST(ReproduceCli, WritesTheReportBesideTheStudyAndResumes) {
  const std::string out = temp_dir() + "/repro";
  CommandResult r = run_dta({"reproduce", "--count", "1", "--threads", "2", "--no-progress", "--out", out});
  ASSERT_EQ(0, r.exit_code) << r;
  const std::string md = read_file(out + "/reproduction.md");
  EXPECT_EQ(0u, r.out.find(md)) << r;  // the report, then the final line
  EXPECT_NE(r.out.find("reproduce: report in " + out + "/reproduction.md"), std::string::npos) << r;
  EXPECT_NE(md.find("Reproduce with `dta reproduce --count 1`"), std::string::npos);
  for (const char* table : {"5.1", "5.2", "5.3", "5.4", "5.5", "5.6", "5.7"}) {
    EXPECT_NE(md.find(std::string("## Table ") + table + ": "), std::string::npos) << table;
  }
  // the study's UF reactivity of Table 5.4 beside ours
  EXPECT_NE(md.find("| UF | reactivity (cycles) | 259.1 | "), std::string::npos);
  // nine findings, each with a verdict
  std::size_t verdicts = 0;
  for (const char* v : {"| reproduced |", "| not reproduced |", "| partly ("}) {
    for (std::size_t at = md.find(v); at != std::string::npos; at = md.find(v, at + 1)) ++verdicts;
  }
  EXPECT_EQ(9u, verdicts) << md.substr(0, 3000);
  for (const char* suite : {"comparison", "knapsack", "weights", "proximity"}) {
    EXPECT_FALSE(read_file(out + "/" + suite + "/aggregates.json").empty()) << suite;
  }
  // the same command resumes every suite and writes the same report
  r = run_dta({"reproduce", "--count", "1", "--threads", "1", "--no-progress", "--out", out, "--quiet"});
  ASSERT_EQ(0, r.exit_code) << r;
  EXPECT_EQ(0u, r.out.find("reproduce: report in ")) << r;
  EXPECT_EQ(md, read_file(out + "/reproduction.md"));
  // the sensitivity study adds the comparison suite under each changed option
  r = run_dta({"reproduce", "--count", "1", "--sensitivity", "--no-progress", "--out", out, "--quiet"});
  ASSERT_EQ(0, r.exit_code) << r;
  const std::string with = read_file(out + "/reproduction.md");
  EXPECT_NE(with.find("Reproduce with `dta reproduce --count 1 --sensitivity`"), std::string::npos);
  EXPECT_NE(with.find("## Sensitivity"), std::string::npos);
  for (const char* dir : {"horizon-5000", "horizon-20000", "auction-1", "auction-50", "re-auction-200"}) {
    EXPECT_TRUE(fs::exists(out + "/sensitivity/" + dir + "/aggregates.json")) << dir;
  }
  // a malformed file of the study's numbers is named, before any run
  write_file(out + "-bad.json", "{\"tables\": 1}");
  r = run_dta({"reproduce", "--count", "1", "--study", out + "-bad.json", "--out", out + "-none"});
  EXPECT_EQ(1, r.exit_code) << r;
  EXPECT_NE(r.err.find(out + "-bad.json: "), std::string::npos) << r;
  EXPECT_FALSE(fs::exists(out + "-none"));
}

}  // namespace
}  // namespace dta::testing
