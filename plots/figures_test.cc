#include "plots/figures.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "model/error.h"
#include "model/file_io.h"
#include "model/random.h"
#include "oracle/gap_study.h"
#include "plots/test_images.h"
#include "sim/stats.h"
#include "tuning/tuner.h"

namespace dta {
namespace {

namespace fs = std::filesystem;
using testing::png_size;

fs::path test_root() { return fs::temp_directory_path() / ("dta_figures_test_" + std::to_string(::getpid())); }

// the charts and inputs of the tests are removed when they end
class RemoveTestFolders : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(test_root()); }
};
[[maybe_unused]] ::testing::Environment* const kRemove = ::testing::AddGlobalTestEnvironment(new RemoveTestFolders);

std::string fresh_dir(const std::string& name) {
  const fs::path d = test_root() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

void write(const std::string& path, const std::string& text) { write_file_atomically(path, text, false); }

// the numeric rows of a data file (comment lines left out; a block break as an empty row)
std::vector<std::vector<std::string>> data_rows(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(read_file_text(path));
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '#') continue;
    std::istringstream f(line);
    std::vector<std::string> row;
    std::string w;
    while (f >> w) row.push_back(w);
    rows.push_back(row);
  }
  return rows;
}

// every image exists, is a PNG of the asked size and is not a blank few bytes
void expect_charts(const PlotReport& r, std::size_t count, const PlotOptions& o) {
  ASSERT_EQ(count, r.images.size());
  for (const std::string& img : r.images) {
    ASSERT_TRUE(fs::exists(img)) << img;
    EXPECT_GT(fs::file_size(img), 8000u) << img;
    const auto [w, h] = png_size(img);
    EXPECT_EQ(static_cast<std::uint32_t>(o.width), w) << img;
    EXPECT_EQ(static_cast<std::uint32_t>(o.height), h) << img;
  }
  EXPECT_TRUE(fs::exists(r.script));
}

// ---- gap ----

GapRow gap_row(const std::string& family, int tasks, int robots, std::int64_t bound,
               std::vector<std::optional<std::int64_t>> achieved) {
  GapRow r;
  r.name = family + "_" + std::to_string(tasks) + "_" + std::to_string(robots) + ".txt";
  r.family = family;
  r.tasks = tasks;
  r.robots = robots;
  r.total = bound;
  r.bounds.eligible = bound;
  r.bounds.mkp = bound;
  r.bounds.mkp_value = bound;
  r.bounds.mkp_proven = true;
  r.achieved = std::move(achieved);
  return r;
}

// any: gaps uf 1/2, 0, 1/2; rs 1/4, 3/4, 0; cnp 0, (not run), 1/2. multi: uf 0, rs 1/5, cnp 1.
GapStudy gap_study() {
  GapStudy s;
  s.allocators = {"uf", "rs", "cnp"};
  s.rows.push_back(gap_row("any", 4, 2, 4, {2, 3, 4}));
  s.rows.push_back(gap_row("any", 4, 1, 4, {4, 1, std::nullopt}));
  s.rows.push_back(gap_row("any", 2, 1, 2, {1, 2, 1}));
  s.rows.push_back(gap_row("multi", 5, 2, 5, {5, 4, 0}));
  return s;
}

