// End-to-end: `dta oracle`, `dta gap`, `dta hardness` and `dta run --oracle` on real files.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "tests/e2e/run_dta.h"

namespace dta::testing {
namespace {

const std::string kOracleFiles = std::string(DTA_TESTS_DIR) + "/oracle/";

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

int lines(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

TEST(OracleCli, ExactAndRoutePlansOfTheChain) {
  // endurance 120: star weights 50 + 100 do not fit, the route 50 + 50 does
  const CommandResult ex = run_dta({"oracle", kOracleFiles + "chain.txt", "--oracle", "exact", "--endurance", "120"});
  ASSERT_EQ(0, ex.exit_code) << ex.err;
  EXPECT_TRUE(has(ex.out, "UAV<0>: T<0>\n")) << ex.out;
  EXPECT_TRUE(has(ex.out, "objective: 1 (count, 1 of 2 tasks)")) << ex.out;
  EXPECT_TRUE(has(ex.out, "status: optimal")) << ex.out;
  const CommandResult ro = run_dta({"oracle", kOracleFiles + "chain.txt", "--oracle", "route", "--endurance", "120"});
  ASSERT_EQ(0, ro.exit_code) << ro.err;
  EXPECT_TRUE(has(ro.out, "UAV<0>: T<0> T<1>\n")) << ro.out;
  EXPECT_TRUE(has(ro.out, "objective: 2 (count, 2 of 2 tasks)")) << ro.out;
  // priority profits: 60/1 + 60/2
  const CommandResult pj = run_dta({"oracle", kOracleFiles + "chain.txt", "--oracle", "route", "--endurance", "120",
                                    "--profit", "priority", "--json"});
  ASSERT_EQ(0, pj.exit_code) << pj.err;
  // --json is the old spelling of --format json: it still works, with a note
  EXPECT_EQ("dta: note: --json is deprecated; use --format json\n", pj.err);
  const nlohmann::json j = nlohmann::json::parse(pj.out);
  EXPECT_EQ(60 / 1 + 60 / 2, j["objective"].get<int>());
  EXPECT_EQ("optimal", j["status"].get<std::string>());
  EXPECT_EQ(2u, j["plan"][0].size());
}

TEST(OracleCli, BadInputIsAClearError) {
  CommandResult r = run_dta({"oracle", kOracleFiles + "chain.txt", "--oracle", "best"});
  EXPECT_NE(0, r.exit_code);
  EXPECT_TRUE(has(r.err, "firstfit")) << r.err;
  r = run_dta({"oracle", kOracleFiles + "chain.txt", "--profit", "value"});
  EXPECT_NE(0, r.exit_code);
  EXPECT_TRUE(has(r.err, "unknown profit 'value' (valid: count, priority)")) << r.err;
  // beyond the route limit
  r = run_dta({"oracle", kOracleFiles + "chain.txt", "--oracle", "route", "--route-max-tasks", "1"});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_TRUE(has(r.err, "at most 1 tasks")) << r.err;
}

TEST(OracleCli, RunKsWithEachOracle) {
  for (const std::string o : {"firstfit", "exact", "route"}) {
    const CommandResult r = run_dta({"run", kOracleFiles + "chain.txt", "--allocator", "ks", "--oracle", o});
    ASSERT_EQ(0, r.exit_code) << o << ": " << r.err;
    // endurance 1500: every oracle plans both tasks and KS completes them
    // (scenario,allocator,run_seed,tasks,robots,reactivity,pct_complete,...)
    EXPECT_TRUE(std::regex_search(r.out, std::regex(",KS,1,2,1,[^,]*,100,"))) << o << ": " << r.out;
  }
}

TEST(OracleCli, GapOnAFileWritesCsvJsonMarkdown) {
  const std::string dir = temp_dir();
  const CommandResult r = run_dta({"gap", kOracleFiles + "chain.txt", "--endurance", "120", "--out", dir});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.out, "### Per family")) << r.out;
  const std::string csv = read_file(dir + "/gap.csv");
  ASSERT_EQ(2, lines(csv)) << csv;
  // the bound is the route optimum, 2; KS with the exact (star) plan completes 1: gap 0.5
  EXPECT_TRUE(has(csv, ",2,route,")) << csv;
  const nlohmann::json j = nlohmann::json::parse(read_file(dir + "/gap.json"));
  EXPECT_EQ(2, j["scenarios"][0]["bounds"]["best"].get<int>());
  EXPECT_EQ(1, j["scenarios"][0]["achieved"]["ks-exact"].get<int>());
  EXPECT_DOUBLE_EQ((2.0 - 1.0) / 2.0, j["scenarios"][0]["gap"]["ks-exact"].get<double>());
  EXPECT_EQ(2, j["scenarios"][0]["achieved"]["ks-route"].get<int>());
  EXPECT_TRUE(has(read_file(dir + "/gap.md"), "| file |"));
}

TEST(OracleCli, GapOnAGeneratedFamilyIsTheSameForAnyThreadCount) {
  const std::string a = temp_dir() + "/a", b = temp_dir() + "/b";
  const std::vector<std::string> common = {"gap", "--family", "ANY", "--tasks", "2,6", "--robots", "1,2",
                                           "--count", "3", "--seed", "5"};
  std::vector<std::string> one = common, two = common;
  one.insert(one.end(), {"--threads", "1", "--out", a});
  two.insert(two.end(), {"--threads", "2", "--out", b});
  const CommandResult r1 = run_dta(one);
  const CommandResult r2 = run_dta(two);
  ASSERT_EQ(0, r1.exit_code) << r1.err;
  ASSERT_EQ(0, r2.exit_code) << r2.err;
  const std::string csv = read_file(a + "/gap.csv");
  EXPECT_EQ(1 + 2 * 2 * 3, lines(csv));
  EXPECT_EQ(csv, read_file(b + "/gap.csv"));
  EXPECT_EQ(r1.out, r2.out);
}

TEST(OracleCli, HardnessReduceOnGeneratedSetAndOnAFile) {
  CommandResult r = run_dta({"hardness", "reduce", "--n", "5,9", "--m", "1,2", "--count", "3", "--profit", "priority"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.out, "every instance: the exact oracle on the scenario returned the MKP optimum")) << r.out;
  const std::string dir = temp_dir();
  r = run_dta({"hardness", "reduce", "--file", kOracleFiles + "priority.mkp", "--write-scenario", dir + "/s.txt"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.out, "mkp optimum: " + std::to_string(60 + 15 + 30))) << r.out;
  EXPECT_TRUE(has(r.out, "equal: yes")) << r.out;
  // the written scenario is a valid scenario file: the exact oracle reads it back
  r = run_dta({"oracle", dir + "/s.txt", "--oracle", "firstfit"});
  EXPECT_EQ(0, r.exit_code) << r.err;
}

TEST(OracleCli, HardnessGrowthAndOnline) {
  const std::string dir = temp_dir();
  // no wall-time limit (its default is 2 s): the node limit alone ends a solve, wherever it runs
  CommandResult r = run_dta({"hardness", "growth", "--class", "unc,ss", "--n", "10", "--m", "2", "--count", "2",
                             "--time-limit", "0", "--out", dir});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.out, "| unc | 10 | 2 | 2 |")) << r.out;
  EXPECT_EQ(1 + 2 * 2, lines(read_file(dir + "/growth.csv")));
  r = run_dta({"hardness", "online", "--tasks", "2,4", "--robots", "1,2", "--count", "2", "--no-lp"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.out, "central,   2.00 tasks/robot")) << r.out;
  EXPECT_TRUE(has(r.out, "random,   1.00 tasks/robot")) << r.out;
}

}  // namespace
}  // namespace dta::testing
