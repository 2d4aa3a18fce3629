#include "plots/figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>
#include <sstream>
#include <utility>

#include <nlohmann/json.hpp>

#include "model/config.h"
#include "model/error.h"
#include "model/format.h"
#include "model/file_io.h"
#include "model/lists.h"
#include "plots/gnuplot.h"
#include "sim/stats.h"

namespace dta {

namespace fs = std::filesystem;

namespace {


// ---- the inputs' files ----

bool starts_with(std::string_view s, std::string_view prefix) { return s.substr(0, prefix.size()) == prefix; }

constexpr std::string_view kGapHeader = "scenario,family,tasks,robots,index,central,profit,total,";
// growth.csv: this header, or it after a leading "solver," column (mkp or gap)
constexpr std::string_view kGrowthHeader = "class,capacities,n,m,seed,status,value,upper_bound,nodes,seconds";
bool is_growth_header(std::string_view line) {
  return line == kGrowthHeader || (starts_with(line, "solver,") && line.substr(7) == kGrowthHeader);
}
constexpr std::string_view kTuneHeader = "eval,phase,label,";

// the y axis of a percent (a gap): from 0, autoscaled but never past 100 (bars are drawn
// within 0..100, so the axis need not make room above)
constexpr const char* kPercentRange = "set yrange [0:*<100]\n";


std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) out.push_back(line);
  return out;
}

// the first line of a file ("" when unreadable or empty)
std::string first_line(const std::string& path) {
  try {
    const std::string text = read_file_text(path);
    return text.substr(0, text.find('\n'));
  } catch (const Error&) {
    return {};
  }
}

std::size_t column_of(const std::vector<std::string>& header, std::string_view name, const std::string& where) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw Error(where + ":1: no column '" + std::string(name) + "'");
}

