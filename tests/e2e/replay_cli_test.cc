// The pictures end to end. `dta replay`: the real binary on real scenario files writes one
// self-contained page holding the scenario and the runs; bad inputs fail with a message and
// write nothing. `dta plot` of the real outputs of `dta gap`, `dta hardness growth` and
// `dta tune`, recognised by their files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "model/capability_data.h"
#include "model/generator.h"
#include "model/scenario.h"
#include "sim/allocator.h"
#include "sim/allocator_registry.h"
#include "sim/run.h"
#include "sim/stats.h"
#include "plots/test_images.h"
#include "tests/e2e/run_dta.h"

namespace dta {
namespace {

using testing::png_size;
using testing::read_file;
using testing::run_dta;
using testing::temp_dir;
using testing::write_file;

const CapabilityData& data() {
  static const CapabilityData d = CapabilityData::load(DTA_DATA_DIR);
  return d;
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// the page's embedded data (the JSON of <script type="application/json" id="replay-data">)
nlohmann::json page_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const std::size_t a = html.find(open);
  if (a == std::string::npos) return {};
  const std::size_t from = a + open.size();
  const std::size_t b = html.find("</script>", from);
  if (b == std::string::npos) return {};
  return nlohmann::json::parse(html.substr(from, b - from));
}

// a generated scenario of the Any family written to a file: 10 robots, 50 tasks
std::string generated_scenario_file(const std::string& dir) {
  ScenarioKey key;
  key.family.mode = CapabilityMode::Any;
  key.tasks = 50;
  key.robots = 10;
  const std::string path = dir + "/any_t50_r10.txt";
  write_file(path, write_scenario(generate_scenario(key, 7, data())));
  return path;
}

TEST(ReplayCli, WritesASelfContainedPageWithTheScenarioAndBothRuns) {
  const std::string dir = temp_dir();
  const std::string scenario = generated_scenario_file(dir);
  const std::string out = dir + "/run.html";
  const auto r = run_dta({"replay", scenario, "--allocator", "uf,cnp", "--out", out});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.out, "replay: 2 run(s) of 10 robots and 50 tasks in " + out)) << r.out;
  // --quiet writes the same page and prints nothing
  const auto q = run_dta({"replay", scenario, "--allocator", "uf,cnp", "--out", dir + "/quiet.html", "--quiet"});
  ASSERT_EQ(0, q.exit_code) << q;
  EXPECT_EQ("", q.out + q.err);
  EXPECT_EQ(read_file(out), read_file(dir + "/quiet.html"));
  const std::string html = read_file(out);
  EXPECT_EQ(0u, html.find("<!DOCTYPE html>"));

