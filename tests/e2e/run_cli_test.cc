// `dta run`, `dta verify`, `dta utility` end to end on real files.
#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <sstream>

#include "model/capability_data.h"
#include "benchmarks/result_schema.h"
#include "model/format.h"
#include "model/scenario.h"
#include "sim/run.h"
#include "tests/e2e/run_dta.h"

namespace dta {
namespace {

using testing::read_file;
using testing::run_dta;
using testing::temp_dir;
using testing::write_file;

std::string verification(const std::string& name) { return std::string(DTA_DATA_DIR) + "/verification/" + name + ".txt"; }

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(RunCli, CsvRowPerScenarioAndAllocatorMatchesTheLibrary) {
  const auto r = run_dta({"run", verification("basic"), verification("duplicate_work"), "--allocator", "all"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 1u + 2 * 4);
  EXPECT_EQ(rows[0], run_columns_header(run_metric_columns()));
  EXPECT_EQ(rows[0].rfind("scenario,allocator,run_seed,tasks,robots,reactivity,pct_complete,", 0), 0u);
  // the UF row of basic: the library's values in the schema's spelling (docs/model.md#result-schema);
  // both tasks, reactivity of T0 (0) and T1 (started at 144, appeared at 2)
  const Scenario s = read_scenario_file(verification("basic"));
  const RunResult lib = run(s, CapabilityData::load(DTA_DATA_DIR), AllocatorKind::Utility, SimOptions{}, 1);
  const RunKey key{.scenario = verification("basic"), .allocator = "UF", .run_seed = 1, .tasks = 2, .robots = 1};
  EXPECT_EQ(rows[1], format_run_fields(key, run_metric_values(lib)));
  EXPECT_NE(rows[1].find(",UF,1,2,1," + shortest_number(*lib.metrics.reactivity) + ",100,"), std::string::npos) << rows[1];
  EXPECT_NE(rows[3].find(",CNP,"), std::string::npos);
}

TEST(RunCli, JsonCarriesTheCsvColumnsAndRecordsAndWritesAtomically) {
  const std::string dir = temp_dir();
  const std::string out = dir + "/r.json", trace = dir + "/t.csv";
  const auto r = run_dta({"run", verification("duplicate_work"), "--allocator", "uf,CNPMobileRobot", "--format", "json",
                          "--out", out, "--trace", trace});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(read_file(out));
  ASSERT_EQ(j.size(), 2u);
  EXPECT_EQ(j[0]["allocator"], "UF");
  EXPECT_EQ(j[1]["allocator"], "CNP");
  // the keys: the CSV's columns in its order, then the records
  std::vector<std::string> keys;
  for (const auto& [k, v] : j[0].items()) keys.push_back(k);
  std::string joined;
  for (std::size_t i = 0; i + 2 < keys.size(); ++i) joined += (i ? "," : "") + keys[i];
  EXPECT_EQ(joined, run_columns_header(run_metric_columns()));
  ASSERT_EQ(keys.size(), 2 + std::count(joined.begin(), joined.end(), ',') + 1);
  EXPECT_EQ(keys[keys.size() - 2], "task_records");
  EXPECT_EQ(keys.back(), "robot_records");
  EXPECT_EQ(j[0]["run_seed"], 1);
  EXPECT_EQ(j[0]["tasks"], 2);
  EXPECT_EQ(j[0]["robots"], 2);
  // duplicate work: MR1 completes both
  EXPECT_EQ(j[0]["task_records"][0]["completed_by"], 0);
  EXPECT_EQ(j[0]["task_records"][1]["completed_by"], 0);
  EXPECT_EQ(j[0]["robot_records"][1]["tasks_completed"], 0);
  // announcements: 2 tasks x 2 robots; completions: 2 x (broadcaster + the other robot)
  EXPECT_EQ(j[0]["msg_task_announce"], 4);
  EXPECT_EQ(j[0]["msg_task_completed"], 4);
  EXPECT_EQ(j[0]["messages"], 8);
  EXPECT_TRUE(j[0]["messages"].is_number_integer());
  EXPECT_GT(j[1]["msg_call_for_proposals"], 0);
  const auto t = lines(read_file(trace));
  EXPECT_EQ(t[0], "scenario,allocator,cycle,event,robot,task,x,y");
  EXPECT_NE(read_file(trace).find(",uf,1,enters,0,,400,300"), std::string::npos);
  EXPECT_NE(read_file(trace).find(",completed,0,0,300,200"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
}

TEST(RunCli, SameOutputOnAnyThreadCount) {
  const std::string dir = temp_dir();
  std::vector<std::string> files;
  for (const std::string name : {"basic", "duplicate_work", "rarity", "two_robot_capability"}) files.push_back(verification(name));
  auto args = [&](const std::string& threads, const std::string& tag) {
    std::vector<std::string> a = {"run"};
    a.insert(a.end(), files.begin(), files.end());
    for (const std::string x : {"--allocator", "all", "--message-loss", "0.1", "--threads"}) a.push_back(x);
    a.push_back(threads);
    a.push_back("--trace");
    a.push_back(dir + "/trace" + tag + ".csv");
    return a;
  };
  const auto one = run_dta(args("1", "1"));
  const auto two = run_dta(args("2", "2"));
  ASSERT_EQ(one.exit_code, 0) << one.err;
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(lines(one.out).size(), 1u + 4 * 4);
  EXPECT_EQ(one.out, two.out);
  EXPECT_EQ(read_file(dir + "/trace1.csv"), read_file(dir + "/trace2.csv"));
}

TEST(RunCli, FlagsAndConfigFile) {
  const std::string dir = temp_dir();
  const std::string cfg = dir + "/c.cfg";
  write_file(cfg, "MobileRobotType.0 = RandomMobileRobot\nAppMaxCycles = 50\nScenarioFileName.0 = " +
                      verification("basic") + "\n");
  const auto r = run_dta({"run", "--config", cfg});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 2u);
  // 50 cycles are not enough to reach a task 141 away
  EXPECT_NE(rows[1].find(",RS,1,2,1,,0,,,,"), std::string::npos) << rows[1];
  // flags override the file
  const auto f = run_dta({"run", "--config", cfg, "--allocator", "uf", "--max-cycles", "10000"});
  ASSERT_EQ(f.exit_code, 0) << f.err;
  EXPECT_NE(lines(f.out)[1].find(",UF,1,2,1,"), std::string::npos);
}

std::vector<std::string> fields(const std::string& row) {
  std::vector<std::string> out;
  std::string f;
  std::istringstream in(row);
  while (std::getline(in, f, ',')) out.push_back(f);
  if (!row.empty() && row.back() == ',') out.emplace_back();
  return out;
}

// robots but no task: % complete and fairness are 0/0, so undefined like the per-task metrics (an
// empty CSV cell, JSON null), not 100 and 1; a scenario with tasks beside it keeps its values
TEST(RunCli, NoTasksLeavesCompletionAndFairnessUndefined) {
  const std::string dir = temp_dir();
  const std::string empty = dir + "/no_tasks.txt";
  write_file(empty,
             "# two robots and no task\n"
             "1.0: UAV<0> enters at pt<100.0, 100.0> heading<0.0> with speed<1.0> and capability<BOMB> and rank<0>.\n"
             "3.0: UAV<1> enters at pt<200.0, 100.0> heading<0.0> with speed<1.0> and capability<BOMB> and rank<0>.\n");
  const auto r = run_dta({"run", empty, verification("basic"), "--allocator", "all"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 1u + 2 * 4);
  const auto header = fields(rows[0]);
  auto col = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t total = col("tasks"), pct = col("pct_complete"), fair = col("fairness"),
                    react = col("reactivity");
  for (std::size_t i = 1; i <= 4; ++i) {
    const auto f = fields(rows[i]);
    ASSERT_EQ(f.size(), header.size()) << rows[i];
    EXPECT_EQ(f[total], "0") << rows[i];
    EXPECT_EQ(f[pct], "") << rows[i];
    EXPECT_EQ(f[fair], "") << rows[i];
    EXPECT_EQ(f[react], "") << rows[i];
  }
  for (std::size_t i = 5; i <= 8; ++i) {
    const auto f = fields(rows[i]);
    ASSERT_EQ(f.size(), header.size()) << rows[i];
    EXPECT_EQ(f[pct], "100") << rows[i];
    EXPECT_EQ(f[fair], "1") << rows[i];
  }

  const std::string out = dir + "/r.json";
  const auto j = run_dta({"run", empty, verification("basic"), "--allocator", "uf", "--format", "json", "--out", out});
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const nlohmann::json runs = nlohmann::json::parse(read_file(out));
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0]["tasks"], 0);
  EXPECT_TRUE(runs[0].at("pct_complete").is_null()) << runs[0]["pct_complete"];
  EXPECT_TRUE(runs[0].at("fairness").is_null()) << runs[0]["fairness"];
  EXPECT_TRUE(runs[0].at("reactivity").is_null());
  EXPECT_EQ(runs[1]["pct_complete"], 100.0);
  EXPECT_EQ(runs[1]["fairness"], 1.0);
}

TEST(RunCli, BadInputIsAClearError) {
  const auto a = run_dta({"run", verification("basic"), "--allocator", "uf,grredy"});
  EXPECT_EQ(a.exit_code, 1);
  EXPECT_NE(a.err.find("unknown allocator 'grredy' (valid: uf, UtilityMobileRobot, rs"), std::string::npos) << a.err;
  const auto l = run_dta({"run", verification("basic"), "--message-loss", "1.5"});
  EXPECT_EQ(l.exit_code, 1);
  EXPECT_NE(l.err.find("message_loss"), std::string::npos) << l.err;
  const auto m = run_dta({"run", "/no/such/file.txt"});
  EXPECT_EQ(m.exit_code, 1);
}

TEST(VerifyCli, AllEightPass) {
  const auto r = run_dta({"verify"});
  EXPECT_EQ(r.exit_code, 0) << r;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 8u) << r;
  for (const std::string& row : rows) EXPECT_EQ(row.rfind("PASS ", 0), 0u) << row;
}

TEST(VerifyCli, AWrongExpectationFailsWithNonZeroExit) {
  const std::string dir = temp_dir();
  for (const std::string name : {"basic", "temporal", "capability", "priority", "proximity", "rarity", "duplicate_work",
                                 "two_robot_capability"}) {
    std::string text = read_file(verification(name));
    if (name == "basic") text += "# expect: UAV<0> completes T<1>, T<0>\n";
    write_file(dir + "/" + name + ".txt", text);
  }
  const auto r = run_dta({"verify", "--dir", dir});
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("FAIL basic: UAV<0> completes T<1>, T<0>: got T<0> at cycle 144, T<1> at cycle 427"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("PASS temporal"), std::string::npos);
  EXPECT_NE(r.err.find("1 of 8 verification scenarios failed"), std::string::npos) << r.err;
}

TEST(UtilityCli, TableOfEveryKnownActiveTaskWithTheTargetMarked) {
  const auto r = run_dta({"utility", "--scenario", verification("capability"), "--robot", "0", "--time", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("target T<1>"), std::string::npos) << r.out;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 5u) << r.out;
  // T<0> needs INFRA_RED: S = 0.25; T<1> (the target, starred): S = 1
  EXPECT_EQ(rows[3].rfind("   T<0>", 0), 0u) << rows[3];
  EXPECT_NE(rows[3].find("0.250000"), std::string::npos);
  EXPECT_EQ(rows[4].rfind("*  T<1>", 0), 0u) << rows[4];
  EXPECT_NE(rows[4].find("eligible"), std::string::npos);
  // out of energy once the endurance is too small: still listed, with the reason
  const std::string dir = temp_dir();
  write_file(dir + "/c.cfg", "MobileRobot.Endurance = 100\n");
  const auto e = run_dta({"utility", "--scenario", verification("capability"), "--robot", "0", "--time", "2", "--config",
                          dir + "/c.cfg"});
  ASSERT_EQ(e.exit_code, 0) << e.err;
  EXPECT_NE(e.out.find("out of energy"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("target none"), std::string::npos) << e.out;
  // a robot not yet there
  const auto n = run_dta({"utility", "--scenario", verification("capability"), "--robot", "0", "--time", "0"});
  EXPECT_EQ(n.exit_code, 1);
  EXPECT_NE(n.err.find("has not entered by cycle 0"), std::string::npos) << n.err;
}

// the example program drives the robot-side API without the simulator
TEST(Example, RobotApiExampleRuns) {
  const std::string bin = std::string(DTA_BINARY);
  const std::string example = bin.substr(0, bin.rfind("/app/")) + "/examples/robot_api_example";
  const std::string out = temp_dir() + "/out";
  const int status = std::system(("'" + example + "' > '" + out + "'").c_str());
  EXPECT_EQ(status, 0);
  const std::string text = read_file(out);
  EXPECT_NE(text.find("completes T<3>"), std::string::npos) << text;
  EXPECT_NE(text.find("its target: T<5>"), std::string::npos) << text;
}

}  // namespace
}  // namespace dta