double number_at(const std::vector<std::string>& f, std::size_t c, const std::string& where) {
  if (c >= f.size() || f[c].empty()) throw Error(where + ": missing value in column " + std::to_string(c + 1));
  try {
    std::size_t used = 0;
    const double v = std::stod(f[c], &used);
    if (used != f[c].size()) throw Error("");
    return v;
  } catch (...) {
    throw Error(where + ": '" + f[c] + "' in column " + std::to_string(c + 1) + " is not a number");
  }
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string fixed(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// a folder's file holding a kind, or the path itself when it is a file
std::string gap_file_of(const std::string& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return path;
  for (const char* name : {"gap.csv", "online.csv"}) {
    const fs::path p = fs::path(path) / name;
    if (fs::exists(p, ec)) return p.string();
  }
  throw Error(path + ": no gap.csv or online.csv in the folder");
}

std::string growth_file_of(const std::string& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) return path;
  return (fs::path(path) / "growth.csv").string();
}

std::string tune_folder_of(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return path;
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

// settings every figure starts from (the script resets between figures)
constexpr const char* kCommon =
    "set datafile missing \"?\"\n"
    "set grid\n"
    "set key outside right top box\n";

}  // namespace

// ---- kinds ----

const std::vector<NamedValue<PlotInput>>& plot_inputs() {
  static const std::vector<NamedValue<PlotInput>> v = {
      {PlotInput::bench, {"bench"},
       "a `dta bench` output folder (bench.json, runs.csv) or a `dta run` CSV: the study's chart set"},
      {PlotInput::gap, {"gap"},
       "gap.csv of `dta gap` or online.csv of `dta hardness online`: gap per allocator and family, and against tasks "
       "per robot"},
      {PlotInput::growth, {"growth"}, "growth.csv of `dta hardness growth`: solver time and nodes against n"},
      {PlotInput::tune, {"tune"}, "a `dta tune` output folder (result.json, evaluations.csv): the tuning trace"},
  };
  return v;
}

PlotInput parse_plot_input(std::string_view name) { return lookup_name(plot_inputs(), name, "plot input kind"); }

std::string_view to_string(PlotInput input) { return name_of(plot_inputs(), input); }

PlotInput detect_plot_input(const std::string& path) {
  std::error_code ec;
  const fs::path p(path);
  if (fs::is_directory(p, ec)) {
    if (fs::exists(p / "bench.json", ec)) return PlotInput::bench;
    if (fs::exists(p / "gap.csv", ec) || fs::exists(p / "online.csv", ec)) return PlotInput::gap;
    if (fs::exists(p / "growth.csv", ec)) return PlotInput::growth;
    if (fs::exists(p / "result.json", ec)) return PlotInput::tune;
    throw Error(path + ": not an output folder of dta bench (bench.json), gap (gap.csv), hardness online (online.csv), "
                "hardness growth (growth.csv) or tune (result.json)");
  }
  if (!fs::exists(p, ec)) throw Error(path + ": no such file or folder");
  if (p.filename() == "runs.csv") return PlotInput::bench;
  if (p.filename() == "result.json") return PlotInput::tune;
  const std::string head = first_line(path);
  if (is_run_csv_header(head)) return PlotInput::bench;
  if (starts_with(head, kGapHeader)) return PlotInput::gap;
  if (is_growth_header(head)) return PlotInput::growth;
  if (starts_with(head, kTuneHeader)) return PlotInput::tune;
  throw Error(path + ": the header '" + head.substr(0, 60) +
              "' is none of dta run's CSV (scenario,allocator,...), gap.csv (scenario,family,...), growth.csv "
              "(class,capacities,...), evaluations.csv (eval,phase,label,...); give --kind or a results folder");
}

// ---- gap ----

namespace {

// the rows of gap.csv texts: family, set and each allocator's gap in % (nullopt: not run)
struct GapCsvRow {
  std::string at;  // file:line, for errors
  std::string family;
  int tasks = 0;
  int robots = 0;
  std::vector<std::optional<double>> gaps;
};
struct GapCsv {
  std::vector<std::string> allocators;  // the gap_ALLOCATOR columns, in order
  std::vector<GapCsvRow> rows;
};

GapCsv read_gap_csv(const std::vector<std::string>& csv_texts, const std::vector<std::string>& where) {
  GapCsv out;
  for (std::size_t k = 0; k < csv_texts.size(); ++k) {
    const std::string name = k < where.size() ? where[k] : "gap input " + std::to_string(k + 1);
    const std::vector<std::string> lines = lines_of(csv_texts[k]);
    if (lines.empty() || !starts_with(lines[0], kGapHeader)) {
      throw Error(name + ":1: not a gap table (the header starts '" + std::string(kGapHeader) + "')");
    }
    const std::vector<std::string> header = split(lines[0]);
    std::vector<std::string> allocators;
    std::vector<std::size_t> gap_columns;
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (starts_with(header[c], "gap_")) {
        allocators.push_back(header[c].substr(4));
        gap_columns.push_back(c);
      }
    }
    if (allocators.empty()) throw Error(name + ":1: no gap_ALLOCATOR column");
    if (k == 0) {
      out.allocators = allocators;
    } else if (allocators != out.allocators) {
      throw Error(name + ":1: the allocator columns differ from those of " + (where.empty() ? "the first input" : where[0]));
    }
    const std::size_t family_column = column_of(header, "family", name);
    const std::size_t tasks_column = column_of(header, "tasks", name);
    const std::size_t robots_column = column_of(header, "robots", name);
    for (std::size_t i = 1; i < lines.size(); ++i) {
      if (lines[i].empty()) continue;
      const std::string at = name + ":" + std::to_string(i + 1);
      const std::vector<std::string> f = split(lines[i]);
      if (f.size() != header.size()) {
        throw Error(at + ": " + std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
      }
      GapCsvRow row;
      row.at = at;
      row.family = f[family_column];
      row.tasks = static_cast<int>(number_at(f, tasks_column, at));
      row.robots = static_cast<int>(number_at(f, robots_column, at));
      for (const std::size_t c : gap_columns) {
        if (f[c].empty()) {
          row.gaps.emplace_back();  // the allocator did not run on this scenario
        } else {
          row.gaps.emplace_back(100.0 * number_at(f, c, at));
        }
      }
      out.rows.push_back(std::move(row));
    }
  }
  if (out.rows.empty()) throw Error((where.empty() ? std::string("gap input") : where[0]) + ": no scenario rows");
  return out;
}

// the mean and t interval of one allocator's gaps over a group of rows, x given
ChartPoint gap_point(const std::vector<const GapCsvRow*>& rows, std::size_t allocator, double x) {
  std::vector<double> values;
  std::size_t undefined = 0;
  for (const GapCsvRow* r : rows) {
    if (r->gaps[allocator]) {
      values.push_back(*r->gaps[allocator]);
    } else {
      ++undefined;
    }
  }
  const Summary s = summarize(values, undefined);
  ChartPoint p;
  p.x = x;
  p.mean = s.mean.value_or(0.0);
  p.ci_low = s.ci_low();
  p.ci_high = s.ci_high();
  p.count = s.count;
  p.undefined = s.undefined;
  return p;
}

}  // namespace

GapChartData gap_chart_data(const std::vector<std::string>& csv_texts, const std::vector<std::string>& where) {
  const GapCsv csv = read_gap_csv(csv_texts, where);
  GapChartData d;
  d.allocators = csv.allocators;
  d.scenarios = csv.rows.size();
  // the rows of each family, families in order of first appearance
  std::vector<std::vector<const GapCsvRow*>> members;
  std::map<std::string, std::size_t> family_index;
  for (const GapCsvRow& r : csv.rows) {
    auto it = family_index.find(r.family);
    if (it == family_index.end()) {
      it = family_index.emplace(r.family, d.families.size()).first;
      d.families.push_back(r.family);
      members.emplace_back();
    }
    members[it->second].push_back(&r);
  }
  for (const auto& rows : members) {
    std::vector<ChartPoint> row;
    for (std::size_t a = 0; a < d.allocators.size(); ++a) row.push_back(gap_point(rows, a, 0.0));
    d.cells.push_back(std::move(row));
  }
  return d;
}

GapRatioChartData gap_ratio_chart_data(const std::vector<std::string>& csv_texts, const std::vector<std::string>& where) {
  const GapCsv csv = read_gap_csv(csv_texts, where);
  GapRatioChartData d;
  d.allocators = csv.allocators;
  d.scenarios = csv.rows.size();
  // the rows of each ratio, keyed by the reduced fraction tasks/robots so that 1/2 and 5/10
  // are one x exactly; ordered by value
  struct Fraction {
    long long num = 0, den = 1;
    bool operator<(const Fraction& o) const { return num * o.den < o.num * den; }
  };
  std::map<Fraction, std::vector<const GapCsvRow*>> members;
  for (const GapCsvRow& r : csv.rows) {
    if (r.tasks < 1 || r.robots < 1) {
      throw Error(r.at + ": " + std::to_string(r.tasks) + " tasks and " + std::to_string(r.robots) +
                  " robots; tasks per robot needs both >= 1");
    }
    const long long g = std::gcd(static_cast<long long>(r.tasks), static_cast<long long>(r.robots));
    members[Fraction{r.tasks / g, r.robots / g}].push_back(&r);
  }
  d.series.resize(d.allocators.size());
  for (const auto& [ratio, rows] : members) {
    const double x = static_cast<double>(ratio.num) / static_cast<double>(ratio.den);
    d.ratios.push_back(x);
    d.scenarios_per_ratio.push_back(rows.size());
    for (std::size_t a = 0; a < d.allocators.size(); ++a) d.series[a].push_back(gap_point(rows, a, x));
  }
  return d;
}

namespace {

// the header names of the per-allocator columns of a gap chart's data file
void write_allocator_columns(std::ostream& o, const std::vector<std::string>& allocators) {
  for (const std::string& a : allocators) o << ' ' << a << "_mean " << a << "_low " << a << "_high " << a << "_n " << a << "_undef";
}

// one chart point's columns: mean and 95% interval (the mean when it has none; '?' when the
// allocator never ran there), then the count and the undefined count
void write_point(std::ostream& o, const ChartPoint& p) {
  if (p.count == 0) {
    o << " ? ? ?";
  } else {
    o << ' ' << shortest_number(p.mean) << ' ' << shortest_number(p.ci_low.value_or(p.mean)) << ' ' << shortest_number(p.ci_high.value_or(p.mean));
  }
  o << ' ' << p.count << ' ' << p.undefined;
}

}  // namespace

Figure gap_figure(const GapChartData& data) {
  Figure f;
  f.stem = "gap_by_family";
  std::ostringstream o;
  o << "# mean optimality gap (bound - achieved) / bound in %, per family (rows) and allocator, over "
    << data.scenarios << " scenarios\n";
  o << "# columns: family, then per allocator: mean ci_low ci_high count undefined "
       "(95% t interval; the mean when fewer than 2 scenarios; '?' when it never ran)\n# family";
  write_allocator_columns(o, data.allocators);
  o << "\n";
  for (std::size_t r = 0; r < data.families.size(); ++r) {
    o << gnuplot::safe_name(data.families[r]);
    for (const ChartPoint& p : data.cells[r]) write_point(o, p);
    o << "\n";
  }
  f.data = o.str();

  std::ostringstream c;
  c << "set title " << gnuplot::quoted("Optimality gap per allocator and family\nmean over " + std::to_string(data.scenarios) +
                              " scenarios, bars: 95% confidence interval")
    << "\n";
  c << "set xlabel \"scenario family\"\n";
  c << "set ylabel \"gap = (best bound - achieved) / best bound (%)\"\n";
  c << kPercentRange;
  c << "set style data histograms\n";
  c << "set style histogram errorbars gap 2 lw 1\n";
  c << "set style fill solid 0.75 border -1\n";
  c << "set boxwidth 0.9\n";
  c << "set xtics nomirror\n";
  c << "plot ";
  for (std::size_t a = 0; a < data.allocators.size(); ++a) {
    const std::size_t col = 2 + 5 * a;
    if (a > 0) c << ", \\\n     ";
    // the interval drawn within [0, 100] % (a gap cannot leave it; the data file keeps the t interval)
    c << (a == 0 ? gnuplot::quoted(f.stem + ".dat") : std::string("\"\"")) << " using " << col << ":(column(" << col + 1
      << ") < 0 ? 0 : column(" << col + 1 << ")):(column(" << col + 2 << ") > 100 ? 100 : column(" << col + 2 << "))"
      << (a == 0 ? ":xtic(1)" : "") << " lc " << a + 1 << " title " << gnuplot::quoted(data.allocators[a]);
  }
  c << "\n";
  f.commands = c.str();
  return f;
}

Figure gap_ratio_figure(const GapRatioChartData& data) {
  Figure f;
  f.stem = "gap_vs_tasks_per_robot";
  std::ostringstream o;
  o << "# mean optimality gap (bound - achieved) / bound in %, against tasks per robot (tasks / robots of each "
       "scenario; every family of the inputs together), over "
    << data.scenarios << " scenarios\n";
  o << "# columns: tasks_per_robot scenarios, then per allocator: mean ci_low ci_high count undefined "
       "(95% t interval; the mean when fewer than 2 scenarios; '?' when it never ran)\n# tasks_per_robot scenarios";
  write_allocator_columns(o, data.allocators);
  o << "\n";
  for (std::size_t x = 0; x < data.ratios.size(); ++x) {
    o << shortest_number(data.ratios[x]) << ' ' << data.scenarios_per_ratio[x];
    for (const std::vector<ChartPoint>& series : data.series) write_point(o, series[x]);
    o << "\n";
  }
  f.data = o.str();

  std::ostringstream c;
  c << "set title " << gnuplot::quoted("Optimality gap against tasks per robot\nmean over " + std::to_string(data.scenarios) +
                              " scenarios (all families), bars: 95% confidence interval")
    << "\n";
  c << "set xlabel \"tasks per robot (tasks / robots, log scale)\"\n";
  c << "set ylabel \"gap = (best bound - achieved) / best bound (%)\"\n";
  c << "set logscale x\n";
  c << "set format x \"%g\"\n";
  c << kPercentRange;
  // a little room on both sides of the ratios (log axis), not whole decades
  if (!data.ratios.empty()) {
    c << "set xrange [" << shortest_number(data.ratios.front() / 1.5) << ":" << shortest_number(data.ratios.back() * 1.5) << "]\n";
  }
  c << "plot ";
  const double k = static_cast<double>(data.allocators.size());
  for (std::size_t a = 0; a < data.allocators.size(); ++a) {
    const std::size_t col = 3 + 5 * a;
    if (a > 0) c << ", \\\n     ";
    // each allocator's points shifted by a few percent along the log axis so that the bars of
    // one x do not hide each other; the interval drawn within [0, 100] % as in gap_by_family
    const double shift = std::pow(1.03, static_cast<double>(a) - (k - 1.0) / 2.0);
    c << (a == 0 ? gnuplot::quoted(f.stem + ".dat") : std::string("\"\"")) << " using ($1*" << shortest_number(shift) << "):" << col
      << ":(column(" << col + 1 << ") < 0 ? 0 : column(" << col + 1 << ")):(column(" << col + 2 << ") > 100 ? 100 : column("
      << col + 2 << ")) with yerrorlines lw 2 lc " << a + 1 << " pt " << (a % 12 + 1) << " title "
      << gnuplot::quoted(data.allocators[a]);
  }
  c << "\n";
  f.commands = c.str();
  return f;
}

// ---- growth ----

std::vector<GrowthSeries> growth_chart_data(const std::string& csv_text, const std::string& where) {
  const std::vector<std::string> lines = lines_of(csv_text);
  if (lines.empty() || !is_growth_header(lines[0])) {
    throw Error(where + ":1: not a growth table (the header is '[solver,]" + std::string(kGrowthHeader) + "')");
  }
  const std::vector<std::string> header = split(lines[0]);
  const bool has_solver = header.front() == "solver";
  const std::size_t cc = column_of(header, "class", where), nc = column_of(header, "n", where),
                    mc = column_of(header, "m", where), sc = column_of(header, "status", where),
                    nodes_c = column_of(header, "nodes", where), secs_c = column_of(header, "seconds", where);
  struct Cell {
    std::vector<double> seconds, nodes;
    std::size_t proven = 0;
  };
  std::vector<GrowthSeries> series;
  std::vector<std::map<double, Cell>> cells;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    if (lines[i].empty()) continue;
    const std::string at = where + ":" + std::to_string(i + 1);
    const std::vector<std::string> f = split(lines[i]);
    if (f.size() != header.size()) {
      throw Error(at + ": " + std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
    }
    const int m = static_cast<int>(number_at(f, mc, at));
    const std::string solver = has_solver ? f[0] : std::string();
    std::size_t s = 0;
    while (s < series.size() && !(series[s].solver == solver && series[s].instance_class == f[cc] && series[s].m == m)) ++s;
    if (s == series.size()) {
      series.push_back({solver, f[cc], m, {}});
      cells.emplace_back();
    }
    Cell& cell = cells[s][number_at(f, nc, at)];
    cell.seconds.push_back(number_at(f, secs_c, at));
    cell.nodes.push_back(number_at(f, nodes_c, at));
    cell.proven += f[sc] == "optimal" ? 1 : 0;
  }
  if (series.empty()) throw Error(where + ": no instance rows");
  for (std::size_t s = 0; s < series.size(); ++s) {
    for (const auto& [n, cell] : cells[s]) {
      GrowthPoint p;
      p.n = n;
      p.count = cell.seconds.size();
      p.proven = cell.proven;
      p.seconds_median = median_of(cell.seconds);
      p.seconds_min = *std::min_element(cell.seconds.begin(), cell.seconds.end());
      p.seconds_max = *std::max_element(cell.seconds.begin(), cell.seconds.end());
      p.nodes_median = median_of(cell.nodes);
      p.nodes_min = *std::min_element(cell.nodes.begin(), cell.nodes.end());
      p.nodes_max = *std::max_element(cell.nodes.begin(), cell.nodes.end());
      series[s].points.push_back(p);
    }
  }
  return series;
}

std::vector<Figure> growth_figures(const std::vector<GrowthSeries>& series) {
  std::vector<Figure> figures;
  bool several_m = false, several_solvers = false;
  for (const GrowthSeries& s : series) {
    several_m = several_m || s.m != series.front().m;
    several_solvers = several_solvers || s.solver != series.front().solver;
  }
  for (const bool seconds : {true, false}) {
    Figure f;
    f.stem = seconds ? "growth_seconds" : "growth_nodes";
    std::ostringstream o;
    o << "# exact solver (dta hardness growth): " << (seconds ? "wall time (seconds)" : "branch-and-bound nodes")
      << " against n, one block per (class, m)\n";
    o << "# columns: n median min max instances proven_optimal\n";
    for (std::size_t s = 0; s < series.size(); ++s) {
      if (s > 0) o << "\n\n";
      o << "# series " << s << ": " << (series[s].solver.empty() ? "" : series[s].solver + " ") << series[s].instance_class
        << " m=" << series[s].m << "\n";
      for (const GrowthPoint& p : series[s].points) {
        if (seconds) {
          o << shortest_number(p.n) << ' ' << shortest_number(p.seconds_median) << ' ' << shortest_number(p.seconds_min) << ' ' << shortest_number(p.seconds_max);
        } else {
          o << shortest_number(p.n) << ' ' << shortest_number(p.nodes_median) << ' ' << shortest_number(p.nodes_min) << ' ' << shortest_number(p.nodes_max);
        }
        o << ' ' << p.count << ' ' << p.proven << "\n";
      }
    }
    f.data = o.str();
    std::ostringstream c;
    const std::string solver_name = several_solvers                   ? std::string("Exact solvers")
                                    : series.front().solver == "gap" ? std::string("Exact GAP solver")
                                                                     : std::string("Exact MKP solver");
    c << "set title " << gnuplot::quoted(solver_name + ": " + (seconds ? "time" : "branch-and-bound nodes") +
                                " against the number of items\nmedian over the instances, bars: min to max")
      << "\n";
    c << "set xlabel \"n (items)\"\n";
    c << "set ylabel " << gnuplot::quoted(seconds ? "solve time (seconds, log scale)" : "nodes explored (count, log scale)") << "\n";
    c << "set logscale xy\n";
    c << "set format y \"%g\"\n";
    c << "plot ";
    for (std::size_t s = 0; s < series.size(); ++s) {
      if (s > 0) c << ", \\\n     ";
      std::string title = (several_solvers ? series[s].solver + " " : std::string()) + series[s].instance_class;
      if (several_m) title += " (m = " + std::to_string(series[s].m) + ")";
      c << gnuplot::quoted(f.stem + ".dat") << " index " << s << " using 1:2:3:4 with yerrorlines lc " << s + 1 << " pt "
        << (s % 12 + 1) << " title " << gnuplot::quoted(title);
    }
    c << "\n";
    f.commands = c.str();
    figures.push_back(std::move(f));
  }
  return figures;
}

// ---- tune ----

TuneTrace read_tune_trace(const std::string& folder) {
  const std::string result_path = (fs::path(folder) / "result.json").string();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_file_text(result_path));
  } catch (const nlohmann::json::exception& e) {
    throw Error(result_path + ": not JSON: " + e.what());
  }
  TuneTrace t;
  try {
    t.objective = j.at("objective").get<std::string>();
    t.maximize = j.at("sense").get<std::string>() != "minimise";
    t.algorithm = j.at("algorithm").get<std::string>();
    const auto& repeats = j.at("repeats");
    if (!repeats.is_array() || repeats.empty()) throw Error(result_path + ": no repeats");
    for (std::size_t r = 0; r < repeats.size(); ++r) {
      TuneTrace::Repeat rep;
      const auto& test = repeats[r].at("test");
      rep.test_default = test.at("mean_default").get<double>();
      rep.test_picked = test.at("mean_tuned").get<double>();
      rep.test_ci_low = test.at("t_ci95").at(0).get<double>();
      rep.test_ci_high = test.at("t_ci95").at(1).get<double>();
      t.repeats.push_back(std::move(rep));
    }
  } catch (const nlohmann::json::exception& e) {
    throw Error(result_path + ": not the result of `dta tune`: " + e.what());
  }
  for (std::size_t r = 0; r < t.repeats.size(); ++r) {
    const std::string log = (fs::path(folder) / (t.repeats.size() == 1 ? std::string("evaluations.csv")
                                                                        : "evaluations-r" + std::to_string(r) + ".csv"))
                                .string();
    const std::vector<std::string> lines = lines_of(read_file_text(log));
    if (lines.empty() || !starts_with(lines[0], kTuneHeader)) {
      throw Error(log + ":1: not an evaluation log (the header starts '" + std::string(kTuneHeader) + "')");
    }
    const std::vector<std::string> header = split(lines[0]);
    const std::size_t ec = column_of(header, "eval", log), pc = column_of(header, "phase", log),
                      lc = column_of(header, "label", log), oc = column_of(header, "objective", log);
    for (std::size_t i = 1; i < lines.size(); ++i) {
      if (lines[i].empty()) continue;
      const std::string at = log + ":" + std::to_string(i + 1);
      const std::vector<std::string> f = split(lines[i]);
      if (f.size() != header.size()) {
        throw Error(at + ": " + std::to_string(f.size()) + " fields, the header has " + std::to_string(header.size()));
      }
      t.repeats[r].evaluations.push_back(
          {static_cast<int>(number_at(f, ec, at)), f[pc], f[lc], number_at(f, oc, at)});
    }
    if (t.repeats[r].evaluations.empty()) throw Error(log + ": no evaluations");
  }
  return t;
}

