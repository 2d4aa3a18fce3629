// End-to-end tests of `dta bench`'s grid flags (docs/model.md#choosing-the-grid), its --format,
// and the run-seed spellings of `dta run` and `dta gap`, with the real binary.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "tests/e2e/run_dta.h"

namespace dta::testing {
namespace {

std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, sep);) out.push_back(f);
  return out;
}

// the rows of a CSV text as field vectors, the header first
std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) rows.push_back(split(line, ','));
  return rows;
}

// the values of column `name` over the data rows
std::vector<std::string> column(const std::vector<std::vector<std::string>>& rows, const std::string& name) {
  const auto& h = rows.at(0);
  const auto at = static_cast<std::size_t>(std::find(h.begin(), h.end(), name) - h.begin());
  EXPECT_LT(at, h.size()) << name;
  std::vector<std::string> out;
  for (std::size_t i = 1; i < rows.size() && at < h.size(); ++i) out.push_back(rows[i].at(at));
  return out;
}

std::set<std::string> distinct(const std::vector<std::string>& v) { return {v.begin(), v.end()}; }

const std::vector<std::string> kQuiet = {"--quiet", "--no-progress"};

CommandResult bench(std::vector<std::string> args) {
  args.insert(args.begin(), "bench");
  args.insert(args.end(), kQuiet.begin(), kQuiet.end());
  return run_dta(args);
}

TEST(BenchGridCli, FlagsChooseFamiliesCountsAndAllocators) {
  const std::string out = temp_dir() + "/grid";
  CommandResult r = bench({"--family", "homogeneous,MULTI_central", "--tasks", "2,5", "--robots", "1,3", "--count", "2",
                           "--allocator", "uf,greedy", "--out", out});
  ASSERT_EQ(0, r.exit_code) << r;
  const auto rows = csv_rows(read_file(out + "/runs.csv"));
  ASSERT_EQ(1u + 2 * 2 * 2 * 2 * 2, rows.size());
  EXPECT_EQ((std::set<std::string>{"homogeneous", "multi_central"}), distinct(column(rows, "family")));
  EXPECT_EQ((std::set<std::string>{"2", "5"}), distinct(column(rows, "tasks")));
  EXPECT_EQ((std::set<std::string>{"1", "3"}), distinct(column(rows, "robots")));
  EXPECT_EQ((std::set<std::string>{"0", "1"}), distinct(column(rows, "index")));
  EXPECT_EQ((std::set<std::string>{"UF", "greedy"}), distinct(column(rows, "variant")));
  // the tables say the grid is not the preset's
  const std::string md = read_file(out + "/tables.md");
  EXPECT_NE(md.find("chosen grid: families homogeneous, multi_central; tasks 2,5; robots 1,3; allocators UF, greedy"),
            std::string::npos)
      << md.substr(0, 300);
  EXPECT_NE(md.find("## multi_central (generated)"), std::string::npos);
  // the same command resumes; another grid in that folder is refused
  r = bench({"--family", "homogeneous,MULTI_central", "--tasks", "2,5", "--robots", "1,3", "--count", "2", "--allocator",
             "uf,greedy", "--out", out});
  ASSERT_EQ(0, r.exit_code) << r;
  EXPECT_NE(r.out.find("(0 run now, 32 resumed)"), std::string::npos) << r;
  r = bench({"--family", "homogeneous", "--tasks", "2,5", "--robots", "1,3", "--count", "2", "--out", out});
  EXPECT_EQ(1, r.exit_code) << r;
  EXPECT_NE(r.err.find("another study"), std::string::npos) << r;
}

