#include "benchmarks/reproduction.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <nlohmann/json.hpp>
#include <map>
#include <optional>
#include <vector>

#include "benchmarks/harness.h"
#include "benchmarks/result_schema.h"
#include "benchmarks/suites.h"
#include "model/error.h"
#include "model/file_io.h"
#include "model/format.h"
#include "sim/stats.h"

namespace dta {

namespace {

using json = nlohmann::json;

// one aggregate: a metric's mean over runs and its 95% interval (none with fewer than two runs)
struct Cell {
  double mean = 0.0;
  std::optional<double> low, high;
  long count = 0;
};

// the aggregates.json of one suite, looked up by family ("" = every family pooled), variant
// and metric
class SuiteAggregates {
 public:
  SuiteAggregates(std::string suite, const std::string& text) : suite_(std::move(suite)) {
    try {
      doc_ = json::parse(text);
      if (!doc_.is_object() || !doc_.contains("families") || !doc_.contains("overall")) {
        throw Error("no families or overall aggregates");
      }
    } catch (const json::exception& e) {
      throw Error(where() + ": " + e.what());
    } catch (const Error& e) {
      throw Error(where() + ": " + e.what());
    }
  }

  Cell cell(const std::string& family, const std::string& variant, const std::string& metric) const {
    const json& list = family.empty() ? doc_.at("overall") : doc_.at("families");
    for (const json& entry : list) {
      if (entry.value("variant", "") != variant) continue;
      if (!family.empty() && entry.value("family", "") != family) continue;
      const json* m = entry.contains("metrics") ? &entry.at("metrics") : nullptr;
      if (m == nullptr || !m->contains(metric)) break;
      const json& c = m->at(metric);
      if (!c.contains("mean") || !c.at("mean").is_number()) {
        throw Error(where() + ": " + describe(family, variant) + ": " + metric + " has no mean (no run defines it)");
      }
      Cell out;
      out.mean = c.at("mean").get<double>();
      if (c.contains("ci95_low") && c.at("ci95_low").is_number()) out.low = c.at("ci95_low").get<double>();
      if (c.contains("ci95_high") && c.at("ci95_high").is_number()) out.high = c.at("ci95_high").get<double>();
      out.count = c.value("count", 0L);
      return out;
    }
    throw Error(where() + ": no " + metric + " of " + describe(family, variant));
  }
  double mean(const std::string& family, const std::string& variant, const std::string& metric) const {
    return cell(family, variant, metric).mean;
  }