std::vector<std::pair<int, double>> best_so_far(const TuneTrace::Repeat& repeat, bool maximize, bool random) {
  std::vector<std::pair<int, double>> out;
  for (const TraceEvaluation& e : repeat.evaluations) {
    const bool in = random ? e.phase == "random" : (e.phase == "reference" || e.phase == "search");
    if (!in) continue;
    const double best = out.empty() ? e.objective
                                     : (maximize ? std::max(out.back().second, e.objective)
                                                 : std::min(out.back().second, e.objective));
    out.emplace_back(e.index, best);
  }
  return out;
}

std::vector<Figure> tune_figures(const TuneTrace& trace) {
  std::vector<Figure> figures;
  for (std::size_t r = 0; r < trace.repeats.size(); ++r) {
    const TuneTrace::Repeat& rep = trace.repeats[r];
    Figure f;
    f.stem = trace.repeats.size() == 1 ? "tune_trace" : "tune_trace_r" + std::to_string(r);
    const std::string file = gnuplot::quoted(f.stem + ".dat");
    int last = 0;
    for (const TraceEvaluation& e : rep.evaluations) last = std::max(last, e.index);
    const int test_x = last + 2;

    // one block per non-empty series: (title, style, "x y" lines)
    struct Block {
      std::string title, style, lines;
    };
    std::vector<Block> blocks;
    const std::vector<std::pair<std::string, std::string>> phases = {
        {"reference", "references (training pool)"},
        {"search", "search (training pool)"},
        {"random", "random search, same budget (training pool)"},
        {"validation", "validation re-scoring (validation pool)"}};
    const char* phase_styles[] = {"points pt 5 ps 1.2 lc 1", "points pt 7 ps 0.6 lc 2", "points pt 6 ps 0.6 lc 3",
                                  "points pt 9 ps 1.2 lc 4"};
    for (std::size_t p = 0; p < phases.size(); ++p) {
      Block b{phases[p].second, phase_styles[p], {}};
      for (const TraceEvaluation& e : rep.evaluations) {
        if (e.phase == phases[p].first) b.lines += std::to_string(e.index) + ' ' + shortest_number(e.objective) + "\n";
      }
      if (!b.lines.empty()) blocks.push_back(std::move(b));
    }
    for (const bool random : {false, true}) {
      Block b{random ? "best so far, random search" : "best so far, references and search",
              random ? "steps lw 2 dt 2 lc 3" : "steps lw 2 lc 2", {}};
      for (const auto& [x, best] : best_so_far(rep, trace.maximize, random)) b.lines += std::to_string(x) + ' ' + shortest_number(best) + "\n";
      if (!b.lines.empty()) blocks.push_back(std::move(b));
    }
    blocks.push_back({"test pool: default, J = " + fixed("%.4f", rep.test_default), "points pt 4 ps 2 lw 2 lc 7",
                      std::to_string(test_x) + ' ' + shortest_number(rep.test_default) + "\n"});
    blocks.push_back({"test pool: picked, J = " + fixed("%.4f", rep.test_picked) + " (picked - default " +
                          fixed("%+.4f", rep.test_picked - rep.test_default) + ", 95% CI [" + fixed("%.4f", rep.test_ci_low) +
                          ", " + fixed("%.4f", rep.test_ci_high) + "])",
                      "points pt 3 ps 2.5 lw 2 lc 6", std::to_string(test_x) + ' ' + shortest_number(rep.test_picked) + "\n"});

    std::ostringstream o;
    o << "# dta tune trace: objective " << trace.objective << " (" << (trace.maximize ? "maximised" : "minimised")
      << "), " << trace.algorithm << (trace.repeats.size() > 1 ? ", repeat " + std::to_string(r) : std::string()) << "\n";
    o << "# columns: evaluation objective; one block per series; the test pool's means at x = " << test_x << "\n";
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      if (b > 0) o << "\n\n";
      o << "# series " << b << ": " << blocks[b].title << "\n" << blocks[b].lines;
    }
    f.data = o.str();

    std::ostringstream c;
    c << "set title " << gnuplot::quoted("Tuning trace: " + trace.objective + " (" + (trace.maximize ? "maximised" : "minimised") +
                                "), " + trace.algorithm +
                                (trace.repeats.size() > 1 ? ", repeat " + std::to_string(r) : std::string()) +
                                "\neach evaluation's mean J over its pool, best so far, and the test-pool result")
      << "\n";
    c << "set xlabel \"evaluation (log order)\"\n";
    // J = % tasks complete (the objective alone, weight 1; docs/model.md#metrics): a percent,
    // so the axis never goes past 100. J = communications (message counts): a log axis; a J
    // of 0 or less cannot be shown there and is left out (a linear axis when no J is positive)
    bool log_y = false;
    if (trace.objective == "communications") {
      log_y = rep.test_default > 0.0 || rep.test_picked > 0.0;
      for (const TraceEvaluation& e : rep.evaluations) log_y = log_y || e.objective > 0.0;
    }
    c << "set ylabel "
      << gnuplot::quoted("objective J = " + trace.objective + " (mean over the pool's scenarios" + (log_y ? ", log scale)" : ")"))
      << "\n";
    c << "set key below box\n";
    c << "set xrange [-1:" << test_x + 2 << "]\n";
    if (trace.objective == "pct_complete") c << "set yrange [*:*<100]\n";
    if (log_y) c << "set logscale y\nset format y \"%g\"\n";
    const std::string y = log_y ? "(column(2) > 0 ? column(2) : NaN)" : "2";
    c << "set arrow from " << last + 1 << ", graph 0 to " << last + 1 << ", graph 1 nohead dt 3 lc rgb \"#888888\"\n";
    c << "set label \"test\" at " << test_x << ", graph 0.96 center\n";
    c << "plot ";
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      if (b > 0) c << ", \\\n     ";
      c << file << " index " << b << " using 1:" << y << " with " << blocks[b].style << " title " << gnuplot::quoted(blocks[b].title);
    }
    c << "\n";
    f.commands = c.str();
    figures.push_back(std::move(f));
  }
  return figures;
}

