// End-to-end: `dta instance generate` and `dta solve` on real files.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "solvers/instance_io.h"
#include "solvers/knapsack.h"
#include "solvers/mkp.h"
#include "tests/e2e/run_dta.h"

namespace dta::testing {
namespace {

const std::string kSolverFiles = std::string(DTA_TESTS_DIR) + "/solvers/";

TEST(SolveCli, KnapsackFileText) {
  const CommandResult r = run_dta({"solve", "kp", kSolverFiles + "small.kp"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  // the file's optimum: items 1, 2, 4 (profits 5 + 4 + 6, weights 3 + 2 + 4 = 9)
  EXPECT_NE(std::string::npos, r.out.find("status: optimal\n")) << r.out;
  EXPECT_NE(std::string::npos, r.out.find("value: " + std::to_string(5 + 4 + 6) + "\n")) << r.out;
  EXPECT_NE(std::string::npos, r.out.find("bound: 15\n")) << r.out;
  EXPECT_NE(std::string::npos, r.out.find("selected: 1 2 4\n")) << r.out;
  EXPECT_NE(std::string::npos, r.out.find("nodes: ")) << r.out;
  EXPECT_NE(std::string::npos, r.out.find("time: ")) << r.out;
}

TEST(SolveCli, GenerateThenSolveJsonMatchesTheLibrary) {
  const std::string dir = temp_dir();
  const std::string file = dir + "/scor.kp";
  const CommandResult g = run_dta({"instance", "generate", "--problem", "kp", "--class", "scor", "--n", "500",
                                   "--range", "1000", "--seed", "7", "--out", file});
  ASSERT_EQ(0, g.exit_code) << g.err;
  const solvers::KnapsackInstance kp = solvers::read_knapsack_file(file);
  EXPECT_EQ(500, kp.size());
  const CommandResult r = run_dta({"solve", "kp", file, "--format", "json"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ("optimal", j.at("status"));
  // the DP, an independent method, gives the same optimum
  EXPECT_EQ(solvers::solve_knapsack_dp(kp).value, j.at("value").get<std::int64_t>());
  EXPECT_EQ(j.at("value"), j.at("bound"));
  std::int64_t w = 0;
  for (int i : j.at("selected").get<std::vector<int>>()) w += kp.weights[static_cast<std::size_t>(i)];
  EXPECT_LE(w, kp.capacity);
}

TEST(SolveCli, GenerateIsDeterministicOnStandardOutput) {
  const std::vector<std::string> args = {"instance", "generate", "--problem", "mkp", "--class", "wcor", "--capacities", "dis",
                                         "--n", "30", "--m", "3", "--seed", "5"};
  const CommandResult a = run_dta(args);
  const CommandResult b = run_dta(args);
  ASSERT_EQ(0, a.exit_code) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_EQ(0, a.out.rfind("30 3\n", 0)) << a.out.substr(0, 20);
}

TEST(SolveCli, MultipleKnapsackFile) {
  const CommandResult r = run_dta({"solve", "mkp", kSolverFiles + "restricted.mkp", "--format", "json"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const solvers::MkpInstance mkp = solvers::read_mkp_file(kSolverFiles + "restricted.mkp");
  EXPECT_EQ("optimal", j.at("status"));
  EXPECT_EQ(solvers::solve_mkp_dp(mkp).value, j.at("value").get<std::int64_t>());
  const std::vector<int> assignment = j.at("assignment").get<std::vector<int>>();
  EXPECT_TRUE(solvers::mkp_is_feasible(mkp, assignment));
  EXPECT_EQ(-1, assignment[3]);  // item 3 fits nowhere
}

TEST(SolveCli, MalformedFileNamesTheLine) {
  const std::string file = kSolverFiles + "bad_weight.kp";
  const CommandResult r = run_dta({"solve", "kp", file});
  EXPECT_EQ(1, r.exit_code);
  EXPECT_NE(std::string::npos, r.err.find(file + ":3: item 1: the weight must be >= 0, got '-3'")) << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(SolveCli, BadFlagsAreErrors) {
  EXPECT_NE(0, run_dta({"solve", "kp", kSolverFiles + "missing.kp"}).exit_code);
  EXPECT_NE(0, run_dta({"solve", "kp", kSolverFiles + "small.kp", "--format", "xml"}).exit_code);
  EXPECT_NE(0, run_dta({"solve", "kp", kSolverFiles + "small.kp", "--time-limit", "-1"}).exit_code);
  const CommandResult c = run_dta({"instance", "generate", "--class", "strong"});
  EXPECT_EQ(1, c.exit_code);
  EXPECT_NE(std::string::npos, c.err.find("--class: expected unc|wcor|scor|iscor|ss|ascor, got 'strong'")) << c.err;
  // a single knapsack from an mkp file with two knapsacks
  const CommandResult m = run_dta({"solve", "kp", kSolverFiles + "restricted.mkp"});
  EXPECT_EQ(1, m.exit_code);
}

TEST(SolveCli, NodeLimitReportsAValidBound) {
  const std::string dir = temp_dir();
  const std::string file = dir + "/hard.kp";
  ASSERT_EQ(0, run_dta({"instance", "generate", "--class", "scor", "--n", "3000", "--seed", "2", "--out", file}).exit_code);
  const CommandResult r = run_dta({"solve", "kp", file, "--node-limit", "20", "--format", "json"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const std::int64_t opt = solvers::solve_knapsack(solvers::read_knapsack_file(file)).value;
  EXPECT_LE(j.at("value").get<std::int64_t>(), opt);
  EXPECT_GE(j.at("bound").get<std::int64_t>(), opt);
}

}  // namespace
}  // namespace dta::testing