TEST(GapChart, MeansPerFamilyAndAllocatorMatchTheGapStudy) {
  const GapStudy study = gap_study();
  const GapChartData d = gap_chart_data({gap_csv(study)}, {"gap.csv"});
  ASSERT_EQ((std::vector<std::string>{"uf", "rs", "cnp"}), d.allocators);
  ASSERT_EQ((std::vector<std::string>{"any", "multi"}), d.families);
  EXPECT_EQ(4u, d.scenarios);
  EXPECT_DOUBLE_EQ(100.0 * (0.5 + 0.0 + 0.5) / 3, d.cells[0][0].mean);
  EXPECT_DOUBLE_EQ(100.0 * (0.25 + 0.75 + 0.0) / 3, d.cells[0][1].mean);
  EXPECT_DOUBLE_EQ(100.0 * (0.0 + 0.5) / 2, d.cells[0][2].mean);
  EXPECT_EQ(2u, d.cells[0][2].count);
  EXPECT_EQ(1u, d.cells[0][2].undefined);  // cnp did not run on one scenario
  EXPECT_DOUBLE_EQ(100.0 * 1.0 / 5, d.cells[1][1].mean);
  EXPECT_DOUBLE_EQ(100.0, d.cells[1][2].mean);
  EXPECT_FALSE(d.cells[1][0].ci_low.has_value());  // one scenario: no interval
  // the same means as the gap study's own per-family table, and the t interval of sim/stats
  const std::vector<GapGroup> groups = gaps_by_family(study);
  for (std::size_t f = 0; f < 2; ++f) {
    for (std::size_t a = 0; a < 3; ++a) {
      EXPECT_NEAR(100.0 * groups[f].cells[a].mean, d.cells[f][a].mean, 1e-9);
      EXPECT_EQ(groups[f].cells[a].count, d.cells[f][a].count);
    }
  }
  const std::vector<double> uf_any = {50.0, 0.0, 50.0};
  EXPECT_NEAR(*summarize(uf_any).ci_low(), *d.cells[0][0].ci_low, 1e-9);
  EXPECT_NEAR(*summarize(uf_any).ci_high(), *d.cells[0][0].ci_high, 1e-9);

  // two inputs of the same allocators: their rows together
  GapStudy a = study, b = study;
  a.rows.resize(3);
  b.rows.erase(b.rows.begin(), b.rows.begin() + 3);
  const GapChartData both = gap_chart_data({gap_csv(a), gap_csv(b)}, {"a.csv", "b.csv"});
  EXPECT_EQ(d.families, both.families);
  EXPECT_DOUBLE_EQ(d.cells[1][1].mean, both.cells[1][1].mean);
  // different allocators, no rows, not a gap table
  GapStudy other = study;
  other.allocators = {"uf", "rs", "ks"};
  EXPECT_THROW(gap_chart_data({gap_csv(a), gap_csv(other)}, {"a.csv", "o.csv"}), Error);
  GapStudy empty = study;
  empty.rows.clear();
  EXPECT_THROW(gap_chart_data({gap_csv(empty)}, {"e.csv"}), Error);
  EXPECT_THROW(gap_chart_data({"class,n\n1,2\n"}, {"x.csv"}), Error);
}

TEST(GapChart, DrawnFromAGapFolderWithItsNumbersInTheDataFile) {
  const std::string dir = fresh_dir("gap");
  write(dir + "/gap.csv", gap_csv(gap_study()));
  EXPECT_EQ(PlotInput::gap, detect_plot_input(dir));
  EXPECT_EQ(PlotInput::gap, detect_plot_input(dir + "/gap.csv"));
  PlotOptions o;
  o.out_dir = dir + "/plots";
  const PlotReport r = plot_input({dir}, PlotInput::gap, o);
  expect_charts(r, 2, o);  // by family, and against tasks per robot
  EXPECT_EQ(dir + "/plots/gap_by_family.png", r.images[0]);
  EXPECT_EQ(dir + "/plots/gap_vs_tasks_per_robot.png", r.images[1]);
  // rows: family, then mean low high count undefined per allocator
  const auto rows = data_rows(r.data_files[0]);
  ASSERT_EQ(2u, rows.size());
  ASSERT_EQ(1u + 3 * 5, rows[0].size());
  EXPECT_EQ("any", rows[0][0]);
  EXPECT_NEAR(100.0 / 3, std::stod(rows[0][1]), 1e-9);
  EXPECT_EQ("3", rows[0][4]);
  EXPECT_NEAR(25.0, std::stod(rows[0][11]), 1e-9);
  EXPECT_EQ("2", rows[0][14]);
  EXPECT_EQ("1", rows[0][15]);
  EXPECT_EQ("multi", rows[1][0]);
  // one scenario: the interval columns hold the mean
  EXPECT_EQ(rows[1][6], rows[1][7]);
  EXPECT_NEAR(20.0, std::stod(rows[1][6]), 1e-9);
  const std::string script = read_file_text(r.script);
  EXPECT_NE(std::string::npos, script.find("set ylabel \"gap = (best bound - achieved) / best bound (%)\""));
  EXPECT_NE(std::string::npos, script.find("title \"cnp\""));
}

// ---- gap against tasks per robot ----