  // self-contained: nothing fetched (no http(s) source or link, no external script or style)
  EXPECT_FALSE(std::regex_search(html, std::regex(R"((src|href)\s*=\s*["']?\s*https?:)", std::regex::icase)));
  for (const char* bad : {"http://", "https://", "<link", " src=", "@import", "url("}) EXPECT_FALSE(has(html, bad)) << bad;

  // the scenario's robots and tasks, and per run its trace and every message delivered
  const nlohmann::json d = page_data(html);
  ASSERT_TRUE(d.is_object());
  const Scenario s = read_scenario_file(scenario);
  EXPECT_EQ(s.robots().size(), d.at("robots").size());
  EXPECT_EQ(s.tasks().size(), d.at("tasks").size());
  EXPECT_EQ(10u, d.at("robots").size());
  EXPECT_EQ(50u, d.at("tasks").size());
  ASSERT_EQ(2u, d.at("runs").size());
  const AllocatorKind kinds[] = {AllocatorKind::Utility, AllocatorKind::ContractNet};
  for (std::size_t k = 0; k < 2; ++k) {
    const nlohmann::json& run_data = d.at("runs")[k];
    EXPECT_EQ(std::string(allocator_info(kinds[k]).label), run_data.at("name").get<std::string>());
    // the same run as the library's (seed 1, the default options)
    const RunResult lib = run(s, data(), kinds[k], SimOptions{}, 1);
    EXPECT_EQ(lib.metrics.messages, run_data.at("messages").get<std::int64_t>());
    // message groups of 5 numbers: their counts add up to the run's deliveries
    const nlohmann::json& msg = run_data.at("msg");
    ASSERT_EQ(0u, msg.size() % 5);
    std::int64_t delivered = 0;
    for (std::size_t i = 4; i < msg.size(); i += 5) delivered += msg[i].get<std::int64_t>();
    EXPECT_EQ(lib.metrics.messages, delivered);
    // events of 6 numbers; one `completed` event (kind 7) per completed task
    const nlohmann::json& ev = run_data.at("ev");
    ASSERT_EQ(0u, ev.size() % 6);
    int completed = 0;
    for (std::size_t i = 1; i < ev.size(); i += 6) completed += ev[i].get<int>() == static_cast<int>(TraceKind::TaskCompleted) ? 1 : 0;
    EXPECT_EQ(lib.metrics.tasks_completed, completed);
  }
}

TEST(ReplayCli, AVerificationScenarioWithTheDefaultAllocator) {
  const std::string dir = temp_dir();
  const std::string scenario = std::string(DTA_DATA_DIR) + "/verification/two_robot_capability.txt";
  const std::string out = dir + "/page.html";
  const auto r = run_dta({"replay", scenario, "--out", out});
  ASSERT_EQ(0, r.exit_code) << r.err;
  const nlohmann::json d = page_data(read_file(out));
  ASSERT_TRUE(d.is_object());
  const Scenario s = read_scenario_file(scenario);
  EXPECT_EQ(s.robots().size(), d.at("robots").size());
  EXPECT_EQ(s.tasks().size(), d.at("tasks").size());
  ASSERT_EQ(1u, d.at("runs").size());
  EXPECT_EQ("UF", d.at("runs")[0].at("name").get<std::string>());
}

TEST(ReplayCli, BadInputsFailWithAMessageAndWriteNothing) {
  const std::string dir = temp_dir();
  const std::string scenario = std::string(DTA_DATA_DIR) + "/verification/basic.txt";
  const std::string out = dir + "/run.html";

  // a missing scenario file (CLI11's check of the positional)
  auto r = run_dta({"replay", dir + "/none.txt", "--out", out});
  EXPECT_NE(0, r.exit_code);
  EXPECT_LT(r.exit_code, 128) << r.err;
  EXPECT_TRUE(has(r.err, "none.txt")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  // a malformed scenario: the reader's message names the file and line
  const std::string bad = std::string(DTA_TESTS_DIR) + "/scenarios/malformed/area_zero_width.txt";
  r = run_dta({"replay", bad, "--out", out});
  EXPECT_EQ(1, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.err, "area_zero_width.txt")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  // an unknown allocator in the list
  r = run_dta({"replay", scenario, "--allocator", "uf,zebra", "--out", out});
  EXPECT_EQ(1, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.err, "zebra")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  // an empty allocator list
  r = run_dta({"replay", scenario, "--allocator", "", "--out", out});
  EXPECT_NE(0, r.exit_code) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));

  // an --out that cannot be written: under a regular file, and in a missing folder
  write_file(dir + "/file.txt", "x\n");
  r = run_dta({"replay", scenario, "--out", dir + "/file.txt/run.html"});
  EXPECT_EQ(1, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.err, "file.txt/run.html")) << r.err;
  r = run_dta({"replay", scenario, "--out", dir + "/missing/run.html"});
  EXPECT_EQ(1, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.err, "missing/run.html")) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/missing"));
  // a folder as --out
  r = run_dta({"replay", scenario, "--out", dir});
  EXPECT_EQ(1, r.exit_code) << r.err;
  EXPECT_TRUE(std::filesystem::is_directory(dir));
}

void expect_chart(const std::string& png) {
  ASSERT_TRUE(std::filesystem::exists(png)) << png;
  EXPECT_GT(std::filesystem::file_size(png), 8000u) << png;
  EXPECT_EQ((std::pair<std::uint32_t, std::uint32_t>{900, 600}), png_size(png)) << png;
}

// the rows of a data file that are not comments, split at blanks
std::vector<std::vector<std::string>> data_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file(path));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    std::vector<std::string> row;
    for (std::string w; f >> w;) row.push_back(w);
    rows.push_back(row);
  }
  return rows;
}

