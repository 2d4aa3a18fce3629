#include "plots/plots.h"

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "model/error.h"
#include "model/format.h"
#include "model/generator.h"
#include "plots/gnuplot.h"
#include "sim/stats.h"

namespace dta {

namespace {

// ---- names: one table per enum ----

struct MetricInfo {
  ChartMetric metric;
  std::string_view stem;       // our file stem part
  std::string_view study;      // part of the study's method name
  std::string_view title;      // chart title part
  std::string_view y_label;    // y axis with unit
};
constexpr std::array<MetricInfo, 5> kMetrics = {{
    {ChartMetric::pct_complete, "pct_complete", "PercentTasksComplete", "Tasks completed", "tasks completed (%)"},
    {ChartMetric::total_distance, "total_distance", "TotalEnergyExpended", "Total distance moved by the fleet",
     "total distance (area units)"},
    {ChartMetric::utility_achieved, "utility_achieved", "UtilityAchieved", "Utility achieved",
     "utility achieved per completed task (1 / (priority x distance))"},
    {ChartMetric::communications, "communications", "Communications", "Communications",
     "messages delivered (count)"},
    {ChartMetric::distance_per_task, "distance_per_task", "EnergyPerTask", "Distance per completed task",
     "distance per completed task (area units)"},
}};

struct AxisInfo {
  ChartAxis axis;
  std::string_view stem;
  std::string_view study;
  std::string_view x_label;
};
constexpr std::array<AxisInfo, 2> kAxes = {{
    {ChartAxis::num_tasks, "tasks", "NumTasks", "number of tasks"},
    {ChartAxis::difficulty, "difficulty", "Difficulty", "difficulty (tasks per robot)"},
}};

const MetricInfo& info(ChartMetric m) {
  for (const MetricInfo& i : kMetrics) {
    if (i.metric == m) return i;
  }
  throw Error("unknown chart metric");
}
const AxisInfo& info(ChartAxis a) {
  for (const AxisInfo& i : kAxes) {
    if (i.axis == a) return i;
  }
  throw Error("unknown chart axis");
}

// index of a metric column by name; throws naming the results when absent
std::size_t column(const BenchMeta& meta, std::string_view name) {
  for (std::size_t i = 0; i < meta.metrics.size(); ++i) {
    if (meta.metrics[i].name == name) return i;
  }
  throw Error("results of suite '" + meta.suite + "' have no column '" + std::string(name) + "'");
}

std::optional<double> value_at(const RunRow& row, std::size_t c) {
  if (c >= row.values.size()) return std::nullopt;
  return row.values[c];
}

using gnuplot::safe_name;

std::string opt_text(const std::optional<double>& v) { return v ? shortest_number(*v) : std::string("?"); }

}  // namespace

// ---- formats and kinds ----

PlotFormat parse_plot_format(std::string_view name) {
  if (name == "png") return PlotFormat::png;
  if (name == "svg") return PlotFormat::svg;
  if (name == "pdf") return PlotFormat::pdf;
  throw Error("unknown plot format '" + std::string(name) + "' (known: png, svg, pdf)");
}

std::string_view to_string(PlotFormat format) {
  switch (format) {
    case PlotFormat::png: return "png";
    case PlotFormat::svg: return "svg";
    case PlotFormat::pdf: return "pdf";
  }
  return "png";
}

std::vector<ChartKind> all_chart_kinds() {
  std::vector<ChartKind> k;
  for (ChartSeries s : {ChartSeries::allocator, ChartSeries::robot_count}) {
    for (const MetricInfo& m : kMetrics) {
      for (const AxisInfo& a : kAxes) k.push_back({m.metric, a.axis, s});
    }
  }
  return k;
}

std::string study_method_name(const ChartKind& kind) {
  return "create" + std::string(info(kind.metric).study) + "Vs" + std::string(info(kind.axis).study) +
         (kind.series == ChartSeries::robot_count ? "MR" : "") + "Chart";
}

ChartKind parse_study_method(std::string_view name) {
  for (const ChartKind& k : all_chart_kinds()) {
    if (study_method_name(k) == name) return k;
  }
  std::string known;
  for (const ChartKind& k : all_chart_kinds()) known += (known.empty() ? "" : ", ") + study_method_name(k);
  throw Error("unknown plot method '" + std::string(name) + "' (known: " + known + ")");
}

std::vector<std::string> chart_methods_of(const std::vector<std::string>& names, std::vector<std::string>* ignored) {
  std::vector<std::string> known;
  for (const std::string& n : names) {
    bool found = false;
    for (const ChartKind& k : all_chart_kinds()) found = found || study_method_name(k) == n;
    if (found) {
      known.push_back(n);
    } else if (ignored) {
      ignored->push_back(n);
    }
  }
  return known;
}

std::string chart_stem(const ChartKind& kind) {
  return std::string(info(kind.metric).stem) + "_vs_" + std::string(info(kind.axis).stem) +
         (kind.series == ChartSeries::robot_count ? "_mr" : "");
}

void PlotOptions::validate() const {
  if (out_dir.empty()) throw Error("plot options: out_dir is empty");
  if (width < 100 || width > 10000) throw Error("plot options: width must be in 100..10000, not " + std::to_string(width));
  if (height < 100 || height > 10000) throw Error("plot options: height must be in 100..10000, not " + std::to_string(height));
  if (gnuplot.empty()) throw Error("plot options: gnuplot is empty");
  for (const std::string& m : methods) parse_study_method(m);
}

// ---- aggregation ----

std::optional<double> chart_value(const BenchMeta& meta, const RunRow& row, ChartMetric metric) {
  switch (metric) {
    case ChartMetric::pct_complete: return value_at(row, column(meta, "pct_complete"));
    case ChartMetric::utility_achieved: return value_at(row, column(meta, "utility_achieved"));
    case ChartMetric::communications: return value_at(row, column(meta, "messages"));
    case ChartMetric::distance_per_task: return value_at(row, column(meta, "distance_per_task"));
    case ChartMetric::total_distance: {
      const auto per = value_at(row, column(meta, "fleet_distance_per_task"));
      const auto done = value_at(row, column(meta, "tasks_completed"));
      if (!per || !done) return std::nullopt;
      return *per * *done;
    }
  }
  return std::nullopt;
}

std::vector<Chart> make_charts(const BenchMeta& meta, const std::vector<RunRow>& rows,
                               const std::vector<ChartKind>& kinds) {
  std::vector<Chart> charts;
  std::set<std::string> stems;
  // robot counts present, in increasing order (the MR series)
  std::set<int> robot_counts;
  for (const RunRow& r : rows) robot_counts.insert(r.run.robots);

  for (const ChartKind& kind : kinds) {
    const MetricInfo& mi = info(kind.metric);
    const AxisInfo& ai = info(kind.axis);
    // MR charts: one per variant; others: one with every variant as a series
    const std::size_t per_family = kind.series == ChartSeries::robot_count ? meta.variants.size() : 1;
    for (std::size_t f = 0; f < meta.families.size(); ++f) {
      for (std::size_t v = 0; v < per_family; ++v) {
        Chart c;
        c.kind = kind;
        c.family = meta.families[f].name;
        c.x_label = std::string(ai.x_label);
        c.y_label = std::string(mi.y_label);
        c.log_y = kind.metric == ChartMetric::communications;
        c.percent_y = kind.metric == ChartMetric::pct_complete;
        const std::string family_label = meta.families[f].label.empty() ? c.family : meta.families[f].label;
        std::string stem = safe_name(c.family) + "_" + chart_stem(kind);
        c.title = std::string(mi.title) + " vs " + std::string(ai.x_label) + "\n" + family_label;
        if (kind.series == ChartSeries::robot_count) {
          c.variant = meta.variants[v];
          stem += "_" + safe_name(c.variant);
          c.title += ", " + c.variant + " by robot count";
        }
        // names that differ only in unsafe characters get the variant index
        if (stems.count(stem)) stem += "_" + std::to_string(v);
        stems.insert(stem);
        c.stem = stem;

        // collect the values per (series, x), in row order so sums are reproducible
        const std::size_t nseries = kind.series == ChartSeries::allocator ? meta.variants.size() : robot_counts.size();
        std::vector<std::map<double, std::pair<std::vector<double>, std::size_t>>> cells(nseries);
        for (const RunRow& r : rows) {
          if (r.family != f) continue;
          if (kind.series == ChartSeries::robot_count && r.variant != v) continue;
          if (r.run.robots <= 0) continue;
          std::size_t s = r.variant;
          if (kind.series == ChartSeries::robot_count) {
            s = static_cast<std::size_t>(std::distance(robot_counts.begin(), robot_counts.find(r.run.robots)));
          }
          if (s >= nseries) continue;
          const double x = kind.axis == ChartAxis::num_tasks
                               ? static_cast<double>(r.run.tasks)
                               : static_cast<double>(r.run.tasks) / static_cast<double>(r.run.robots);
          auto& cell = cells[s][x];
          if (const auto val = chart_value(meta, r, kind.metric)) {
            cell.first.push_back(*val);
          } else {
            ++cell.second;
          }
        }
        auto rc = robot_counts.begin();
        for (std::size_t s = 0; s < nseries; ++s) {
          ChartSeriesData sd;
          if (kind.series == ChartSeries::allocator) {
            sd.title = meta.variants[s];
          } else {
            sd.title = std::to_string(*rc) + (*rc == 1 ? " robot" : " robots");
            ++rc;
          }
          for (const auto& [x, cell] : cells[s]) {
            if (cell.first.empty()) continue;
            const Summary sum = summarize(cell.first, cell.second);
            ChartPoint p;
            p.x = x;
            p.mean = *sum.mean;
            p.ci_low = sum.ci_low();
            p.ci_high = sum.ci_high();
            p.count = sum.count;
            p.undefined = sum.undefined;
            sd.points.push_back(p);
          }
          if (!sd.points.empty()) c.series.push_back(std::move(sd));
        }
        charts.push_back(std::move(c));
      }
    }
  }
  return charts;
}

// ---- gnuplot files ----

std::string chart_data_text(const Chart& chart) {
  std::ostringstream o;
  std::string title = chart.title;
  std::replace(title.begin(), title.end(), '\n', ' ');
  o << "# " << title << "\n";
  o << "# x: " << chart.x_label << "; y: " << chart.y_label << "\n";
  o << "# columns: x mean ci_low ci_high count undefined ('?': undefined, fewer than 2 runs)\n";
  for (std::size_t s = 0; s < chart.series.size(); ++s) {
    if (s > 0) o << "\n\n";
    o << "# series " << s << ": " << chart.series[s].title << "\n";
    for (const ChartPoint& p : chart.series[s].points) {
      o << shortest_number(p.x) << ' ' << shortest_number(p.mean) << ' ' << opt_text(p.ci_low) << ' ' << opt_text(p.ci_high) << ' '
        << p.count << ' ' << p.undefined << "\n";
    }
  }
  return o.str();
}

namespace {

// The bottom of a log y axis: the power of ten at or below the smallest positive mean of the
// chart; nullopt when no mean is positive (nothing could be drawn on a log axis).
std::optional<double> log_y_floor(const Chart& c) {
  std::optional<double> least;
  for (const ChartSeriesData& s : c.series) {
    for (const ChartPoint& p : s.points) {
      if (p.mean > 0.0 && (!least || p.mean < *least)) least = p.mean;
    }
  }
  if (!least) return std::nullopt;
  return std::pow(10.0, std::floor(std::log10(*least)));
}

// whether a point of the series has a mean a log axis cannot show
bool has_zero_mean(const ChartSeriesData& s) {
  return std::any_of(s.points.begin(), s.points.end(), [](const ChartPoint& p) { return !(p.mean > 0.0); });
}

// "messages delivered (count)" -> "messages delivered (count, log scale)"
std::string log_scale_label(const std::string& label) {
  if (!label.empty() && label.back() == ')') return label.substr(0, label.size() - 1) + ", log scale)";
  return label + " (log scale)";
}

}  // namespace

std::string gnuplot_script(const std::vector<Chart>& charts, const PlotOptions& options) {
  std::ostringstream o;
  o << "# generated by dta plot: one chart per 'set output'; data in the .dat files beside it\n";
  o << gnuplot::terminal(options);
  o << "set datafile missing \"?\"\n";
  o << "set grid\n";
  o << "set key outside right top box\n";
  o << "set style fill transparent solid 0.18 noborder\n";
  const std::string ext(to_string(options.format));
  for (const Chart& c : charts) {
    if (c.series.empty()) continue;
    const std::optional<double> floor = c.log_y ? log_y_floor(c) : std::nullopt;
    o << "\n# " << c.stem << "\n";
    o << "set output " << gnuplot::quoted(c.stem + "." + ext) << "\n";
    o << "set title " << gnuplot::quoted(c.title + " (mean and 95% confidence band)") << "\n";
    o << "set xlabel " << gnuplot::quoted(c.x_label) << "\n";
    o << "set ylabel " << gnuplot::quoted(floor ? log_scale_label(c.y_label) : c.y_label) << "\n";
    o << (c.log_x ? "set logscale x\n" : "unset logscale x\n");
    // the band's columns (ci_low, ci_high) and the line's (mean) as gnuplot using-expressions
    std::string band = "3:4", line = "2";
    if (c.percent_y) {
      // a percent: the axis is 0..100 and a band past either end is drawn to it
      o << "unset logscale y\nset format y \"% h\"\nset yrange [0:100]\n";
      band = "(column(3) < 0 ? 0 : column(3)):(column(4) > 100 ? 100 : column(4))";
    } else if (floor) {
      // message counts span decades: a log axis from the power of ten at or below the least
      // positive mean; a mean of 0 cannot be shown and is left out of the line (NaN), a band
      // end below the floor (the t interval often reaches below 0) is drawn at the floor
      const std::string f = shortest_number(*floor);
      o << "set logscale y\nset format y \"%g\"\nset yrange [" << f << ":*]\n";
      band = "(column(3) < " + f + " ? " + f + " : column(3)):(column(4) < " + f + " ? " + f + " : column(4))";
      line = "(column(2) > 0 ? column(2) : NaN)";
    } else {
      // every other charted metric is non-negative; bands are clipped at 0
      o << "unset logscale y\nset format y \"% h\"\nset yrange [0:*]\n";
    }
    o << "plot ";
    for (std::size_t s = 0; s < c.series.size(); ++s) {
      const std::string file = gnuplot::quoted(c.stem + ".dat");
      const std::size_t colour = s + 1;
      if (s > 0) o << ", \\\n     ";
      o << file << " index " << s << " using 1:" << band << " with filledcurves lc " << colour << " notitle, \\\n     "
        << file << " index " << s << " using 1:" << line << " with linespoints lc " << colour << " pt " << (s % 12 + 1)
        << " title " << gnuplot::quoted(c.series[s].title + (floor && has_zero_mean(c.series[s]) ? " (means of 0 not drawn)" : ""));
    }
    o << "\n";
  }
  o << "\nunset output\n";
  return o.str();
}

// ---- files and the program ----

bool is_run_csv_header(std::string_view line) { return line.starts_with("scenario,allocator,"); }

std::pair<BenchMeta, std::vector<RunRow>> read_run_csv(const std::string& text, const std::string& where) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw Error(where + ": empty file");
  const std::vector<MetricColumn> columns = run_metric_columns();
  if (line != run_columns_header(columns)) {
    if (line.starts_with("scenario,allocator,seed,")) {
      throw Error(where + ":1: written by an older dta run (columns before the result schema of "
                  "docs/model.md#result-schema); run it again");
    }
    throw Error(where + ":1: the header is not the one of `dta run` (docs/model.md#result-schema)");
  }
  // one family; a series per allocator and a scenario number per scenario, by first appearance
  std::vector<std::string> allocators, scenarios;
  auto number_of = [](std::vector<std::string>& names, const std::string& name) {
    auto it = std::find(names.begin(), names.end(), name);
    if (it != names.end()) return static_cast<std::size_t>(it - names.begin());
    names.push_back(name);
    return names.size() - 1;
  };
  std::vector<std::pair<std::size_t, RunRow>> read;  // (scenario number, row)
  std::size_t n = 1;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty()) continue;
    const std::string at = where + ":" + std::to_string(n);
    RunRow r;
    parse_run_fields(split_csv_line(line, at), 0, columns, r.run, r.values, at);
    r.variant = number_of(allocators, r.run.allocator);
    read.emplace_back(number_of(scenarios, r.run.scenario), std::move(r));
  }
  BenchMeta meta;
  meta.suite = "run";
  const std::string name = std::filesystem::path(where).filename().string();
  meta.title = "dta run: " + name;
  meta.families = {{"run", "dta run (" + name + ")"}};
  meta.variants = allocators;
  meta.allocators = allocators;
  meta.metrics = columns;
  meta.scenarios = scenarios.size();
  if (allocators.empty()) throw Error(where + ": no run");
  meta.validate();
  std::vector<RunRow> rows;
  rows.reserve(read.size());
  for (auto& [scenario, r] : read) {
    r.job = scenario * allocators.size() + r.variant;
    rows.push_back(std::move(r));
  }
  return {std::move(meta), std::move(rows)};
}