// the gap.csv of a real run (build-gaps/app/dta at the commit of this test):
//   dta gap --family ANY --tasks 2,4 --robots 1,2,4 --count 2 --allocator uf,rs,ks-route --no-lp --threads 1
// ks-route has no value on the 4-robot scenarios (beyond its 3-robot limit)
constexpr const char* kRealGapCsv =
    "scenario,family,tasks,robots,index,central,profit,total,eligible,matching,mkp,mkp_proven,lp,route,bound,"
    "bound_name,exact_proven,uf,rs,ks-route,gap_uf,gap_rs,gap_ks-route\n"
    "any_t2_r1_i000_s1.txt,any,2,1,0,0,count,2,2,2,2,1,,2,2,route,,1,2,2,0.500000,0.000000,0.000000\n"
    "any_t2_r1_i001_s1.txt,any,2,1,1,0,count,2,2,2,2,1,,2,2,route,,1,2,2,0.500000,0.000000,0.000000\n"
    "any_t2_r2_i000_s1.txt,any,2,2,0,0,count,2,2,2,2,1,,2,2,route,,1,2,2,0.500000,0.000000,0.000000\n"
    "any_t2_r2_i001_s1.txt,any,2,2,1,0,count,2,2,2,2,1,,2,2,route,,2,2,2,0.000000,0.000000,0.000000\n"
    "any_t2_r4_i000_s1.txt,any,2,4,0,0,count,2,2,2,2,1,,,2,mkp,,0,2,,1.000000,0.000000,\n"
    "any_t2_r4_i001_s1.txt,any,2,4,1,0,count,2,2,2,2,1,,,2,mkp,,2,2,,0.000000,0.000000,\n"
    "any_t4_r1_i000_s1.txt,any,4,1,0,0,count,4,4,4,4,1,,4,4,route,,4,3,4,0.000000,0.250000,0.000000\n"
    "any_t4_r1_i001_s1.txt,any,4,1,1,0,count,4,4,4,4,1,,4,4,route,,4,4,4,0.000000,0.000000,0.000000\n"
    "any_t4_r2_i000_s1.txt,any,4,2,0,0,count,4,4,4,4,1,,4,4,route,,4,4,4,0.000000,0.000000,0.000000\n"
    "any_t4_r2_i001_s1.txt,any,4,2,1,0,count,4,4,4,4,1,,4,4,route,,4,4,4,0.000000,0.000000,0.000000\n"
    "any_t4_r4_i000_s1.txt,any,4,4,0,0,count,4,3,3,3,1,,,3,mkp,,3,3,,0.000000,0.000000,\n"
    "any_t4_r4_i001_s1.txt,any,4,4,1,0,count,4,4,4,4,1,,,4,mkp,,3,4,,0.250000,0.000000,\n";