TEST(PlotCli, GapChartOfARealGapRunHoldsItsPerFamilyMeans) {
  const std::string dir = temp_dir();
  const auto g = run_dta({"gap", "--family", "ANY", "--tasks", "2,5", "--robots", "1,2", "--count", "3", "--no-lp",
                          "--threads", "1", "--allocator", "uf,rs,cnp", "--out", dir + "/gap"});
  ASSERT_EQ(0, g.exit_code) << g.err;
  const auto r = run_dta({"plot", dir + "/gap"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.out, "plot: 2 gap charts in " + dir + "/gap/plots")) << r.out;  // by family, by tasks per robot
  expect_chart(dir + "/gap/plots/gap_by_family.png");
  // the chart's numbers: gap.json's per-family mean (a fraction) in %, its count, and the 95% t
  // interval mean +- t(0.975, n-1) sd / sqrt(n); gap.csv holds the gaps to 6 decimals
  const nlohmann::json j = nlohmann::json::parse(read_file(dir + "/gap/gap.json"));
  const nlohmann::json& family = j.at("families").at(0);
  const auto rows = data_rows(dir + "/gap/plots/gap_by_family.dat");
  ASSERT_EQ(1u, rows.size());
  ASSERT_EQ(1u + 3 * 5, rows[0].size());
  EXPECT_EQ(family.at("family").get<std::string>(), rows[0][0]);
  const char* allocators[] = {"uf", "rs", "cnp"};
  for (std::size_t a = 0; a < 3; ++a) {
    const nlohmann::json& cell = family.at("gap").at(allocators[a]);
    const double n = cell.at("count").get<double>();
    const double mean = 100.0 * cell.at("mean").get<double>();
    const double half = student_t_quantile(0.975, n - 1) * 100.0 * cell.at("sd").get<double>() / std::sqrt(n);
    EXPECT_NEAR(mean, std::stod(rows[0][1 + 5 * a]), 1e-3) << allocators[a];
    EXPECT_NEAR(mean - half, std::stod(rows[0][2 + 5 * a]), 1e-3) << allocators[a];
    EXPECT_NEAR(mean + half, std::stod(rows[0][3 + 5 * a]), 1e-3) << allocators[a];
    EXPECT_EQ(std::to_string(cell.at("count").get<int>()), rows[0][4 + 5 * a]);
  }
}

TEST(PlotCli, GrowthAndTuneChartsOfRealRuns) {
  const std::string dir = temp_dir();
  // no wall-time limit (its default is 2 s): the node limit alone ends a solve, wherever it runs
  auto r = run_dta({"hardness", "growth", "--class", "unc,ss", "--n", "10,20", "--m", "2", "--count", "2",
                    "--time-limit", "0", "--out", dir + "/growth"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  r = run_dta({"plot", dir + "/growth/growth.csv", "--out", dir + "/growth-plots"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.out, "plot: 2 growth charts")) << r.out;
  expect_chart(dir + "/growth-plots/growth_seconds.png");
  expect_chart(dir + "/growth-plots/growth_nodes.png");
  // two classes x two n: two blocks of two rows, 2 instances each
  const auto rows = data_rows(dir + "/growth-plots/growth_nodes.dat");
  ASSERT_EQ(4u, rows.size());
  for (const auto& row : rows) EXPECT_EQ("2", row.at(4));

  r = run_dta({"tune", "--family", "ANY", "--tasks", "5", "--robots", "2", "--budget", "10", "--train", "4",
               "--validation", "4", "--test", "10", "--candidates", "2", "--bootstrap", "200", "--threads", "1", "--out",
               dir + "/tune"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  r = run_dta({"plot", dir + "/tune", "--kind", "tune"});
  ASSERT_EQ(0, r.exit_code) << r.err;
  expect_chart(dir + "/tune/plots/tune_trace.png");
  // the test pool's picked mean is the last point
  const nlohmann::json j = nlohmann::json::parse(read_file(dir + "/tune/result.json"));
  const auto trace = data_rows(dir + "/tune/plots/tune_trace.dat");
  ASSERT_FALSE(trace.empty());
  EXPECT_DOUBLE_EQ(j.at("repeats").at(0).at("test").at("mean_tuned").get<double>(), std::stod(trace.back().at(1)));

  // a kind that does not fit, an unknown kind, bench-only options
  r = run_dta({"plot", dir + "/growth", "--kind", "tune", "--out", dir + "/x"});
  EXPECT_EQ(1, r.exit_code) << r.err;
  r = run_dta({"plot", dir + "/growth", "--kind", "histogram", "--out", dir + "/x"});
  EXPECT_EQ(1, r.exit_code) << r.err;
  EXPECT_TRUE(has(r.err, "unknown plot input kind 'histogram'")) << r.err;
  r = run_dta({"plot", dir + "/growth", "--method", "createPercentTasksCompleteVsNumTasksChart", "--out", dir + "/x"});
  EXPECT_EQ(1, r.exit_code) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x"));
}

}  // namespace
}  // namespace dta
