#include "plots/plots.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "benchmarks/suites.h"
#include "model/error.h"
#include "model/generator.h"
#include "plots/test_images.h"
#include "sim/stats.h"

namespace dta {
namespace {

namespace fs = std::filesystem;

// a small study: 2 families x tasks {2, 5, 10} x robots {1, 2} x 3 scenarios x variants UF, RS,
// with values made from the row's numbers so each cell has a known spread
struct SmallStudy {
  BenchMeta meta;
  std::vector<RunRow> rows;
};

std::size_t col(const BenchMeta& m, const std::string& name) {
  for (std::size_t i = 0; i < m.metrics.size(); ++i) {
    if (m.metrics[i].name == name) return i;
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

SmallStudy small_study() {
  SmallStudy s;
  s.meta.suite = "small";
  s.meta.title = "a small study";
  s.meta.families = {{"homogeneous", "Homogeneous"}, {"multi", "Multi"}};
  s.meta.variants = {"UF", "RS"};
  s.meta.allocators = {"UF", "RS"};
  s.meta.metrics = run_metric_columns();
  const std::size_t nm = s.meta.metrics.size();
  std::size_t scenario = 0;
  for (std::size_t f = 0; f < 2; ++f) {
    for (int t : {2, 5, 10}) {
      for (int r : {1, 2}) {
        for (int i = 0; i < 3; ++i, ++scenario) {
          for (std::size_t v = 0; v < 2; ++v) {
            RunRow row;
            row.job = scenario * 2 + v;
            row.family = f;
            row.run = {.scenario = "s" + std::to_string(scenario), .allocator = s.meta.allocators[v],
                       .run_seed = 7, .tasks = t, .robots = r};
            row.index = i;
            row.scenario_seed = 1000 + scenario;
            row.variant = v;
            row.values.assign(nm, std::nullopt);
            const double completed = std::min<double>(t, 1 + i + static_cast<double>(v) + r);
            row.values[col(s.meta, "tasks_completed")] = completed;
            row.values[col(s.meta, "pct_complete")] = 100.0 * completed / t;
            row.values[col(s.meta, "messages")] = 10.0 * t + 3.0 * i + 7.0 * static_cast<double>(v) + static_cast<double>(f);
            // one run of each cell without a completed task metric: utility undefined there
            if (i != 2) row.values[col(s.meta, "utility_achieved")] = 0.01 * (1 + i) / t;
            row.values[col(s.meta, "distance_per_task")] = 100.0 + 10.0 * i + r;
            row.values[col(s.meta, "fleet_distance_per_task")] = 150.0 + 5.0 * i * i + static_cast<double>(v);
            s.rows.push_back(row);
          }
        }
      }
    }
  }
  s.meta.scenarios = scenario;
  return s;
}

std::string write_study(const SmallStudy& s) {
  const fs::path dir = fs::temp_directory_path() / ("dta_plots_test_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "results");
  write_outputs((dir / "results").string(), make_outputs(s.meta, s.rows, Shard{}));
  return dir.string();
}

using testing::png_size;

// the blocks of a data file: per series, rows of 6 fields
std::vector<std::vector<std::vector<std::string>>> read_blocks(const std::string& path) {
  std::vector<std::vector<std::vector<std::string>>> blocks(1);
  std::istringstream in(read_file_text(path));
  std::string line;
  int blank = 0;
  while (std::getline(in, line)) {
    if (line.empty()) {
      if (++blank == 2) blocks.emplace_back();
      continue;
    }
    blank = 0;
    if (line[0] == '#') continue;
    std::istringstream ls(line);
    std::vector<std::string> f;
    std::string w;
    while (ls >> w) f.push_back(w);
    blocks.back().push_back(f);
  }
  return blocks;
}

TEST(PlotNames, StudyMethodsRoundTripAndAreUnique) {
  const auto kinds = all_chart_kinds();
  EXPECT_EQ(5u * 2u * 2u, kinds.size());
  std::set<std::string> names;
  for (const ChartKind& k : kinds) {
    const std::string n = study_method_name(k);
    EXPECT_TRUE(names.insert(n).second) << n;
    EXPECT_EQ(k, parse_study_method(n));
  }
  EXPECT_EQ("createPercentTasksCompleteVsNumTasksChart",
            study_method_name({ChartMetric::pct_complete, ChartAxis::num_tasks, ChartSeries::allocator}));
  EXPECT_EQ("pct_complete_vs_tasks", chart_stem({ChartMetric::pct_complete, ChartAxis::num_tasks, ChartSeries::allocator}));
  EXPECT_THROW(parse_study_method("createFooChart"), Error);
  EXPECT_THROW(parse_plot_format("gif"), Error);
  EXPECT_EQ(PlotFormat::svg, parse_plot_format("svg"));
}

TEST(PlotOptions, ValidateNamesTheField) {
  PlotOptions o;
  o.width = 5;
  try {
    o.validate();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("width"), std::string::npos);
  }
  o = PlotOptions{};
  o.methods = {"UtilityMobileRobot"};
  EXPECT_THROW(o.validate(), Error);
}

TEST(PlotCharts, PointsAreTheSummariesOfTheRuns) {
  const SmallStudy s = small_study();
  const auto charts = make_charts(s.meta, s.rows, all_chart_kinds());
  // per-allocator kinds: one chart per family; MR kinds: one per family and variant
  EXPECT_EQ(10u * 2u + 10u * 2u * 2u, charts.size());
  const std::size_t c_msg = col(s.meta, "messages");
  for (const Chart& c : charts) {
    if (c.kind.metric != ChartMetric::communications || c.kind.axis != ChartAxis::num_tasks ||
        c.kind.series != ChartSeries::allocator || c.family != "multi") {
      continue;
    }
    ASSERT_EQ(2u, c.series.size());
    EXPECT_EQ("UF", c.series[0].title);
    ASSERT_EQ(3u, c.series[1].points.size());
    // RS at 5 tasks: the 6 runs (2 robot counts x 3 scenarios) of family multi
    std::vector<double> v;
    for (const RunRow& r : s.rows) {
      if (r.family == 1 && r.variant == 1 && r.run.tasks == 5) v.push_back(*r.values[c_msg]);
    }
    const Summary sum = summarize(v);
    const ChartPoint& p = c.series[1].points[1];
    EXPECT_DOUBLE_EQ(5.0, p.x);
    EXPECT_DOUBLE_EQ(10.0 * 5 + 3.0 * (0 + 1 + 2) / 3 + 7.0 + 1.0, p.mean);
    EXPECT_DOUBLE_EQ(*sum.mean, p.mean);
    EXPECT_DOUBLE_EQ(*sum.ci_low(), *p.ci_low);
    EXPECT_DOUBLE_EQ(*sum.ci_high(), *p.ci_high);
    EXPECT_EQ(6u, p.count);
  }
  // total distance = fleet distance per task x completed
  const RunRow& r0 = s.rows[0];
  EXPECT_DOUBLE_EQ(150.0 * std::min(2.0, 1.0 + 0 + 0 + 1),
                   *chart_value(s.meta, r0, ChartMetric::total_distance));
}

// a `dta run` CSV of the homogeneous family's runs: one family, a series per allocator, and
// the charts of those runs equal the bench's charts of that family
TEST(PlotResults, ReadsTheCsvOfDtaRun) {
  const SmallStudy s = small_study();
  std::string csv = run_columns_header(run_metric_columns()) + "\n";
  std::vector<RunRow> homogeneous;
  for (const RunRow& r : s.rows) {
    if (r.family != 0) continue;
    csv += format_run_fields(r.run, r.values) + "\n";
    homogeneous.push_back(r);
  }
  const auto [meta, rows] = read_run_csv(csv, "dir/r.csv");
  ASSERT_EQ(1u, meta.families.size());
  EXPECT_EQ("run", meta.families[0].name);
  EXPECT_EQ((std::vector<std::string>{"UF", "RS"}), meta.variants);
  EXPECT_EQ(run_metric_columns().size(), meta.metrics.size());
  ASSERT_EQ(homogeneous.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(homogeneous[i].run, rows[i].run);
    EXPECT_EQ(homogeneous[i].values, rows[i].values);
    EXPECT_EQ(homogeneous[i].variant, rows[i].variant);
    EXPECT_EQ(0u, rows[i].family);
  }
  const std::vector<Chart> from_run = make_charts(meta, rows, all_chart_kinds());
  const std::vector<Chart> from_bench = make_charts(s.meta, s.rows, all_chart_kinds());
  std::size_t compared = 0;
  for (const Chart& b : from_bench) {
    if (b.family != "homogeneous") continue;
    for (const Chart& r : from_run) {
      if (r.kind == b.kind && r.variant == b.variant) {
        ASSERT_EQ(b.series.size(), r.series.size()) << b.stem;
        for (std::size_t k = 0; k < b.series.size(); ++k) {
          EXPECT_EQ(b.series[k].title, r.series[k].title);
          ASSERT_EQ(b.series[k].points.size(), r.series[k].points.size()) << b.stem;
          for (std::size_t p = 0; p < b.series[k].points.size(); ++p) {
            EXPECT_EQ(b.series[k].points[p].mean, r.series[k].points[p].mean) << b.stem;
            EXPECT_EQ(b.series[k].points[p].count, r.series[k].points[p].count) << b.stem;
          }
        }
        ++compared;
      }
    }
  }
  EXPECT_EQ(10u + 10u * 2, compared);  // 10 kinds with a series per allocator, 10 MR kinds x 2 allocators

  EXPECT_TRUE(is_run_csv_header(run_columns_header(run_metric_columns())));
  EXPECT_FALSE(is_run_csv_header(csv_header(s.meta)));
  // the columns of an older dta run, and another header: errors that say so
  try {
    read_run_csv("scenario,allocator,seed,tasks_total,tasks_completed\n", "old.csv");
    ADD_FAILURE() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("older dta run"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_run_csv("scenario,allocator,run_seed\n", "x.csv"), Error);
  EXPECT_THROW(read_run_csv(run_columns_header(run_metric_columns()) + "\n", "none.csv"), Error);  // no run
  EXPECT_THROW(read_run_csv(run_columns_header(run_metric_columns()) + "\na.txt,UF,1,2,1,0.5\n", "short.csv"), Error);
}

TEST(PlotResults, MissingGnuplotIsAClearError) {
  const SmallStudy s = small_study();
  const std::string dir = write_study(s);
  PlotOptions o;
  o.out_dir = dir + "/plots-none";
  o.gnuplot = "dta-no-such-gnuplot";
  try {
    plot_results(dir + "/results", o);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot-nox"), std::string::npos) << e.what();
  }
  EXPECT_THROW(plot_results(dir + "/no-such-folder", PlotOptions{}), Error);
  fs::remove_all(dir);
}

TEST(PlotResults, EveryChartIsDrawnFromTheAggregatedNumbers) {
  if (find_program("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed (apt-get install gnuplot-nox)";
  const SmallStudy s = small_study();
  const std::string dir = write_study(s);
  PlotOptions o;
  o.out_dir = dir + "/plots";
  const PlotReport r = plot_results(dir + "/results", o);
  EXPECT_EQ(60u, r.images.size());
  EXPECT_EQ(0u, r.skipped);
  for (const std::string& img : r.images) {
    ASSERT_TRUE(fs::exists(img)) << img;
    EXPECT_GT(fs::file_size(img), 10000u) << img;
    const auto [w, h] = png_size(img);
    EXPECT_EQ(900u, w) << img;
    EXPECT_EQ(600u, h) << img;
  }

  // the data file of % complete vs difficulty, homogeneous, against the runs of the CSV
  const auto [meta, rows] = read_results(dir + "/results");
  EXPECT_EQ(s.rows, rows);
  const auto blocks = read_blocks(o.out_dir + "/homogeneous_pct_complete_vs_difficulty.dat");
  ASSERT_EQ(2u, blocks.size());
  const std::size_t c_pct = col(meta, "pct_complete");
  for (std::size_t v = 0; v < 2; ++v) {
    std::map<double, std::vector<double>> cells;
    for (const RunRow& row : rows) {
      if (row.family == 0 && row.variant == v) cells[double(row.run.tasks) / row.run.robots].push_back(*row.values[c_pct]);
    }
    ASSERT_EQ(cells.size(), blocks[v].size());
    std::size_t k = 0;
    for (const auto& [x, vals] : cells) {
      const Summary sum = summarize(vals);
      const auto& f = blocks[v][k++];
      ASSERT_EQ(6u, f.size());
      EXPECT_DOUBLE_EQ(x, std::stod(f[0]));
      EXPECT_DOUBLE_EQ(*sum.mean, std::stod(f[1]));
      EXPECT_DOUBLE_EQ(*sum.ci_low(), std::stod(f[2]));
      EXPECT_DOUBLE_EQ(*sum.ci_high(), std::stod(f[3]));
      EXPECT_EQ(std::to_string(vals.size()), f[4]);
    }
  }

  // utility: the third scenario of each cell is undefined and counted as such
  const auto ub = read_blocks(o.out_dir + "/multi_utility_achieved_vs_tasks_mr_RS.dat");
  ASSERT_EQ(2u, ub.size());  // robot counts 1 and 2
  for (const auto& block : ub) {
    for (const auto& f : block) {
      EXPECT_EQ("2", f[4]);
      EXPECT_EQ("1", f[5]);
    }
  }

  // PlotMethodNames selects; svg has its dimensions in the root element
  PlotOptions sel;
  sel.out_dir = dir + "/plots-svg";
  sel.format = PlotFormat::svg;
  sel.methods = {"createCommunicationsVsNumTasksChart"};
  const PlotReport rs = plot_results(dir + "/results", sel);
  ASSERT_EQ(2u, rs.images.size());
  EXPECT_EQ(sel.out_dir + "/homogeneous_communications_vs_tasks.svg", rs.images[0]);
  const std::string svg = read_file_text(rs.images[0]);
  EXPECT_NE(svg.find("width=\"900\""), std::string::npos);
  EXPECT_NE(svg.find("Communications vs number of tasks"), std::string::npos);
  EXPECT_NE(svg.find("messages delivered (count, log scale)"), std::string::npos);
  fs::remove_all(dir);
}

// the commands of one chart in a generated script: from its "# STEM" line to the next chart's
std::string script_block(const std::string& script, const std::string& stem) {
  const std::size_t at = script.find("\n# " + stem + "\n");
  if (at == std::string::npos) return {};
  const std::size_t end = script.find("\n# ", at + 1);
  return script.substr(at, end == std::string::npos ? std::string::npos : end - at);
}

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(PlotScript, EachChartSetsItsYAxis) {
  const SmallStudy s = small_study();
  const auto charts = make_charts(s.meta, s.rows, all_chart_kinds());
  // RS completes 4 of 5 tasks or all: a band past 100 % (80, 100, 100 per robot count)
  bool band_past_100 = false;
  for (const Chart& c : charts) {
    EXPECT_EQ(c.kind.metric == ChartMetric::pct_complete, c.percent_y) << c.stem;
    EXPECT_EQ(c.kind.metric == ChartMetric::communications, c.log_y) << c.stem;
    if (c.percent_y) {
      for (const ChartSeriesData& sd : c.series) {
        for (const ChartPoint& p : sd.points) band_past_100 = band_past_100 || (p.ci_high && *p.ci_high > 100.0);
      }
    }
  }
  ASSERT_TRUE(band_past_100);
  const std::string script = gnuplot_script(charts, PlotOptions{});
  // no axis is set for all charts at once: each chart's block sets its own
  EXPECT_FALSE(has(script.substr(0, script.find("\n# ")), "yrange"));
  for (const Chart& c : charts) {
    const std::string b = script_block(script, c.stem);
    ASSERT_FALSE(b.empty()) << c.stem;
    if (c.percent_y) {
      // % complete: 0..100, the band drawn within it
      EXPECT_TRUE(has(b, "\nset yrange [0:100]\n")) << b;
      EXPECT_TRUE(has(b, "\nunset logscale y\n")) << b;
      EXPECT_TRUE(has(b, "(column(4) > 100 ? 100 : column(4))")) << b;
    } else if (c.log_y) {
      // messages: the least mean is 10 x 2 tasks + 3 (i = 0, 1, 2 on average) = 23 (UF,
      // homogeneous) or 24 (multi), so the axis starts at 10
      EXPECT_TRUE(has(b, "\nset logscale y\n")) << b;
      EXPECT_TRUE(has(b, "\nset yrange [10:*]\n")) << b;
      EXPECT_TRUE(has(b, "set ylabel \"messages delivered (count, log scale)\"")) << b;
      EXPECT_TRUE(has(b, "(column(3) < 10 ? 10 : column(3))")) << b;
    } else {
      EXPECT_TRUE(has(b, "\nset yrange [0:*]\n")) << b;
      EXPECT_TRUE(has(b, "\nunset logscale y\n")) << b;
      EXPECT_FALSE(has(b, "yrange [0:100]")) << b;
    }
  }
}

TEST(PlotScript, MeansOfNoMessageAreLeftOffTheLogAxis) {
  // RS sends nothing in family multi: its means there are 0
  SmallStudy s = small_study();
  const std::size_t c_msg = col(s.meta, "messages");
  for (RunRow& r : s.rows) {
    if (r.family == 1 && r.variant == 1) r.values[c_msg] = 0.0;
  }
  const std::vector<ChartKind> kinds = {{ChartMetric::communications, ChartAxis::num_tasks, ChartSeries::allocator},
                                        {ChartMetric::communications, ChartAxis::num_tasks, ChartSeries::robot_count}};
  const auto charts = make_charts(s.meta, s.rows, kinds);
  const std::string script = gnuplot_script(charts, PlotOptions{});
  // UF and RS together: log axis from UF's least mean (24, so 10), RS's zeros left out of the
  // line (NaN) and its band (0..0) drawn at the floor
  const std::string both = script_block(script, "multi_communications_vs_tasks");
  EXPECT_TRUE(has(both, "\nset logscale y\n")) << both;
  EXPECT_TRUE(has(both, "\nset yrange [10:*]\n")) << both;
  EXPECT_TRUE(has(both, "index 1 using 1:(column(2) > 0 ? column(2) : NaN) with linespoints")) << both;
  // the legend says so
  EXPECT_TRUE(has(both, "title \"RS (means of 0 not drawn)\"")) << both;
  EXPECT_TRUE(has(both, "title \"UF\"")) << both;
  // RS by robot count: every mean is 0, nothing to show on a log axis, so a linear one
  const std::string rs = script_block(script, "multi_communications_vs_tasks_mr_RS");
  EXPECT_TRUE(has(rs, "\nunset logscale y\n")) << rs;
  EXPECT_TRUE(has(rs, "\nset yrange [0:*]\n")) << rs;
  EXPECT_TRUE(has(rs, "set ylabel \"messages delivered (count)\"")) << rs;
  // the data file keeps the zeros
  const Chart* rs_chart = nullptr;
  for (const Chart& c : charts) rs_chart = c.stem == "multi_communications_vs_tasks_mr_RS" ? &c : rs_chart;
  ASSERT_NE(nullptr, rs_chart);
  EXPECT_TRUE(has(chart_data_text(*rs_chart), "\n2 0 0 0 3 0\n")) << chart_data_text(*rs_chart);

  // gnuplot draws both (a line with left-out points, a chart of zeros)
  if (find_program("gnuplot").empty()) GTEST_SKIP() << "gnuplot is not installed (apt-get install gnuplot-nox)";
  const std::string dir = write_study(s);
  PlotOptions o;
  o.out_dir = dir + "/plots";
  o.methods = {"createCommunicationsVsNumTasksChart", "createCommunicationsVsNumTasksMRChart"};
  const PlotReport r = plot_results(dir + "/results", o);
  EXPECT_EQ(6u, r.images.size());
  for (const std::string& img : r.images) EXPECT_GT(fs::file_size(img), 10000u) << img;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace dta