TEST(GapRatioChart, MeansPerTasksPerRobotOfARealGapRun) {
  const GapRatioChartData d = gap_ratio_chart_data({kRealGapCsv}, {"gap.csv"});
  ASSERT_EQ((std::vector<std::string>{"uf", "rs", "ks-route"}), d.allocators);
  EXPECT_EQ(12u, d.scenarios);
  // 2/4 = 0.5; 2/2 = 4/4 = 1 (one x); 2/1 = 4/2 = 2; 4/1 = 4
  ASSERT_EQ((std::vector<double>{0.5, 1.0, 2.0, 4.0}), d.ratios);
  EXPECT_EQ((std::vector<std::size_t>{2, 4, 4, 2}), d.scenarios_per_ratio);
  ASSERT_EQ(3u, d.series.size());
  const std::vector<ChartPoint>& uf = d.series[0];
  const std::vector<ChartPoint>& rs = d.series[1];
  const std::vector<ChartPoint>& route = d.series[2];
  ASSERT_EQ(4u, uf.size());
  EXPECT_DOUBLE_EQ(0.5, uf[0].x);
  EXPECT_DOUBLE_EQ(4.0, uf[3].x);
  // uf: 2 x 4 gaps 1, 0; 2 x 2 and 4 x 4 gaps 1/2, 0, 0, 1/4; 2 x 1 and 4 x 2 gaps 1/2, 1/2, 0, 0; 4 x 1 gaps 0, 0
  EXPECT_DOUBLE_EQ(100.0 * (1.0 + 0.0) / 2, uf[0].mean);
  EXPECT_DOUBLE_EQ(100.0 * (0.5 + 0.0 + 0.0 + 0.25) / 4, uf[1].mean);
  EXPECT_DOUBLE_EQ(100.0 * (0.5 + 0.5 + 0.0 + 0.0) / 4, uf[2].mean);
  EXPECT_DOUBLE_EQ(0.0, uf[3].mean);
  EXPECT_EQ(4u, uf[1].count);
  // the 95% t interval of x = 1: mean +- t(0.975, 3) sd / sqrt(4), sd of {50, 0, 0, 25}
  const double mean1 = 18.75;
  const double sd1 = std::sqrt(((50 - mean1) * (50 - mean1) + 2 * mean1 * mean1 + (25 - mean1) * (25 - mean1)) / 3);
  const double half1 = student_t_quantile(0.975, 3) * sd1 / 2;
  ASSERT_TRUE(uf[1].ci_low.has_value());
  EXPECT_NEAR(mean1 - half1, *uf[1].ci_low, 1e-9);
  EXPECT_NEAR(mean1 + half1, *uf[1].ci_high, 1e-9);
  // rs: one gap of 1/4 (4 x 1), every other 0
  EXPECT_DOUBLE_EQ(100.0 * (0.25 + 0.0) / 2, rs[3].mean);
  EXPECT_DOUBLE_EQ(0.0, rs[0].mean);
  EXPECT_DOUBLE_EQ(0.0, rs[1].mean);
  // ks-route: no value on 4 robots, so none at x = 0.5 and two of four at x = 1
  EXPECT_EQ(0u, route[0].count);
  EXPECT_EQ(2u, route[0].undefined);
  EXPECT_EQ(2u, route[1].count);
  EXPECT_EQ(2u, route[1].undefined);
  EXPECT_DOUBLE_EQ(0.0, route[2].mean);
  EXPECT_EQ(4u, route[2].count);
  // the family chart reads the same rows: uf (1/2 + 1/2 + 1/2 + 0 + 1 + 0 + 0 + 0 + 0 + 0 + 0 + 1/4) / 12
  const GapChartData by_family = gap_chart_data({kRealGapCsv}, {"gap.csv"});
  EXPECT_DOUBLE_EQ(100.0 * (0.5 + 0.5 + 0.5 + 1.0 + 0.25) / 12, by_family.cells[0][0].mean);
}

TEST(GapRatioChart, DrawnBesideTheFamilyChartOnALogAxis) {
  const std::string dir = fresh_dir("gap_ratio");
  write(dir + "/gap.csv", kRealGapCsv);
  PlotOptions o;
  o.out_dir = dir + "/plots";
  const PlotReport r = plot_input({dir}, PlotInput::gap, o);
  expect_charts(r, 2, o);
  EXPECT_EQ(dir + "/plots/gap_vs_tasks_per_robot.png", r.images[1]);
  EXPECT_GT(fs::file_size(r.images[1]), 0u);
  // rows: ratio, scenarios, then mean low high count undefined per allocator
  const auto rows = data_rows(r.data_files[1]);
  ASSERT_EQ(4u, rows.size());
  ASSERT_EQ(2u + 3 * 5, rows[0].size());
  EXPECT_EQ("0.5", rows[0][0]);
  EXPECT_EQ("2", rows[0][1]);
  EXPECT_NEAR(50.0, std::stod(rows[0][2]), 1e-9);
  EXPECT_EQ("?", rows[0][12]);  // ks-route never ran at x = 0.5
  EXPECT_EQ("0", rows[0][15]);
  EXPECT_EQ("2", rows[0][16]);
  EXPECT_EQ("1", rows[1][0]);
  EXPECT_NEAR(18.75, std::stod(rows[1][2]), 1e-9);
  EXPECT_EQ("4", rows[3][0]);
  EXPECT_NEAR(12.5, std::stod(rows[3][7]), 1e-9);
  const std::string script = read_file_text(r.script);
  EXPECT_NE(std::string::npos, script.find("set logscale x"));
  EXPECT_NE(std::string::npos, script.find("with yerrorlines"));
  EXPECT_NE(std::string::npos, script.find("title \"ks-route\""));
  // several inputs: their rows together; a row without robots has no ratio
  const GapRatioChartData twice = gap_ratio_chart_data({kRealGapCsv, kRealGapCsv}, {"a.csv", "b.csv"});
  EXPECT_EQ(24u, twice.scenarios);
  EXPECT_EQ((std::vector<std::size_t>{4, 8, 8, 4}), twice.scenarios_per_ratio);
  EXPECT_DOUBLE_EQ(18.75, twice.series[0][1].mean);
  std::string no_robots = kRealGapCsv;
  no_robots.replace(no_robots.find("any,2,1,0"), 9, "any,2,0,0");
  EXPECT_THROW(gap_ratio_chart_data({no_robots}, {"z.csv"}), Error);
}

