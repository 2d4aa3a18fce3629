// Charts of a benchmark study: from the harness's results (bench.json and runs.csv of
// `dta bench`, or the CSV of `dta run`: the same columns, docs/model.md#result-schema), the
// study's chart set drawn by gnuplot from generated scripts and data files.
//
//   dta::PlotOptions o;  o.out_dir = "plots";  o.format = dta::PlotFormat::png;
//   dta::PlotReport r = dta::plot_results("bench-comparison", o);  // r.images: the chart files
//
// Charts: five metrics (% tasks complete, total distance, utility achieved, communications,
// distance per task) against the number of tasks and against difficulty (tasks per robot),
// each per scenario family, with one series per allocator variant, and the "MR series" (one
// series per robot count, one chart per variant). Each point is the mean over the runs of
// that x value and series with its 95% Student t interval drawn as a band (sim/stats.h).
// Runs where the metric is undefined (no completed task) are left out of the point.
// The y axis of % tasks complete is 0..100 (a band reaching past either end is drawn to it;
// the data file keeps the interval as computed). Communications are on a logarithmic y axis
// from the power of ten at or below the smallest positive mean: a mean of 0 (every run of the
// point sent nothing) cannot be shown there and is left out of the line (the data file keeps
// it; the series' legend entry says so), and a band's lower end below the axis (a t interval often reaches below 0) is drawn to
// the bottom edge; a chart whose means are all 0 keeps a linear axis. The other charts have a
// linear y axis from 0.
// Every chart has a data file NAME.dat (gnuplot blocks, one per series) and is drawn by one
// generated script plots.gp; gnuplot is the only drawing code.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "benchmarks/bench_results.h"

namespace dta {

enum class PlotFormat { png, svg, pdf };
// "png", "svg", "pdf"; throws dta::Error listing them
PlotFormat parse_plot_format(std::string_view name);
std::string_view to_string(PlotFormat format);

// the measured quantity of a chart (y axis)
enum class ChartMetric { pct_complete, total_distance, utility_achieved, communications, distance_per_task };
// the x axis: number of tasks, or difficulty = tasks / robots
enum class ChartAxis { num_tasks, difficulty };
// one series per allocator variant, or one per robot count (the study's "MR series")
enum class ChartSeries { allocator, robot_count };

struct ChartKind {
  ChartMetric metric = ChartMetric::pct_complete;
  ChartAxis axis = ChartAxis::num_tasks;
  ChartSeries series = ChartSeries::allocator;
  friend bool operator==(const ChartKind&, const ChartKind&) = default;
};

// every kind, in output order (5 metrics x 2 axes x 2 series)
std::vector<ChartKind> all_chart_kinds();
// the study's plot method name, e.g. createPercentTasksCompleteVsNumTasksChart,
// createTotalEnergyExpendedVsDifficultyMRChart
std::string study_method_name(const ChartKind& kind);
// its inverse; throws dta::Error listing the known names
ChartKind parse_study_method(std::string_view name);
// the names of `names` (PlotMethodNames.N of a study configuration) that are chart methods;
// the others (the study also lists robot classes there) go to `ignored` when given
std::vector<std::string> chart_methods_of(const std::vector<std::string>& names,
                                          std::vector<std::string>* ignored = nullptr);
// our file stem, e.g. pct_complete_vs_tasks, total_distance_vs_difficulty_mr
std::string chart_stem(const ChartKind& kind);

struct PlotOptions {
  std::string out_dir = "plots";          // folder for the charts, data files and plots.gp
  PlotFormat format = PlotFormat::png;    // image format of the charts
  int width = 900;                        // chart width (pixels for png/svg; x 1/100 inch for pdf)
  int height = 600;                       // chart height, same unit as width
  std::vector<std::string> methods;       // study plot method names selecting the charts; empty: all
  std::string gnuplot = "gnuplot";        // the program (a name looked up in PATH, or a path)
  // throws dta::Error naming the field
  void validate() const;
};

// One point of a series: the summary of the runs with that x value.
struct ChartPoint {
  double x = 0.0;
  double mean = 0.0;
  std::optional<double> ci_low;   // 95% interval (nullopt with fewer than 2 runs)
  std::optional<double> ci_high;
  std::size_t count = 0;          // runs where the metric is defined
  std::size_t undefined = 0;      // runs left out (metric undefined)
};

struct ChartSeriesData {
  std::string title;               // legend entry, e.g. "UF" or "4 robots"
  std::vector<ChartPoint> points;  // sorted by x; only x values with at least one defined run
};

struct Chart {
  ChartKind kind;
  std::string family;              // scenario family name
  std::string variant;             // MR charts: the variant; empty otherwise
  std::string stem;                // file name without extension, unique in the set
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_x = true;               // tasks and difficulty span decades in the study
  bool log_y = false;              // communications: message counts span decades (see gnuplot_script)
  bool percent_y = false;          // % tasks complete: the y axis is 0..100
  std::vector<ChartSeriesData> series;  // series without any defined point are left out
};

// The charts of a study (pure: the same results give the same charts).
std::vector<Chart> make_charts(const BenchMeta& meta, const std::vector<RunRow>& rows,
                               const std::vector<ChartKind>& kinds);
// The value of `metric` in a run, or nullopt when undefined there (total distance is
// fleet distance per completed task x tasks completed, so undefined without a completion).
std::optional<double> chart_value(const BenchMeta& meta, const RunRow& row, ChartMetric metric);

// A chart's data file: a comment header, then one gnuplot block per series (two blank lines
// between blocks) of lines "x mean ci_low ci_high count undefined", '?' for an undefined value.
std::string chart_data_text(const Chart& chart);
// The gnuplot script drawing every chart of `charts` from its data file into the folder
// it runs in (file names relative); each chart sets its own y axis (range, linear or log).
std::string gnuplot_script(const std::vector<Chart>& charts, const PlotOptions& options);

struct PlotReport {
  std::vector<std::string> images;      // chart files written, in chart order
  std::vector<std::string> data_files;  // their data files
  std::string script;                   // the gnuplot script's path
  std::size_t skipped = 0;              // charts left out because no run defined their metric
};

// Reads RESULTS (a `dta bench` output folder, its runs.csv, or a CSV of `dta run`), writes the
// data files and the script into options.out_dir and runs gnuplot there. Throws dta::Error on
// unreadable results, a missing gnuplot (naming the package) or a gnuplot failure (with its
// message).
PlotReport plot_results(const std::string& results, const PlotOptions& options);
// Reads the description and rows of a results folder (bench.json and runs.csv), or of a CSV
// of `dta run` (read_run_csv).
std::pair<BenchMeta, std::vector<RunRow>> read_results(const std::string& results);
// whether `line` begins the header of a `dta run` CSV (docs/model.md#result-schema)
bool is_run_csv_header(std::string_view line);
// A `dta run` CSV (`where` names it in errors) as results of one family "run" with one variant
// per allocator (in order of first appearance), the tasks and robots of each row's scenario;
// throws dta::Error on another header (an older dta run's, too) or a bad row.
std::pair<BenchMeta, std::vector<RunRow>> read_run_csv(const std::string& text, const std::string& where);
// The full path of `program` (a name searched in PATH, or a path), or empty when not found.
std::string find_program(const std::string& program);

}  // namespace dta