std::pair<BenchMeta, std::vector<RunRow>> read_results(const std::string& results) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::path dir(results);
  if (!fs::is_directory(dir, ec)) {
    if (fs::is_regular_file(dir, ec)) {
      std::string text = read_file_text(results);
      if (is_run_csv_header(std::string_view(text).substr(0, text.find('\n')))) return read_run_csv(text, results);
    }
    if (dir.filename() == "runs.csv") {
      dir = dir.parent_path();
      if (dir.empty()) dir = ".";
    } else {
      throw Error(results + ": not a results folder of `dta bench` (nor its runs.csv), nor a CSV of `dta run`");
    }
  }
  const std::string meta_path = (dir / "bench.json").string();
  const std::string runs_path = (dir / "runs.csv").string();
  if (!fs::exists(meta_path, ec)) throw Error(meta_path + ": missing (not a results folder of `dta bench`)");
  auto [meta, shard] = meta_from_json(read_file_text(meta_path), meta_path);
  const std::string text = read_file_text(runs_path);
  std::vector<RunRow> rows;
  std::istringstream in(text);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (n == 1) {
      if (line != csv_header(meta)) throw Error(runs_path + ":1: the header does not match bench.json");
      continue;
    }
    if (line.empty()) continue;
    rows.push_back(parse_row(meta, line, runs_path + ":" + std::to_string(n)));
  }
  if (n == 0) throw Error(runs_path + ": empty file");
  return {std::move(meta), std::move(rows)};
}