TEST(GapChart, ThePercentAxisStopsAt100) {
  // a gap is a percent: both gap charts autoscale from 0 but never past 100, whatever the data
  // (an interval past 100 is drawn at 100; the growth charts are not percents)
  const GapChartData d = gap_chart_data({gap_csv(gap_study())}, {"gap.csv"});
  ASSERT_GT(*d.cells[0][1].ci_high, 100.0);  // rs on any: 25, 75, 0 %
  for (const Figure& f : {gap_figure(d), gap_ratio_figure(gap_ratio_chart_data({kRealGapCsv}, {"gap.csv"}))}) {
    EXPECT_NE(std::string::npos, f.commands.find("\nset yrange [0:*<100]\n")) << f.commands;
    EXPECT_EQ(std::string::npos, f.commands.find("set yrange [0:*]")) << f.commands;
    EXPECT_NE(std::string::npos, f.commands.find("> 100 ? 100 :")) << f.commands;
  }
  for (const Figure& f : growth_figures(growth_chart_data(
           "class,capacities,n,m,seed,status,value,upper_bound,nodes,seconds\nunc,sim,10,2,1,optimal,50,50,3,0.001\n",
           "growth.csv"))) {
    EXPECT_EQ(std::string::npos, f.commands.find("yrange")) << f.commands;
  }
}

// ---- growth ----

constexpr const char* kGrowthCsv =
    "class,capacities,n,m,seed,status,value,upper_bound,nodes,seconds\n"
    "unc,sim,10,2,1,optimal,50,50,3,0.001\n"
    "unc,sim,10,2,2,optimal,50,50,7,0.004\n"
    "unc,sim,10,2,3,feasible,50,60,1000,0.5\n"
    "unc,sim,40,2,1,optimal,90,90,40,0.02\n"
    "unc,sim,40,2,2,optimal,90,90,60,0.04\n"
    "ss,sim,10,2,1,optimal,10,10,2,0.002\n"
    "ss,sim,40,2,1,optimal,10,10,900,0.3\n";

TEST(GrowthChart, MedianMinMaxPerClassAndN) {
  const std::vector<GrowthSeries> s = growth_chart_data(kGrowthCsv, "growth.csv");
  ASSERT_EQ(2u, s.size());
  EXPECT_EQ("unc", s[0].instance_class);
  EXPECT_EQ(2, s[0].m);
  ASSERT_EQ(2u, s[0].points.size());
  const GrowthPoint& p = s[0].points[0];
  EXPECT_DOUBLE_EQ(10.0, p.n);
  EXPECT_EQ(3u, p.count);
  EXPECT_EQ(2u, p.proven);
  EXPECT_DOUBLE_EQ(0.004, p.seconds_median);
  EXPECT_DOUBLE_EQ(0.001, p.seconds_min);
  EXPECT_DOUBLE_EQ(0.5, p.seconds_max);
  EXPECT_DOUBLE_EQ(7.0, p.nodes_median);
  EXPECT_DOUBLE_EQ(1000.0, p.nodes_max);
  // two instances: the median is their mean
  EXPECT_DOUBLE_EQ((0.02 + 0.04) / 2, s[0].points[1].seconds_median);
  EXPECT_DOUBLE_EQ((40.0 + 60.0) / 2, s[0].points[1].nodes_median);
  EXPECT_EQ("ss", s[1].instance_class);
  EXPECT_DOUBLE_EQ(900.0, s[1].points[1].nodes_median);
  EXPECT_THROW(growth_chart_data("class,capacities,n,m,seed,status,value,upper_bound,nodes,seconds\n", "g.csv"), Error);
  EXPECT_THROW(growth_chart_data("class,capacities,n,m,seed,status,value,upper_bound,nodes,seconds\nunc,sim,x,2,1,optimal,1,1,1,1\n",
                                 "g.csv"),
               Error);
  EXPECT_THROW(growth_chart_data("n,seconds\n1,2\n", "g.csv"), Error);
}