TEST(BenchGridCli, AGridSpelledTwoWaysGivesTheSameRows) {
  const std::string root = temp_dir();
  // the suite's own family named by the suite and by the generator, and the preset alone
  const std::vector<std::string> grid = {"--tasks", "1,2", "--robots", "1,2", "--count", "2"};
  auto with = [&](const std::string& dir, std::vector<std::string> extra) {
    std::vector<std::string> args = {"knapsack", "--out", root + "/" + dir};
    args.insert(args.end(), grid.begin(), grid.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return bench(args);
  };
  ASSERT_EQ(0, with("preset", {}).exit_code);
  ASSERT_EQ(0, with("suite-name", {"--family", "homogeneous"}).exit_code);
  ASSERT_EQ(0, with("generator-name", {"--family", "bomb", "--allocator", "UF,ks"}).exit_code);
  const std::string preset = read_file(root + "/preset/runs.csv");
  EXPECT_EQ(preset, read_file(root + "/suite-name/runs.csv"));
  EXPECT_EQ(preset, read_file(root + "/generator-name/runs.csv"));
  // the old spelling of --count gives the same rows, with a note
  CommandResult r = bench({"knapsack", "--tasks", "1,2", "--robots", "1,2", "--scenarios-per-set", "2", "--out",
                           root + "/old"});
  ASSERT_EQ(0, r.exit_code) << r;
  EXPECT_NE(r.err.find("--scenarios-per-set is deprecated; use --count"), std::string::npos) << r;
  EXPECT_EQ(preset, read_file(root + "/old/runs.csv"));
}

TEST(BenchGridCli, AllocatorKeepsTheSuitesVariantsOfEach) {
  const std::string out = temp_dir() + "/w";
  CommandResult r = bench({"weights", "--allocator", "cnp,uf", "--family", "random", "--tasks", "5", "--robots", "2",
                           "--count", "1", "--out", out});
  ASSERT_EQ(0, r.exit_code) << r;
  const auto rows = csv_rows(read_file(out + "/runs.csv"));
  // one scenario: CNP first, then the five weight sets of UF, in the suite's order
  const std::vector<std::string> expected = {"CNP",
                                             "UF w=0.25/0.25/0.25/0.25",
                                             "UF proximity 0.50",
                                             "UF priority 0.50",
                                             "UF suitability 0.50",
                                             "UF rarity 0.50"};
  EXPECT_EQ(expected, column(rows, "variant"));
}

TEST(BenchGridCli, RunOptionsReachTheRuns) {
  const std::string root = temp_dir();
  const std::vector<std::string> grid = {"--family", "ANY", "--tasks", "10", "--robots", "3", "--count", "2",
                                         "--allocator", "uf,cnp"};
  auto with = [&](const std::string& dir, std::vector<std::string> extra) {
    std::vector<std::string> args = grid;
    args.insert(args.end(), {"--out", root + "/" + dir});
    args.insert(args.end(), extra.begin(), extra.end());
    return bench(args);
  };
  ASSERT_EQ(0, with("plain", {}).exit_code);
  ASSERT_EQ(0, with("short", {"--max-cycles", "40"}).exit_code);
  ASSERT_EQ(0, with("lossy", {"--message-loss", "0.5"}).exit_code);
  const auto plain = csv_rows(read_file(root + "/plain/runs.csv"));
  const auto short_run = csv_rows(read_file(root + "/short/runs.csv"));
  const auto lossy = csv_rows(read_file(root + "/lossy/runs.csv"));
  for (const std::string& c : column(short_run, "cycles_run")) EXPECT_LE(std::stoi(c), 40);
  EXPECT_NE(column(plain, "cycles_run"), column(short_run, "cycles_run"));
  std::size_t dropped = 0;
  for (const std::string& d : column(lossy, "messages_dropped")) dropped += std::stoul(d);
  EXPECT_GT(dropped, 0u);
  for (const std::string& d : column(plain, "messages_dropped")) EXPECT_EQ("0", d);
  // and are part of the study's identity
  EXPECT_NE(read_file(root + "/short/bench.json").find("\"40\""), std::string::npos);
}

TEST(BenchGridCli, FormatPicksStandardOutput) {
  const std::string out = temp_dir() + "/f";
  const std::vector<std::string> grid = {"bench", "knapsack", "--tasks", "2", "--robots", "1", "--count", "2",
                                         "--no-progress", "--out", out};
  auto with = [&](const std::string& format) {
    std::vector<std::string> args = grid;
    args.insert(args.end(), {"--format", format});
    return run_dta(args);
  };
  CommandResult r = with("csv");
  ASSERT_EQ(0, r.exit_code) << r;
  EXPECT_EQ(read_file(out + "/runs.csv"), r.out);
  EXPECT_NE(r.err.find("bench knapsack: 4 runs"), std::string::npos) << r;
  r = with("json");
  ASSERT_EQ(0, r.exit_code) << r;
  EXPECT_EQ(read_file(out + "/aggregates.json"), r.out);
  r = with("md");
  ASSERT_EQ(0, r.exit_code) << r;
  EXPECT_EQ(0u, r.out.find(read_file(out + "/tables.md"))) << r;
  EXPECT_NE(r.out.find("bench knapsack: 4 runs"), std::string::npos) << r;
  r = with("html");
  EXPECT_EQ(2, r.exit_code) << r;
  EXPECT_NE(r.err.find("--format"), std::string::npos) << r;
}

TEST(BenchGridCli, BadGridsAreClearErrors) {
  const std::string out = temp_dir() + "/bad";
  CommandResult r = bench({"--family", "nosuch", "--out", out});
  EXPECT_EQ(1, r.exit_code) << r;
  EXPECT_NE(r.err.find("--family 'nosuch': neither a suite family"), std::string::npos) << r;
  r = bench({"--family", "homogeneous,BOMB", "--out", out});
  EXPECT_EQ(1, r.exit_code) << r;
  EXPECT_NE(r.err.find("names the family homogeneous twice"), std::string::npos) << r;
  r = bench({"--allocator", "uf,UF", "--out", out});
  EXPECT_EQ(1, r.exit_code) << r;
  EXPECT_NE(r.err.find("--allocator: UF is named twice"), std::string::npos) << r;
  r = bench({"--allocator", "nosuch", "--out", out});
  EXPECT_EQ(1, r.exit_code) << r;
  EXPECT_NE(r.err.find("unknown allocator 'nosuch'"), std::string::npos) << r;
  r = bench({"--tasks", "0", "--out", out});
  EXPECT_EQ(1, r.exit_code) << r;
  EXPECT_NE(r.err.find("--tasks"), std::string::npos) << r;
  r = bench({"--count", "0", "--out", out});
  EXPECT_EQ(2, r.exit_code) << r;
  EXPECT_NE(r.err.find("--count"), std::string::npos) << r;
}

// the options of the reproduction's sensitivity study are flags for users too
// (docs/model.md#the-reproduction-report): the generator's appear window, CNP's re-opening and
// bid energy, reactivity's origin; bad values are named by their flag
TEST(SensitivityFlagsCli, AppearWindowReopenLimitBidEnergyReactivity) {
  const std::string dir = temp_dir() + "/sens";
  const std::vector<std::string> grid = {"--family", "random", "--tasks", "10", "--robots", "2",
                                         "--count",  "3",      "--allocator", "cnp"};
  auto with = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = grid;
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"--out", dir + "/" + name, "--format", "csv"});
    CommandResult r = bench(args);
    EXPECT_EQ(0, r.exit_code) << r;
    return csv_rows(r.out);
  };
  const auto base = with("base", {});
  ASSERT_EQ(1u + 3, base.size());
  // the same scenarios with the appear times halved: other runs
  EXPECT_NE(column(base, "reactivity"), column(with("window", {"--appear-window", "1250"}), "reactivity"));
  // no re-opening: nobody's call is repeated, so fewer calls for proposals
  const auto never = with("never", {"--reopen-limit", "0"});
  long base_calls = 0, never_calls = 0;
  for (const std::string& v : column(base, "msg_call_for_proposals")) base_calls += std::stol(v);
  for (const std::string& v : column(never, "msg_call_for_proposals")) never_calls += std::stol(v);
  EXPECT_LT(never_calls, base_calls);
  EXPECT_EQ(4u, with("energy", {"--bid-energy", "ignore", "--endurance", "300"}).size());
  EXPECT_EQ(4u, with("cycle", {"--reactivity-from", "cycle"}).size());

  struct Bad {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Bad> bad = {
      {{"--bid-energy", "maybe"}, "--bid-energy: unknown bid-energy 'maybe' (valid: check, ignore)"},
      {{"--reactivity-from", "start"}, "--reactivity-from: unknown reactivity origin 'start'"},
      {{"--reopen-limit", "-3"}, "cnp_reopen_limit = -3 must be -1 (no limit) or at least 0"},
      {{"--appear-window", "0"}, "--appear-window: generator: the appear window must be a positive number"},
  };
  for (const Bad& b : bad) {
    std::vector<std::string> args = grid;
    args.insert(args.end(), b.args.begin(), b.args.end());
    args.insert(args.end(), {"--out", dir + "/bad"});
    CommandResult r = bench(args);
    EXPECT_NE(0, r.exit_code) << r;
    EXPECT_NE(r.err.find(b.message), std::string::npos) << r;
  }
  // dta generate takes the window; dta run the reactivity origin
  ASSERT_EQ(0, run_dta({"generate", "--family", "ANY", "--tasks", "5", "--robots", "2", "--count", "1",
                        "--appear-window", "100", "--out", dir + "/gen", "--quiet"})
                   .exit_code);
  const std::string file = dir + "/gen/any_t5_r2_i000_s1.txt";
  const CommandResult t = run_dta({"run", file, "--allocator", "uf", "--reactivity-from", "cycle"});
  ASSERT_EQ(0, t.exit_code) << t;
  CommandResult g = run_dta({"generate", "--family", "ANY", "--appear-window", "-1", "--out", dir + "/gen2"});
  EXPECT_NE(0, g.exit_code);
  EXPECT_NE(g.err.find("--appear-window: "), std::string::npos) << g;
}