// ---- drawing ----

PlotReport draw_figures(const std::vector<Figure>& figures, const PlotOptions& options) {
  options.validate();
  const std::string program = gnuplot::program(options);
  std::error_code ec;
  fs::create_directories(options.out_dir, ec);
  if (ec || !fs::is_directory(options.out_dir)) {
    throw Error(options.out_dir + ": cannot create the folder" + (ec ? ": " + ec.message() : std::string()));
  }
  const fs::path out(options.out_dir);
  const std::string ext(to_string(options.format));
  PlotReport report;
  std::ostringstream script;
  script << "# generated by dta plot: one chart per 'set output'; data in the .dat files beside it\n"
         << gnuplot::terminal(options);
  for (const Figure& f : figures) {
    const std::string data = (out / (f.stem + ".dat")).string();
    write_file_atomically(data, f.data, false);
    report.data_files.push_back(data);
    report.images.push_back((out / (f.stem + "." + ext)).string());
    script << "\n# " << f.stem << "\nreset\n" << kCommon << "set output " << gnuplot::quoted(f.stem + "." + ext) << "\n" << f.commands;
  }
  script << "\nunset output\n";
  report.script = (out / "figures.gp").string();
  write_file_atomically(report.script, script.str(), false);
  gnuplot::run(program, options.out_dir, "figures.gp", report.images);
  return report;
}