std::string find_program(const std::string& program) {
  if (program.find('/') != std::string::npos) {
    return ::access(program.c_str(), X_OK) == 0 ? program : std::string();
  }
  const char* path = std::getenv("PATH");
  std::string p = path ? path : "/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= p.size()) {
    std::size_t end = p.find(':', start);
    if (end == std::string::npos) end = p.size();
    const std::string dir = end > start ? p.substr(start, end - start) : std::string(".");
    const std::string full = dir + "/" + program;
    if (::access(full.c_str(), X_OK) == 0 && !std::filesystem::is_directory(full)) return full;
    start = end + 1;
  }
  return {};
}

PlotReport plot_results(const std::string& results, const PlotOptions& options) {
  options.validate();
  namespace fs = std::filesystem;
  const std::string gnuplot_path = gnuplot::program(options);
  const auto [meta, rows] = read_results(results);
  std::vector<ChartKind> kinds;
  if (options.methods.empty()) {
    kinds = all_chart_kinds();
  } else {
    for (const std::string& m : options.methods) {
      const ChartKind k = parse_study_method(m);
      if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
    }
  }
  const std::vector<Chart> charts = make_charts(meta, rows, kinds);

  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec || !fs::is_directory(options.out_dir)) {
    throw Error(options.out_dir + ": cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
  }
  const fs::path out(options.out_dir);
  PlotReport report;
  const std::string ext(to_string(options.format));
  for (const Chart& c : charts) {
    if (c.series.empty()) {
      ++report.skipped;
      continue;
    }
    const std::string data = (out / (c.stem + ".dat")).string();
    write_file_atomically(data, chart_data_text(c), false);
    report.data_files.push_back(data);
    report.images.push_back((out / (c.stem + "." + ext)).string());
  }
  report.script = (out / "plots.gp").string();
  write_file_atomically(report.script, gnuplot_script(charts, options), false);

  // gnuplot runs in the output folder (the script names its files relative); its messages go
  // to gnuplot.log there
  gnuplot::run(gnuplot_path, options.out_dir, "plots.gp", report.images);
  return report;
}

}  // namespace dta