TEST(RunSeedCli, RunAndGapTakeARunSeed) {
  const std::string root = temp_dir();
  ASSERT_EQ(0, run_dta({"generate", "--family", "ANY", "--tasks", "10", "--robots", "3", "--count", "3", "--out",
                        root + "/s"})
                   .exit_code);
  const std::string file = root + "/s/any_t10_r3_i000_s1.txt";
  // the new spelling and the old one give the same runs; the old one says so
  CommandResult a = run_dta({"run", file, "--allocator", "rs", "--run-seed", "9"});
  CommandResult b = run_dta({"run", file, "--allocator", "rs", "--seed", "9"});
  ASSERT_EQ(0, a.exit_code) << a;
  ASSERT_EQ(0, b.exit_code) << b;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ("", a.err);
  EXPECT_NE(b.err.find("--seed is deprecated; use --run-seed"), std::string::npos) << b;
  // a bad value of an old spelling is named by that spelling
  CommandResult bad = run_dta({"run", file, "--seed", "-1"});
  EXPECT_EQ(2, bad.exit_code) << bad;
  EXPECT_NE(bad.err.find("dta: error: --seed: must be a non-negative integer"), std::string::npos) << bad;
  // gap: --seed generates, --run-seed seeds every run; --format picks standard output
  const std::vector<std::string> gap = {"gap", "--family", "ANY", "--tasks", "10", "--robots", "3", "--count", "3",
                                        "--allocator", "rs", "--no-lp"};
  auto gap_with = [&](std::vector<std::string> extra, const std::string& format = "csv") {
    std::vector<std::string> args = gap;
    args.insert(args.end(), {"--format", format});
    args.insert(args.end(), extra.begin(), extra.end());
    return run_dta(args);
  };
  CommandResult g1 = gap_with({"--run-seed", "9", "--out", root + "/g1"});
  CommandResult g2 = gap_with({"--run-seed", "9"});
  CommandResult g3 = gap_with({});
  ASSERT_EQ(0, g1.exit_code) << g1;
  ASSERT_EQ(0, g3.exit_code) << g3;
  EXPECT_EQ(read_file(root + "/g1/gap.csv"), g1.out);
  EXPECT_EQ(g1.out, g2.out);
  // gap's RS column with run seed 9 is `dta run --run-seed 9`'s completed count on the same file
  const auto rows = csv_rows(g1.out);
  const auto completed = column(csv_rows(a.out), "tasks_completed");
  ASSERT_EQ(1u, completed.size());
  EXPECT_EQ(completed[0], column(rows, "rs").at(0));
  // derived seeds differ from 9 on some scenario of three (the default is not --run-seed 9)
  CommandResult g4 = gap_with({"--run-seed", "1234567"});
  EXPECT_TRUE(g1.out != g3.out || g4.out != g3.out) << g1 << g3;
  CommandResult j = gap_with({}, "json");
  ASSERT_EQ(0, j.exit_code) << j;
  EXPECT_EQ('{', j.out.at(0)) << j;
}

}  // namespace
}  // namespace dta::testing