 private:
  std::string where() const { return suite_ + "/aggregates.json"; }
  static std::string describe(const std::string& family, const std::string& variant) {
    return "variant '" + variant + "'" + (family.empty() ? " (all families)" : " in family '" + family + "'");
  }
  std::string suite_;
  json doc_;
};

struct MetricFormat {
  const char* name;
  const char* label;
  int decimals;
};
const MetricFormat kMetrics[] = {
    {"reactivity", "reactivity (cycles)", 1},
    {"pct_complete", "% tasks complete", 2},
    {"distance_per_task", "distance per completed task", 2},
    {"messages", "communications", 0},
    {"fairness", "fairness", 3},
};
const MetricFormat& metric_format(const std::string& name) {
  for (const MetricFormat& m : kMetrics) {
    if (name == m.name) return m;
  }
  throw Error("unknown metric '" + name + "'");
}

// a table of the study beside ours
struct StudyTable {
  std::string id, title, suite, family;
  std::vector<std::string> metrics;
  std::vector<std::pair<std::string, std::vector<double>>> rows;  // variant, one value per metric
};

std::vector<StudyTable> read_study(const std::string& text, const std::string& where, std::string& source) {
  std::vector<StudyTable> out;
  try {
    const json doc = json::parse(text);
    source = doc.at("source").get<std::string>();
    for (const json& t : doc.at("tables")) {
      StudyTable s;
      s.id = t.at("id").get<std::string>();
      s.title = t.at("title").get<std::string>();
      s.suite = t.at("suite").get<std::string>();
      s.family = t.at("family").get<std::string>();
      s.metrics = t.at("metrics").get<std::vector<std::string>>();
      for (const std::string& m : s.metrics) metric_format(m);
      for (const json& r : t.at("rows")) {
        std::vector<double> values = r.at("values").get<std::vector<double>>();
        if (values.size() != s.metrics.size()) {
          throw Error("table " + s.id + ": " + std::to_string(values.size()) + " values for " +
                      std::to_string(s.metrics.size()) + " metrics");
        }
        s.rows.emplace_back(r.at("variant").get<std::string>(), std::move(values));
      }
      out.push_back(std::move(s));
    }
  } catch (const json::exception& e) {
    throw Error(where + ": " + e.what());
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  }
  return out;
}

std::string table_markdown(const StudyTable& t, const SuiteAggregates& ours) {
  std::string md = "## Table " + t.id + ": " + t.title + "\n\n";
  md += "Ours: `dta bench " + t.suite + "`, " + (t.family.empty() ? "every family pooled" : "family " + t.family) + ".\n\n";
  md += "| allocator | metric | study | ours | our 95% CI | ours - study | study in our CI |\n";
  md += "|---|---|---:|---:|---|---:|---|\n";
  for (const auto& [variant, values] : t.rows) {
    for (std::size_t m = 0; m < t.metrics.size(); ++m) {
      const MetricFormat& f = metric_format(t.metrics[m]);
      const Cell c = ours.cell(t.family, variant, f.name);
      const int d = f.decimals;
      const std::string ci = c.low && c.high ? number_fixed(*c.low, d) + " .. " + number_fixed(*c.high, d) : "(one run)";
      const bool inside = c.low && c.high && *c.low <= values[m] && values[m] <= *c.high;
      md += "| " + variant + " | " + f.label + " | " + number_fixed(values[m], d) + " | " + number_fixed(c.mean, d) + " | " + ci +
            " | " + number_fixed(c.mean - values[m], d) + " | " + (inside ? "yes" : "no") + " |\n";
    }
  }
  return md + "\n";
}

// a finding checked in each of some families
struct Finding {
  std::string text;                                   // the study's claim
  std::vector<std::string> families;                  // where it is checked ("" = once, pooled)
  std::function<bool(const std::string&, std::string&)> holds;  // in one family; writes the evidence
};

std::string verdict_line(const Finding& f) {
  std::vector<std::string> yes, evidence;
  for (const std::string& fam : f.families) {
    std::string e;
    if (f.holds(fam, e)) yes.push_back(fam.empty() ? "pooled" : fam);
    evidence.push_back((fam.empty() ? "" : fam + ": ") + e);
  }
  std::string verdict;
  if (yes.size() == f.families.size()) {
    verdict = "reproduced";
  } else if (yes.empty()) {
    verdict = "not reproduced";
  } else {
    verdict = "partly (" + std::to_string(yes.size()) + " of " + std::to_string(f.families.size()) + ": ";
    for (std::size_t i = 0; i < yes.size(); ++i) verdict += (i ? ", " : "") + yes[i];
    verdict += ")";
  }
  std::string ev;
  for (std::size_t i = 0; i < evidence.size(); ++i) ev += (i ? "; " : "") + evidence[i];
  return "| " + f.text + " | " + verdict + " | " + ev + " |\n";
}

const std::vector<std::string> kFourFamilies = {"homogeneous", "random", "central", "multi"};

// the findings of the comparison suite's tables (5.4-5.7); `cmp` must outlive them
std::vector<Finding> comparison_findings(const SuiteAggregates& cmp) {
  const std::vector<std::string>& four = kFourFamilies;
  std::vector<Finding> fs;

  auto ordered = [&](const std::string& metric, int d) {
    return [&cmp, metric, d](const std::string& fam, std::string& e) {
      const double uf = cmp.mean(fam, "UF", metric), rs = cmp.mean(fam, "RS", metric), cnp = cmp.mean(fam, "CNP", metric);
      e = "UF " + number_fixed(uf, d) + ", RS " + number_fixed(rs, d) + ", CNP " + number_fixed(cnp, d);
      return uf > rs && rs > cnp;
    };
  };
  fs.push_back({"% tasks complete: UF > RS > CNP in every family", four, ordered("pct_complete", 1)});
  fs.push_back({"UF completes the most tasks in the homogeneous family and the fewest in the central one",
                {""},
                [&](const std::string&, std::string& e) {
                  std::vector<double> pct;
                  const std::vector<std::string>& fams = kFourFamilies;
                  for (const std::string& f : fams) pct.push_back(cmp.mean(f, "UF", "pct_complete"));
                  for (std::size_t i = 0; i < fams.size(); ++i) e += (i ? ", " : "UF: ") + fams[i] + " " + number_fixed(pct[i], 1);
                  return *std::max_element(pct.begin(), pct.end()) == pct[0] &&
                         *std::min_element(pct.begin(), pct.end()) == pct[2];
                }});
  fs.push_back({"UF travels the least per completed task, at most 0.7 of RS's and CNP's (about half)", four,
                [&](const std::string& fam, std::string& e) {
                  const double uf = cmp.mean(fam, "UF", "distance_per_task"), rs = cmp.mean(fam, "RS", "distance_per_task"),
                               cnp = cmp.mean(fam, "CNP", "distance_per_task");
                  e = "UF/RS " + number_fixed(uf / rs, 2) + ", UF/CNP " + number_fixed(uf / cnp, 2);
                  return uf <= 0.7 * rs && uf <= 0.7 * cnp;
                }});
  fs.push_back({"CNP has the best (lowest) reactivity", four, [&](const std::string& fam, std::string& e) {
                  const double uf = cmp.mean(fam, "UF", "reactivity"), rs = cmp.mean(fam, "RS", "reactivity"),
                               cnp = cmp.mean(fam, "CNP", "reactivity");
                  e = "UF " + number_fixed(uf, 1) + ", RS " + number_fixed(rs, 1) + ", CNP " + number_fixed(cnp, 1);
                  return cnp < uf && cnp < rs;
                }});
  fs.push_back({"CNP sends 50-90 times UF's messages", four, [&](const std::string& fam, std::string& e) {
                  const double r = cmp.mean(fam, "CNP", "messages") / cmp.mean(fam, "UF", "messages");
                  e = number_fixed(r, 0) + "x";
                  return r >= 50.0 && r <= 90.0;
                }});
  fs.push_back({"fairness: UF > RS > CNP", four, ordered("fairness", 3)});
  return fs;
}

// the findings of the knapsack, weights and proximity tables (5.1-5.3)
std::vector<Finding> side_findings(const SuiteAggregates& ks, const SuiteAggregates& w, const SuiteAggregates& prox) {
  std::vector<Finding> fs;
  fs.push_back({"the knapsack robot completes fewer tasks than UF and travels more per task, with better reactivity",
                {"homogeneous"},
                [&](const std::string& fam, std::string& e) {
                  const double kp = ks.mean(fam, "KS", "pct_complete"), up = ks.mean(fam, "UF", "pct_complete");
                  const double kd = ks.mean(fam, "KS", "distance_per_task"), ud = ks.mean(fam, "UF", "distance_per_task");
                  const double kr = ks.mean(fam, "KS", "reactivity"), ur = ks.mean(fam, "UF", "reactivity");
                  e = "%TC KS " + number_fixed(kp, 1) + " / UF " + number_fixed(up, 1) + ", DT/TC " + number_fixed(kd, 1) + " / " + number_fixed(ud, 1) +
                      ", reactivity " + number_fixed(kr, 1) + " / " + number_fixed(ur, 1);
                  return kp < up && kd > ud && kr < ur;
                }});
  fs.push_back({"proximity-heavy weights complete the most tasks with the least distance per task",
                {""},
                [&](const std::string&, std::string& e) {
                  const std::vector<std::string> sets = {"UF w=0.25/0.25/0.25/0.25", "UF proximity 0.50", "UF priority 0.50",
                                                         "UF suitability 0.50", "UF rarity 0.50"};
                  bool best = true;
                  const double p = w.mean("", "UF proximity 0.50", "pct_complete");
                  const double d = w.mean("", "UF proximity 0.50", "distance_per_task");
                  for (const std::string& x : sets) {
                    best = best && w.mean("", x, "pct_complete") <= p && w.mean("", x, "distance_per_task") >= d;
                  }
                  e = "proximity 0.50: %TC " + number_fixed(p, 2) + ", DT/TC " + number_fixed(d, 1) + "; all 0.25: %TC " +
                      number_fixed(w.mean("", sets[0], "pct_complete"), 2);
                  return best;
                }});
  fs.push_back({"the sigmoid's m and s make no difference (%TC within 0.5 points over the nine settings)",
                {"homogeneous", "random"},
                [&](const std::string& fam, std::string& e) {
                  double lo = 1e300, hi = -1e300;
                  for (const char* m : {"125", "166.67", "250"}) {
                    for (const char* sd : {"50", "100", "150"}) {
                      const double x = prox.mean(fam, std::string("UF sigmoid m=") + m + " s=" + sd, "pct_complete");
                      lo = std::min(lo, x);
                      hi = std::max(hi, x);
                    }
                  }
                  e = "%TC " + number_fixed(lo, 2) + " .. " + number_fixed(hi, 2);
                  return hi - lo <= 0.5;
                }});

  return fs;
}

std::string findings_markdown(const std::map<std::string, SuiteAggregates>& s) {
  std::vector<Finding> fs = comparison_findings(s.at("comparison"));
  for (Finding& f : side_findings(s.at("knapsack"), s.at("weights"), s.at("proximity"))) fs.push_back(std::move(f));
  std::string md = "## Findings\n\n";
  md += "Each of the study's findings, checked on our means family by family.\n\n";
  md += "| the study's finding | ours | evidence (our means) |\n|---|---|---|\n";
  for (const Finding& f : fs) md += verdict_line(f);
  return md + "\n";
}

// in how many of its families a finding holds: "4 of 4"
std::string holds_count(const Finding& f) {
  std::size_t yes = 0;
  for (const std::string& fam : f.families) {
    std::string evidence;
    if (f.holds(fam, evidence)) ++yes;
  }
  return std::to_string(yes) + " of " + std::to_string(f.families.size());
}

// `aggs`: the aggregates of `runs`, in their order
std::string sensitivity_markdown(const SuiteAggregates& base, const std::vector<SensitivityRun>& runs,
                                 const std::vector<SuiteAggregates>& aggs) {
  std::string md = "## Sensitivity\n\n";
  md += "The comparison suite again under one changed option each (every other option at its default); for each "
        "finding of Tables 5.4-5.7, the families in which it holds, then the pooled means it rests on.\n\n";
  md += "| setting | what changes |\n|---|---|\n| default | the options of docs/model.md |\n";
  for (const SensitivityRun& r : runs) md += "| " + r.name + " | " + r.what + " |\n";
  md += "\n| the study's finding | default";
  for (const SensitivityRun& r : runs) md += " | " + r.name;
  md += " |\n|---|---";
  for (std::size_t i = 0; i < runs.size(); ++i) md += "|---";
  md += "|\n";
  const std::vector<Finding> fb = comparison_findings(base);
  std::vector<std::vector<Finding>> fr;
  for (const SuiteAggregates& a : aggs) fr.push_back(comparison_findings(a));
  for (std::size_t i = 0; i < fb.size(); ++i) {
    md += "| " + fb[i].text + " | " + holds_count(fb[i]);
    for (const std::vector<Finding>& f : fr) md += " | " + holds_count(f[i]);
    md += " |\n";
  }
  // the pooled means behind them
  struct Quantity {
    const char* label;
    std::function<double(const SuiteAggregates&)> of;
    int decimals;
  };
  const std::vector<Quantity> qs = {
      {"UF % tasks complete", [](const SuiteAggregates& a) { return a.mean("", "UF", "pct_complete"); }, 1},
      {"RS % tasks complete", [](const SuiteAggregates& a) { return a.mean("", "RS", "pct_complete"); }, 1},
      {"CNP % tasks complete", [](const SuiteAggregates& a) { return a.mean("", "CNP", "pct_complete"); }, 1},
      {"UF reactivity", [](const SuiteAggregates& a) { return a.mean("", "UF", "reactivity"); }, 1},
      {"CNP reactivity", [](const SuiteAggregates& a) { return a.mean("", "CNP", "reactivity"); }, 1},
      {"CNP / UF messages",
       [](const SuiteAggregates& a) { return a.mean("", "CNP", "messages") / a.mean("", "UF", "messages"); }, 0},
  };
  md += "\n| pooled mean | default";
  for (const SensitivityRun& r : runs) md += " | " + r.name;
  md += " |\n|---|---:";
  for (std::size_t i = 0; i < runs.size(); ++i) md += "|---:";
  md += "|\n";
  for (const Quantity& q : qs) {
    md += std::string("| ") + q.label + " | " + number_fixed(q.of(base), q.decimals);
    for (const SuiteAggregates& a : aggs) md += " | " + number_fixed(q.of(a), q.decimals);
    md += " |\n";
  }
  return md + "\n";
}

// Paired differences UF - RS and UF - CNP over the comparison suite's runs.csv: the same
// scenario run by both allocators, the difference of a metric where both define it, its mean and
// 95% Student t interval per family (docs/model.md#metrics). The study gives means only, so the
// pairs say whether our orderings are certain, not whether they match its.
std::string paired_markdown(const std::string& runs_csv) {
  const std::string where = "comparison/runs.csv";
  std::vector<std::string> lines;
  for (std::size_t at = 0; at < runs_csv.size();) {
    const std::size_t end = std::min(runs_csv.find('\n', at), runs_csv.size());
    if (end > at) lines.push_back(runs_csv.substr(at, end - at));
    at = end + 1;
  }
  if (lines.empty()) throw Error(where + ": empty");
  const std::vector<std::string> header = split_csv_line(lines[0], where + ":1");
  auto column = [&](const std::string& name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw Error(where + ":1: no column '" + name + "'");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t c_family = column("family"), c_tasks = column("tasks"), c_robots = column("robots"),
                    c_index = column("index"), c_variant = column("variant");
  struct PairedMetric {
    const char* name;
    const char* label;
    int decimals;
  };
  const PairedMetric metrics[] = {{"pct_complete", "% tasks complete", 2},
                                  {"distance_per_task", "distance per completed task", 1},
                                  {"reactivity", "reactivity (cycles)", 1},
                                  {"fairness", "fairness", 3}};
  std::vector<std::size_t> c_metric;
  for (const PairedMetric& m : metrics) c_metric.push_back(column(m.name));
  // family -> (tasks, robots, index) -> variant -> values (nullopt: undefined)
  using Values = std::vector<std::optional<double>>;
  std::map<std::string, std::map<std::string, std::map<std::string, Values>>> by_scenario;
  std::vector<std::string> families;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::string at = where + ":" + std::to_string(i + 1);
    const std::vector<std::string> f = split_csv_line(lines[i], at);
    if (f.size() != header.size()) throw Error(at + ": " + std::to_string(f.size()) + " fields, the header has " +
                                               std::to_string(header.size()));
    if (std::find(families.begin(), families.end(), f[c_family]) == families.end()) families.push_back(f[c_family]);
    Values v;
    for (std::size_t c : c_metric) {
      if (f[c].empty()) {
        v.push_back(std::nullopt);
        continue;
      }
      double x = 0.0;
      if (!parse_number(f[c], x)) throw Error(at + ": column " + header[c] + ": not a number: '" + f[c] + "'");
      v.push_back(x);
    }
    by_scenario[f[c_family]][f[c_tasks] + "," + f[c_robots] + "," + f[c_index]][f[c_variant]] = std::move(v);
  }
  std::string md = "## Paired differences\n\n";
  md += "The comparison suite runs every scenario with each allocator, so the allocators can be compared scenario by "
        "scenario: each cell is the mean of UF's value minus the other's over the scenarios where both define the "
        "metric, with its 95% Student t interval and the number of pairs. An interval that excludes 0 makes the "
        "sign of the difference certain at that level.\n\n";
  md += "| difference | metric";
  for (const std::string& fam : families) md += " | " + fam;
  md += " |\n|---|---";
  for (std::size_t i = 0; i < families.size(); ++i) md += "|---";
  md += "|\n";
  for (const char* other : {"RS", "CNP"}) {
    for (std::size_t m = 0; m < std::size(metrics); ++m) {
      md += std::string("| UF - ") + other + " | " + metrics[m].label;
      for (const std::string& fam : families) {
        std::vector<double> diffs;
        for (const auto& [scenario, variants] : by_scenario[fam]) {
          const auto uf = variants.find("UF"), x = variants.find(other);
          if (uf == variants.end() || x == variants.end() || !uf->second[m] || !x->second[m]) continue;
          diffs.push_back(*uf->second[m] - *x->second[m]);
        }
        const Summary sm = summarize(diffs);
        const int d = metrics[m].decimals;
        if (!sm.mean) {
          md += " | (no pair)";
        } else if (!sm.ci_half) {
          md += " | " + number_fixed(*sm.mean, d) + " (one pair)";
        } else {
          md += " | " + number_fixed(*sm.mean, d) + " (" + number_fixed(*sm.ci_low(), d) + " .. " + number_fixed(*sm.ci_high(), d) + "; " +
                std::to_string(sm.count) + ")";
        }
      }
      md += " |\n";
    }
  }
  return md + "\n";
}

// For each allocator and metric of Tables 5.4-5.7: the study's value (the mean of its four
// family tables), our pooled default, and the setting of the sensitivity study whose pooled mean
// comes closest. A study value outside even that setting's 95% interval is a difference these
// options do not explain.
std::string unexplained_markdown(const std::vector<StudyTable>& tables, const SuiteAggregates& base,
                                 const std::vector<SensitivityRun>& runs, const std::vector<SuiteAggregates>& aggs) {
  std::string md = "## What the options leave unexplained\n\n";
  md += "For each allocator and metric of Tables 5.4-5.7 (communications aside: they are counted differently): the "
        "study's value as the mean of its four family tables, our pooled mean under the default options, and the "
        "setting of the sensitivity study that comes closest to the study, with its 95% interval. Where the study's "
        "value lies outside even that interval, none of the options tried explains the difference.\n\n";
  md += "| allocator | metric | study | default | closest setting | its mean | its 95% CI | explained |\n";
  md += "|---|---|---:|---:|---|---:|---|---|\n";
  int unexplained = 0, rows = 0;
  for (const char* variant : {"UF", "RS", "CNP"}) {
    for (const char* metric : {"reactivity", "pct_complete", "distance_per_task", "fairness"}) {
      double sum = 0.0;
      int n = 0;
      for (const StudyTable& t : tables) {
        if (t.suite != "comparison") continue;
        const auto mi = std::find(t.metrics.begin(), t.metrics.end(), metric);
        if (mi == t.metrics.end()) continue;
        for (const auto& [v, values] : t.rows) {
          if (v != variant) continue;
          sum += values[static_cast<std::size_t>(mi - t.metrics.begin())];
          ++n;
        }
      }
      if (n == 0) continue;
      const double study = sum / n;
      const MetricFormat& f = metric_format(metric);
      const Cell def = base.cell("", variant, metric);
      std::string best_name = "default";
      Cell best = def;
      for (std::size_t i = 0; i < aggs.size(); ++i) {
        const Cell c = aggs[i].cell("", variant, metric);
        if (std::abs(c.mean - study) < std::abs(best.mean - study)) {
          best = c;
          best_name = runs[i].name;
        }
      }
      const bool inside = best.low && best.high && *best.low <= study && study <= *best.high;
      ++rows;
      if (!inside) ++unexplained;
      const int d = f.decimals;
      md += std::string("| ") + variant + " | " + f.label + " | " + number_fixed(study, d) + " | " + number_fixed(def.mean, d) +
            " | " + best_name + " | " + number_fixed(best.mean, d) + " | " +
            (best.low && best.high ? number_fixed(*best.low, d) + " .. " + number_fixed(*best.high, d) : "(one run)") + " | " +
            (inside ? "yes" : "no") + " |\n";
    }
  }
  md += "\n" + std::to_string(unexplained) + " of " + std::to_string(rows) +
        " differences stay unexplained by the options tried.\n\n";
  return md;
}

// the options the sensitivity study changes, one at a time
struct SensitivityOption {
  const char* name;
  const char* what;
  void (*apply)(SuiteRunOptions&);
};
const SensitivityOption kSensitivity[] = {
    {"horizon 5000", "the horizon: 5,000 cycles instead of 10,000", [](SuiteRunOptions& o) { o.sim.max_cycles = 5000; }},
    {"horizon 20000", "the horizon: 20,000 cycles", [](SuiteRunOptions& o) { o.sim.max_cycles = 20000; }},
    {"auction 1", "CNP's auctions stay open 1 cycle instead of 10",
     [](SuiteRunOptions& o) { o.sim.cnp_auction_period = 1; }},
    {"auction 50", "CNP's auctions stay open 50 cycles", [](SuiteRunOptions& o) { o.sim.cnp_auction_period = 50; }},
    {"re-auction 200", "CNP's contractor re-auctions a task not completed 200 cycles after its award (off in the study)",
     [](SuiteRunOptions& o) { o.sim.cnp_completion_timeout = 200; }},
    {"no re-opening", "CNP gives a task up when nobody takes it at its first close (it opens again until the horizon "
                      "by default)",
     [](SuiteRunOptions& o) { o.sim.cnp_reopen_limit = 0; }},
    {"re-open 3", "CNP opens an auction nobody took at most 3 more times",
     [](SuiteRunOptions& o) { o.sim.cnp_reopen_limit = 3; }},
    {"bids ignore energy", "CNP's robots bid on tasks beyond their remaining energy (and stop on the way)",
     [](SuiteRunOptions& o) { o.sim.cnp_energy_check = false; }},
    {"appear 1000", "generated tasks appear in [0, 1000) cycles instead of [0, 2500)",
     [](SuiteRunOptions& o) { o.appear_window = 1000; }},
    {"appear 5000", "generated tasks appear in [0, 5000) cycles", [](SuiteRunOptions& o) { o.appear_window = 5000; }},
    {"reactivity from cycle", "reactivity counts from the cycle a task's command ran in, not its time",
     [](SuiteRunOptions& o) { o.sim.reactivity_from = ReactivityOrigin::AppearCycle; }},
};

}  // namespace

std::string reproduction_report(const std::string& study_json, const std::string& study_name,
                                const std::map<std::string, std::string>& aggregates, const std::string& command,
                                const std::vector<SensitivityRun>& sensitivity, const std::string& comparison_runs_csv) {
  std::string source;
  const std::vector<StudyTable> tables = read_study(study_json, study_name, source);
  std::map<std::string, SuiteAggregates> suites;
  for (const char* name : kReproductionSuites) {
    const auto it = aggregates.find(name);
    if (it == aggregates.end()) throw Error("reproduction: no aggregates of the suite '" + std::string(name) + "'");
    suites.emplace(name, SuiteAggregates(name, it->second));
  }
  std::string md = "# Reproduction of the source study\n\n";
  md += "Reproduce with `" + command + "`. The study's numbers: " + source +
        ". Ours: the mean over our runs with its 95% Student t interval (docs/model.md#metrics); "
        "`ours - study` is the difference of the means. Our communications count deliveries, one per "
        "recipient (docs/model.md#messages), which is not the study's count, so that row compares "
        "orders of magnitude only.\n\n";
  md += findings_markdown(suites);
  if (!comparison_runs_csv.empty()) md += paired_markdown(comparison_runs_csv);
  if (!sensitivity.empty()) {
    std::vector<SuiteAggregates> aggs;
    for (const SensitivityRun& r : sensitivity) aggs.emplace_back("sensitivity/" + r.name, r.aggregates_json);
    md += sensitivity_markdown(suites.at("comparison"), sensitivity, aggs);
    md += unexplained_markdown(tables, suites.at("comparison"), sensitivity, aggs);
  }
  for (const StudyTable& t : tables) {
    const auto it = suites.find(t.suite);
    if (it == suites.end()) throw Error(study_name + ": table " + t.id + " names the suite '" + t.suite + "'");
    md += table_markdown(t, it->second);
  }
  return md;
}

std::string run_reproduction(const ReproductionSpec& spec, const CapabilityData& data, const std::string& study_json,
                             const std::string& study_name, const std::string& command) {
  // check the study's numbers before hours of runs
  std::string source;
  read_study(study_json, study_name, source);
  make_output_folder(spec.out_dir);
  auto run_suite = [&](const std::string& name, const std::string& dir, void (*change)(SuiteRunOptions&)) {
    const SuiteDef& suite = find_suite(name);
    SuiteRunOptions opts;
    opts.scenarios_per_set = spec.scenarios_per_set;
    opts.seed = spec.seed;
    if (change != nullptr) change(opts);
    HarnessOptions h;
    h.threads = spec.threads;
    h.progress = spec.progress;
    h.out_dir = dir;
    return run_bench(make_plan(suite, opts), data, make_runner(suite, opts, data), h).outputs;
  };
  std::map<std::string, std::string> aggregates;
  std::string comparison_runs;
  for (const char* name : kReproductionSuites) {
    BenchOutputs out = run_suite(name, spec.out_dir + "/" + name, nullptr);
    if (std::string(name) == "comparison") comparison_runs = std::move(out.runs_csv);
    aggregates.emplace(name, std::move(out.aggregates_json));
  }
  std::vector<SensitivityRun> sensitivity;
  if (spec.sensitivity) {
    make_output_folder(spec.out_dir + "/sensitivity");
    for (const SensitivityOption& o : kSensitivity) {
      std::string dir = o.name;
      std::replace(dir.begin(), dir.end(), ' ', '-');
      sensitivity.push_back(
          {o.name, o.what, run_suite("comparison", spec.out_dir + "/sensitivity/" + dir, o.apply).aggregates_json});
    }
  }
  const std::string md = reproduction_report(study_json, study_name, aggregates, command, sensitivity, comparison_runs);
  write_file_atomically(spec.out_dir + "/reproduction.md", md);
  return md;
}

}  // namespace dta