TEST(GrowthChart, ASolverColumnSplitsTheSeries) {
  // the same rows once for each solver: the series and their titles name it
  std::string csv = "solver," + std::string(kGrowthCsv).substr(0, std::string(kGrowthCsv).find('\n') + 1);
  std::istringstream rows(std::string(kGrowthCsv).substr(std::string(kGrowthCsv).find('\n') + 1));
  std::string text;
  for (std::string line; std::getline(rows, line);) text += line + "\n";
  for (const char* solver : {"mkp", "gap"}) {
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) csv += std::string(solver) + "," + line + "\n";
  }
  const std::vector<GrowthSeries> s = growth_chart_data(csv, "growth.csv");
  ASSERT_EQ(4u, s.size());
  EXPECT_EQ("mkp", s[0].solver);
  EXPECT_EQ("gap", s[2].solver);
  EXPECT_EQ("unc", s[2].instance_class);
  EXPECT_DOUBLE_EQ(0.004, s[2].points[0].seconds_median);
  const std::vector<Figure> f = growth_figures(s);
  ASSERT_EQ(2u, f.size());
  EXPECT_NE(std::string::npos, f[0].commands.find("title \"gap unc\""));
  EXPECT_NE(std::string::npos, f[0].commands.find("Exact solvers"));
  const std::string dir = fresh_dir("growth_solver");
  write(dir + "/growth.csv", csv);
  EXPECT_EQ(PlotInput::growth, detect_plot_input(dir + "/growth.csv"));
}

TEST(GrowthChart, TimeAndNodesChartsOnLogScales) {
  const std::string dir = fresh_dir("growth");
  write(dir + "/growth.csv", kGrowthCsv);
  EXPECT_EQ(PlotInput::growth, detect_plot_input(dir));
  EXPECT_EQ(PlotInput::growth, detect_plot_input(dir + "/growth.csv"));
  PlotOptions o;
  o.out_dir = dir + "/plots";
  const PlotReport r = plot_input({dir + "/growth.csv"}, PlotInput::growth, o);
  expect_charts(r, 2, o);
  EXPECT_EQ(dir + "/plots/growth_seconds.png", r.images[0]);
  EXPECT_EQ(dir + "/plots/growth_nodes.png", r.images[1]);
  // blocks per class: n median min max instances proven
  const auto rows = data_rows(r.data_files[0]);
  ASSERT_EQ(2u + 2 + 2, rows.size());  // two rows, a two-line block break, two rows
  EXPECT_EQ((std::vector<std::string>{"10", "0.004", "0.001", "0.5", "3", "2"}), rows[0]);
  ASSERT_EQ(6u, rows[1].size());
  EXPECT_DOUBLE_EQ((0.02 + 0.04) / 2, std::stod(rows[1][1]));
  EXPECT_EQ("0.04", rows[1][3]);
  EXPECT_EQ((std::vector<std::string>{"10", "0.002", "0.002", "0.002", "1", "1"}), rows[4]);
  const auto nodes = data_rows(r.data_files[1]);
  EXPECT_EQ((std::vector<std::string>{"40", "900", "900", "900", "1", "1"}), nodes[5]);
  const std::string script = read_file_text(r.script);
  EXPECT_NE(std::string::npos, script.find("set logscale xy"));
  EXPECT_NE(std::string::npos, script.find("solve time (seconds, log scale)"));
  EXPECT_NE(std::string::npos, script.find("title \"unc\""));
}

// ---- tune ----

// the tuner's own cheap stand-in for the simulator: a smooth top plus per-scenario noise
std::optional<double> cheap(const TunedSetting& t, const PoolEntry& e) {
  const UtilityWeights& w = t.utility.weights;
  Rng rng(e.scenario_seed);
  return 60.0 - 200.0 * (w.proximity - 0.3) * (w.proximity - 0.3) + rng.uniform(-1.0, 1.0);
}