PlotReport plot_input(const std::vector<std::string>& inputs, PlotInput kind, const PlotOptions& options) {
  if (inputs.empty()) throw Error("plot: no input");
  if (kind != PlotInput::gap && inputs.size() > 1) {
    throw Error("plot: " + std::string(to_string(kind)) + " charts take one input, not " + std::to_string(inputs.size()));
  }
  switch (kind) {
    case PlotInput::bench:
      return plot_results(inputs[0], options);
    case PlotInput::gap: {
      std::vector<std::string> texts, names;
      for (const std::string& in : inputs) {
        names.push_back(gap_file_of(in));
        texts.push_back(read_file_text(names.back()));
      }
      options.validate();
      return draw_figures({gap_figure(gap_chart_data(texts, names)), gap_ratio_figure(gap_ratio_chart_data(texts, names))},
                          options);
    }
    case PlotInput::growth: {
      const std::string file = growth_file_of(inputs[0]);
      options.validate();
      return draw_figures(growth_figures(growth_chart_data(read_file_text(file), file)), options);
    }
    case PlotInput::tune:
      options.validate();
      return draw_figures(tune_figures(read_tune_trace(tune_folder_of(inputs[0]))), options);
  }
  throw Error("plot: unknown input kind");
}

void run_plot_command(const PlotCommand& a, std::ostream& out, std::ostream& err) {
  const PlotInput kind = a.kind == "auto" ? detect_plot_input(a.inputs.front()) : parse_plot_input(a.kind);
  PlotOptions o;
  if (!a.out.empty()) {
    o.out_dir = a.out;
  } else {
    std::error_code ec;
    const std::filesystem::path input(a.inputs.front());
    const std::filesystem::path parent = input.parent_path();
    o.out_dir = std::filesystem::is_directory(input, ec) ? (input / "plots").string()
                                                          : ((parent.empty() ? "." : parent) / "plots").string();
  }
  o.format = parse_plot_format(a.format);
  o.width = a.width;
  o.height = a.height;
  o.methods = a.methods;
  if (!a.config.empty()) {
    const StudyConfig cfg = read_config_file(a.config);
    std::vector<std::string> ignored;
    for (const std::string& m : chart_methods_of(cfg.plot_methods, &ignored)) o.methods.push_back(m);
    if (!ignored.empty()) {
      err << "dta plot: " << a.config << ": PlotMethodNames that are not charts are ignored: " << join_names(ignored) << "\n";
    }
  }
  if (kind != PlotInput::bench && !o.methods.empty()) {
    throw Error("plot: --method and --config select charts of `dta bench` results, not of " + std::string(to_string(kind)) +
                " input");
  }
  const PlotReport r = plot_input(a.inputs, kind, o);
  out << "plot: " << r.images.size() << " " << to_string(kind) << " chart" << (r.images.size() == 1 ? "" : "s");
  if (r.skipped) out << " (" << r.skipped << " without data left out)";
  out << " in " << o.out_dir << " (script " << r.script << ")\n";
}

}  // namespace dta
