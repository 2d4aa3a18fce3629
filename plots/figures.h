// Charts of the other studies' outputs, drawn by gnuplot like the benchmark charts (plots.h):
//   gap     `dta gap` / `dta hardness online` (gap.csv, online.csv): mean optimality gap per
//           allocator and family, bars with their 95% Student t interval; and the same gap
//           against tasks per robot (log x), one line per allocator; a percent, so y runs
//           from 0 and autoscales no higher than 100 (intervals drawn within 0..100);
//   growth  `dta hardness growth` (growth.csv): solver time and branch-and-bound nodes
//           against n on log scales, one series per instance class (and solver, knapsack
//           count m when the file has several);
//   tune    `dta tune` (result.json, evaluations*.csv): the objective of every evaluation
//           in log order, the best so far, and the test-pool result of the picked setting;
//           J = pct_complete autoscales no higher than 100, J = communications is on a log y
//           axis (a J of 0 left out; linear when no J is positive).
//
//   dta::PlotOptions o;  o.out_dir = "gap-plots";
//   dta::PlotReport r = dta::plot_input({"gap-out"}, dta::detect_plot_input("gap-out"), o);
//
// Each chart is a data file NAME.dat and a block of the generated script figures.gp, so a chart
// can be restyled by editing the script. The aggregations are pure functions (gap_chart_data,
// gap_ratio_chart_data, growth_chart_data, read_tune_trace) so the numbers behind a chart can
// be checked.
#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "model/utility.h"
#include "plots/plots.h"

namespace dta {

// what `dta plot` reads
enum class PlotInput { bench, gap, growth, tune };
const std::vector<NamedValue<PlotInput>>& plot_inputs();
PlotInput parse_plot_input(std::string_view name);  // throws dta::Error listing the names
std::string_view to_string(PlotInput input);

// Recognises `path` by the files of a folder (bench.json; gap.csv or online.csv; growth.csv;
// result.json with evaluations.csv) or by the header line of a file. Throws dta::Error naming
// the path and what each kind looks like.
PlotInput detect_plot_input(const std::string& path);

// one chart: its file stem, data file text and the gnuplot commands drawing it (after
// 'set output'; file names relative to the output folder)
struct Figure {
  std::string stem;
  std::string data;
  std::string commands;
};

// ---- gap ----

struct GapChartData {
  std::vector<std::string> allocators;  // the columns of the CSV, in order
  std::vector<std::string> families;    // in order of first appearance
  // [family][allocator]: the gap in % over the scenarios where the allocator ran (x unused)
  std::vector<std::vector<ChartPoint>> cells;
  std::size_t scenarios = 0;
};
// Reads gap.csv texts (the same allocator columns in each); `where` names them in errors.
GapChartData gap_chart_data(const std::vector<std::string>& csv_texts, const std::vector<std::string>& where);
// "gap_by_family": clustered bars, one group per family, one bar per allocator
Figure gap_figure(const GapChartData& data);

struct GapRatioChartData {
  std::vector<std::string> allocators;  // the columns of the CSV, in order
  std::vector<double> ratios;           // the distinct tasks / robots of the rows, ascending
  std::vector<std::size_t> scenarios_per_ratio;  // rows of each ratio (every family together)
  // [allocator][ratio]: the gap in % over the scenarios of that ratio where the allocator ran
  // (x = the ratio)
  std::vector<std::vector<ChartPoint>> series;
  std::size_t scenarios = 0;
};
// Reads gap.csv texts as gap_chart_data does and groups the rows by tasks / robots (sets of the
// same ratio, e.g. 5 x 10 and 1 x 2, are one x); throws dta::Error naming the row when its
// tasks or robots are < 1.
GapRatioChartData gap_ratio_chart_data(const std::vector<std::string>& csv_texts, const std::vector<std::string>& where);
// "gap_vs_tasks_per_robot": one line per allocator against tasks per robot (log x), with the
// 95% t interval as bars
Figure gap_ratio_figure(const GapRatioChartData& data);

// ---- growth ----

struct GrowthPoint {
  double n = 0.0;
  std::size_t count = 0;   // instances
  std::size_t proven = 0;  // solved to optimality within the node limit
  double seconds_median = 0.0, seconds_min = 0.0, seconds_max = 0.0;
  double nodes_median = 0.0, nodes_min = 0.0, nodes_max = 0.0;
};
struct GrowthSeries {
  std::string solver;          // mkp or gap (empty in a file without the solver column)
  std::string instance_class;  // unc, wcor, ...
  int m = 0;                   // knapsacks
  std::vector<GrowthPoint> points;  // by n
};
// Reads growth.csv; series in order of first appearance of (solver, class, m)
std::vector<GrowthSeries> growth_chart_data(const std::string& csv_text, const std::string& where);
// "growth_seconds" and "growth_nodes": median with min..max bars, log-log
std::vector<Figure> growth_figures(const std::vector<GrowthSeries>& series);

// ---- tune ----

struct TraceEvaluation {
  int index = 0;
  std::string phase;  // reference, search, random, validation
  std::string label;
  double objective = 0.0;
};
struct TuneTrace {
  std::string objective;  // its text, e.g. pct_complete
  bool maximize = true;
  std::string algorithm;
  struct Repeat {
    std::vector<TraceEvaluation> evaluations;  // in log order
    double test_default = 0.0;                 // mean J on the test pool
    double test_picked = 0.0;
    double test_ci_low = 0.0, test_ci_high = 0.0;  // paired t 95% interval of picked - default
  };
  std::vector<Repeat> repeats;
};
// Reads a `dta tune` output folder (result.json and evaluations.csv or evaluations-rK.csv)
TuneTrace read_tune_trace(const std::string& folder);
// best so far over the training-pool evaluations of one search: the references and the
// search phase ("search"), or the random search ("random"); one value per evaluation of the
// phases, in log order, as (index, best)
std::vector<std::pair<int, double>> best_so_far(const TuneTrace::Repeat& repeat, bool maximize, bool random);
// "tune_trace" (one per repeat: tune_trace_rK when there are several)
std::vector<Figure> tune_figures(const TuneTrace& trace);

// ---- drawing ----

// Writes each figure's NAME.dat and the script figures.gp into options.out_dir and runs
// gnuplot there (options.methods is not used here). Throws dta::Error as plot_results does.
PlotReport draw_figures(const std::vector<Figure>& figures, const PlotOptions& options);
// The charts of `inputs` (one folder or file; gap: several, their rows together) of `kind`.
PlotReport plot_input(const std::vector<std::string>& inputs, PlotInput kind, const PlotOptions& options);

// The values of `dta plot`'s flags, as given.
struct PlotCommand {
  std::vector<std::string> inputs;  // at least one
  std::string kind = "auto";        // auto: detect_plot_input of the first input
  std::string out;                  // empty: INPUT/plots for a folder, plots beside a file
  std::string format = "png";
  std::string config;               // its PlotMethodNames.N that name charts join `methods`
  std::vector<std::string> methods;
  int width = 900;
  int height = 600;
};

// `dta plot`: draws the charts of the inputs and writes "plot: N KIND charts in DIR (script
// ...)" to `out`; notes on `err` the config's PlotMethodNames that are not charts. Throws
// dta::Error when chart methods are given for input other than bench results.
void run_plot_command(const PlotCommand& command, std::ostream& out, std::ostream& err);

}  // namespace dta