TEST(TuneChart, TraceHoldsEveryEvaluationTheBestSoFarAndTheTestResult) {
  const std::string dir = fresh_dir("tune");
  TuneOptions o;
  GeneratorFamily any;
  any.mode = CapabilityMode::Any;
  o.pools.families = {any};
  o.pools.task_counts = {5};
  o.pools.robot_counts = {2};
  o.search.budget = 14;
  o.train = 4;
  o.validation = 6;
  o.test = 20;
  o.candidates = 2;
  o.bootstrap = 200;
  o.seed = 3;
  o.out_dir = dir;
  FunctionPoolEvaluator ev(cheap);
  const TuneReport report = run_tuning(o, ev);
  const RepeatResult& rr = report.repeats.at(0);

  EXPECT_EQ(PlotInput::tune, detect_plot_input(dir));
  EXPECT_EQ(PlotInput::tune, detect_plot_input(dir + "/evaluations.csv"));
  const TuneTrace t = read_tune_trace(dir);
  EXPECT_EQ("pct_complete", t.objective);
  EXPECT_TRUE(t.maximize);
  ASSERT_EQ(1u, t.repeats.size());
  const TuneTrace::Repeat& rep = t.repeats[0];
  EXPECT_EQ(static_cast<std::size_t>(report.evaluations), rep.evaluations.size());
  EXPECT_DOUBLE_EQ(rr.test.mean_default, rep.test_default);
  EXPECT_DOUBLE_EQ(rr.test.mean_tuned, rep.test_picked);
  EXPECT_DOUBLE_EQ(rr.test.t_ci.low, rep.test_ci_low);
  // the best so far: never worse, and ending at the best of references and search, and of
  // the random search
  const auto search = best_so_far(rep, true, false);
  const auto random = best_so_far(rep, true, true);
  ASSERT_EQ(static_cast<std::size_t>(rr.reference_evaluations + rr.search_evaluations), search.size());
  ASSERT_EQ(static_cast<std::size_t>(rr.random_evaluations), random.size());
  for (std::size_t i = 1; i < search.size(); ++i) EXPECT_GE(search[i].second, search[i - 1].second);
  double best_reference = rr.references.front().objective;
  for (const Evaluation& e : rr.references) best_reference = std::max(best_reference, e.objective);
  EXPECT_DOUBLE_EQ(std::max(best_reference, rr.best_search_train), search.back().second);
  ASSERT_FALSE(random.empty());
  EXPECT_DOUBLE_EQ(rr.best_random_train, random.back().second);
  // minimising: the smallest so far
  const auto low = best_so_far(rep, false, false);
  double smallest = rep.evaluations.front().objective;
  for (const TraceEvaluation& e : rep.evaluations) {
    if (e.phase == "reference" || e.phase == "search") smallest = std::min(smallest, e.objective);
  }
  EXPECT_DOUBLE_EQ(smallest, low.back().second);

  PlotOptions po;
  po.out_dir = dir + "/plots";
  const PlotReport r = plot_input({dir}, PlotInput::tune, po);
  expect_charts(r, 1, po);
  // blocks: reference, search, random, validation, two best-so-far lines, test default, test picked
  const auto rows = data_rows(r.data_files[0]);
  std::vector<std::size_t> sizes(1, 0);
  for (const auto& row : rows) {
    if (row.empty()) {
      if (sizes.back() != 0) sizes.push_back(0);
    } else {
      ++sizes.back();
    }
  }
  ASSERT_EQ(8u, sizes.size());
  EXPECT_EQ(static_cast<std::size_t>(rr.reference_evaluations), sizes[0]);
  EXPECT_EQ(static_cast<std::size_t>(rr.search_evaluations), sizes[1]);
  EXPECT_EQ(static_cast<std::size_t>(rr.random_evaluations), sizes[2]);
  EXPECT_EQ(static_cast<std::size_t>(rr.validation_evaluations), sizes[3]);
  EXPECT_EQ(search.size(), sizes[4]);
  EXPECT_EQ(1u, sizes[6]);
  EXPECT_DOUBLE_EQ(rr.test.mean_tuned, std::stod(rows.back()[1]));
  const std::string script = read_file_text(r.script);
  EXPECT_NE(std::string::npos, script.find("test pool: picked"));
  EXPECT_NE(std::string::npos, script.find("set xlabel \"evaluation (log order)\""));
}

TEST(TuneChart, PercentObjectivesStopAt100AndMessageCountsAreOnALogAxis) {
  TuneTrace t;
  t.algorithm = "cmaes";
  TuneTrace::Repeat rep;
  rep.evaluations = {{0, "reference", "default", 40.0}, {1, "search", "a", 0.0}, {2, "search", "b", 55.0}};
  rep.test_default = 41.0;
  rep.test_picked = 52.0;
  t.repeats = {rep};
  const auto commands = [&](const std::string& objective, bool maximize) {
    t.objective = objective;
    t.maximize = maximize;
    return tune_figures(t).at(0).commands;
  };
  // % tasks complete: autoscaled, never past 100; a linear axis
  const std::string pct = commands("pct_complete", true);
  EXPECT_NE(std::string::npos, pct.find("\nset yrange [*:*<100]\n")) << pct;
  EXPECT_EQ(std::string::npos, pct.find("logscale")) << pct;
  // messages: a log axis, the J of 0 left out
  const std::string msg = commands("communications", false);
  EXPECT_NE(std::string::npos, msg.find("\nset logscale y\n")) << msg;
  EXPECT_NE(std::string::npos, msg.find("using 1:(column(2) > 0 ? column(2) : NaN) with")) << msg;
  EXPECT_NE(std::string::npos, msg.find("(mean over the pool's scenarios, log scale)")) << msg;
  EXPECT_EQ(std::string::npos, msg.find("yrange")) << msg;
  // other objectives (a weighted sum too): neither
  for (const char* other : {"utility_achieved", "pct_complete:1,communications:0.001"}) {
    const std::string c = commands(other, true);
    EXPECT_EQ(std::string::npos, c.find("yrange")) << c;
    EXPECT_EQ(std::string::npos, c.find("logscale")) << c;
  }
  // messages that are all 0: nothing for a log axis, so a linear one
  for (TraceEvaluation& e : t.repeats[0].evaluations) e.objective = 0.0;
  t.repeats[0].test_default = t.repeats[0].test_picked = 0.0;
  EXPECT_EQ(std::string::npos, commands("communications", false).find("logscale"));
}

// ---- recognising the input ----

TEST(PlotInputs, RecognisedByFolderAndHeaderOrNamed) {
  const std::string dir = fresh_dir("detect");
  fs::create_directories(dir + "/bench");
  write(dir + "/bench/bench.json", "{}");
  EXPECT_EQ(PlotInput::bench, detect_plot_input(dir + "/bench"));
  write(dir + "/runs.csv", "x\n");
  EXPECT_EQ(PlotInput::bench, detect_plot_input(dir + "/runs.csv"));
  write(dir + "/r.csv", run_columns_header(run_metric_columns()) + "\n");  // a CSV of `dta run`
  EXPECT_EQ(PlotInput::bench, detect_plot_input(dir + "/r.csv"));
  fs::create_directories(dir + "/online");
  write(dir + "/online/online.csv", gap_csv(gap_study()));
  EXPECT_EQ(PlotInput::gap, detect_plot_input(dir + "/online"));
  write(dir + "/other.csv", "a,b,c\n1,2,3\n");
  EXPECT_THROW(detect_plot_input(dir + "/other.csv"), Error);
  EXPECT_THROW(detect_plot_input(dir + "/none"), Error);
  fs::create_directories(dir + "/empty");
  EXPECT_THROW(detect_plot_input(dir + "/empty"), Error);
  EXPECT_EQ(PlotInput::growth, parse_plot_input("growth"));
  EXPECT_EQ("tune", to_string(PlotInput::tune));
  EXPECT_THROW(parse_plot_input("histogram"), Error);
  // one input only, except for gap charts
  PlotOptions o;
  o.out_dir = dir + "/plots";
  EXPECT_THROW(plot_input({dir + "/a", dir + "/b"}, PlotInput::growth, o), Error);
  EXPECT_THROW(plot_input({}, PlotInput::gap, o), Error);
}

}  // namespace
}  // namespace dta
