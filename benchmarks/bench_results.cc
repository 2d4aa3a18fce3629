#include "benchmarks/bench_results.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "model/error.h"
#include "model/format.h"
#include "model/generator.h"
#include "sim/stats.h"

namespace dta {

using ojson = nlohmann::ordered_json;

namespace {

// bench.json's format; 2: runs.csv in the result schema of docs/model.md#result-schema
const char* const kBenchFormat = "dta-bench-2";


std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void check_name(const std::string& what, const std::string& name) {
  if (name.empty()) throw Error("bench: " + what + " has an empty name");
  if (name.find_first_of(",\"\n\r|") != std::string::npos) {
    throw Error("bench: " + what + " name '" + name + "' must not contain a comma, quote, '|' or line break");
  }
}

// a cell "mean ± half" with the metric's decimals; "–" when there is no value
std::string cell(const Summary& s, int decimals) {
  if (!s.mean) return "–";
  char buf[96];
  if (s.ci_half) std::snprintf(buf, sizeof buf, "%.*f ± %.*f", decimals, *s.mean, decimals, *s.ci_half);
  else std::snprintf(buf, sizeof buf, "%.*f", decimals, *s.mean);
  return buf;
}

ojson summary_json(const Summary& s) {
  ojson j;
  auto opt = [](const std::optional<double>& v) { return v ? ojson(*v) : ojson(nullptr); };
  j["mean"] = opt(s.mean);
  j["sd"] = opt(s.sd);
  j["count"] = s.count;
  j["undefined"] = s.undefined;
  j["ci95_low"] = opt(s.ci_low());
  j["ci95_high"] = opt(s.ci_high());
  return j;
}

// the rows of one group, summarised metric by metric
std::vector<Summary> summarize_rows(const BenchMeta& meta, const std::vector<RunRow>& rows,
                                    const std::vector<std::size_t>& members) {
  std::vector<Summary> out;
  out.reserve(meta.metrics.size());
  std::vector<double> values;
  for (std::size_t m = 0; m < meta.metrics.size(); ++m) {
    values.clear();
    std::size_t undefined = 0;
    for (std::size_t r : members) {
      const auto& v = rows[r].values[m];
      if (v) values.push_back(*v);
      else ++undefined;
    }
    out.push_back(summarize(values, undefined));
  }
  return out;
}

ojson metrics_json(const BenchMeta& meta, const std::vector<Summary>& sums) {
  ojson j = ojson::object();
  for (std::size_t m = 0; m < meta.metrics.size(); ++m) j[meta.metrics[m].name] = summary_json(sums[m]);
  return j;
}

}  // namespace

// ---- shards ----

void Shard::validate() const {
  if (count < 1) throw Error("shard: count must be >= 1 (got " + std::to_string(count) + ")");
  if (index < 0 || index >= count) {
    throw Error("shard: index " + std::to_string(index) + " must be in 0.." + std::to_string(count - 1));
  }
}

Shard parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  Shard s;
  if (slash == std::string_view::npos || !parse_number(text.substr(0, slash), s.index) ||
      !parse_number(text.substr(slash + 1), s.count)) {
    throw Error("--shard '" + std::string(text) + "' must be i/N, e.g. 0/4");
  }
  s.validate();
  return s;
}

std::string to_string(const Shard& shard) { return std::to_string(shard.index) + "/" + std::to_string(shard.count); }

// ---- the description ----

void BenchMeta::validate() const {
  check_name("suite", suite);
  if (families.empty()) throw Error("bench " + suite + ": no families");
  if (variants.empty()) throw Error("bench " + suite + ": no variants");
  if (metrics.empty()) throw Error("bench " + suite + ": no metrics");
  std::set<std::string> seen;
  for (const BenchFamily& f : families) {
    check_name("family", f.name);
    if (!seen.insert("f:" + f.name).second) throw Error("bench " + suite + ": family '" + f.name + "' twice");
  }
  for (const std::string& v : variants) {
    check_name("variant", v);
    if (!seen.insert("v:" + v).second) throw Error("bench " + suite + ": variant '" + v + "' twice");
  }
  if (allocators.size() != variants.size()) {
    throw Error("bench " + suite + ": " + std::to_string(variants.size()) + " variants but " +
                std::to_string(allocators.size()) + " allocators");
  }
  for (const std::string& a : allocators) check_name("allocator", a);
  for (std::string_view k : kBenchKeyColumns) seen.insert("m:" + std::string(k));
  for (std::string_view k : kRunKeyColumns) seen.insert("m:" + std::string(k));
  for (const MetricColumn& m : metrics) {
    check_name("metric", m.name);
    if (!seen.insert("m:" + m.name).second) {
      throw Error("bench " + suite + ": metric '" + m.name + "' twice, or named like a key column");
    }
    if (m.decimals < 0 || m.decimals > 12) throw Error("bench " + suite + ": metric '" + m.name + "': decimals out of 0..12");
  }
}

// ---- rows ----

std::string csv_header(const BenchMeta& meta) {
  std::string h;
  for (std::string_view k : kBenchKeyColumns) h += std::string(k) + ",";
  return h + run_columns_header(meta.metrics);
}

std::string format_row(const BenchMeta& meta, const RunRow& row) {
  std::string s = std::to_string(row.job);
  s += ',';
  s += meta.families[row.family].name;
  s += ',';
  s += std::to_string(row.index);
  s += ',';
  s += std::to_string(row.scenario_seed);
  s += ',';
  s += meta.variants[row.variant];
  s += ',';
  s += format_run_fields(row.run, row.values);
  return s;
}

RunRow parse_row(const BenchMeta& meta, std::string_view line, const std::string& where) {
  const std::vector<std::string> f = split_csv_line(line, where);
  const std::size_t expected = kBenchKeyColumns.size() + kRunKeyColumns.size() + meta.metrics.size();
  if (f.size() != expected) {
    throw Error(where + ": expected " + std::to_string(expected) + " fields, found " + std::to_string(f.size()));
  }
  RunRow r;
  auto bad = [&](const char* what, const std::string& v) { return Error(where + ": " + what + " '" + v + "' is not valid"); };
  if (!parse_number(f[0], r.job) || r.job >= meta.jobs()) throw bad("job", f[0]);
  auto fam = std::find_if(meta.families.begin(), meta.families.end(),
                          [&](const BenchFamily& x) { return x.name == f[1]; });
  if (fam == meta.families.end()) throw bad("family", f[1]);
  r.family = static_cast<std::size_t>(fam - meta.families.begin());
  if (!parse_number(f[2], r.index)) throw bad("index", f[2]);
  if (!parse_number(f[3], r.scenario_seed)) throw bad("scenario_seed", f[3]);
  auto var = std::find(meta.variants.begin(), meta.variants.end(), f[4]);
  if (var == meta.variants.end()) throw bad("variant", f[4]);
  r.variant = static_cast<std::size_t>(var - meta.variants.begin());
  if (r.job % meta.variants.size() != r.variant) throw Error(where + ": job " + f[0] + " is not of variant " + f[4]);
  parse_run_fields(f, kBenchKeyColumns.size(), meta.metrics, r.run, r.values, where);
  if (r.run.allocator != meta.allocators[r.variant]) {
    throw Error(where + ": allocator '" + r.run.allocator + "' is not variant " + f[4] + "'s (" +
                meta.allocators[r.variant] + ")");
  }
  return r;
}

// ---- bench.json ----

std::string meta_to_json(const BenchMeta& meta, const Shard& shard, std::size_t rows) {
  ojson j;
  j["format"] = kBenchFormat;
  j["suite"] = meta.suite;
  j["title"] = meta.title;
  j["fingerprint"] = meta.fingerprint;
  j["shard"] = to_string(shard);
  j["scenarios"] = meta.scenarios;
  j["jobs"] = meta.jobs();
  j["rows"] = rows;
  ojson fams = ojson::array();
  for (const BenchFamily& f : meta.families) fams.push_back({{"name", f.name}, {"label", f.label}});
  j["families"] = fams;
  j["variants"] = meta.variants;
  j["allocators"] = meta.allocators;
  ojson ms = ojson::array();
  for (const MetricColumn& m : meta.metrics) {
    ms.push_back({{"name", m.name}, {"label", m.label}, {"decimals", m.decimals}, {"per_task", m.per_task}});
  }
  j["metrics"] = ms;
  ojson settings = ojson::array();
  for (const auto& [k, v] : meta.settings) settings.push_back({k, v});
  j["settings"] = settings;
  j["notes"] = meta.notes;
  return j.dump(2) + "\n";
}

std::pair<BenchMeta, Shard> meta_from_json(std::string_view text, const std::string& where) {
  try {
    const ojson j = ojson::parse(text);
    const std::string format = j.at("format").get<std::string>();
    if (format == "dta-bench-1") {
      throw Error("written by an older dta (format dta-bench-1, before the result schema of docs/model.md#result-schema); "
                  "run the study again into a new folder");
    }
    if (format != kBenchFormat) throw Error("not a dta bench.json (format '" + format + "')");
    BenchMeta m;
    m.suite = j.at("suite").get<std::string>();
    m.title = j.at("title").get<std::string>();
    m.fingerprint = j.at("fingerprint").get<std::string>();
    m.scenarios = j.at("scenarios").get<std::size_t>();
    for (const auto& f : j.at("families")) m.families.push_back({f.at("name").get<std::string>(), f.at("label").get<std::string>()});
    m.variants = j.at("variants").get<std::vector<std::string>>();
    m.allocators = j.at("allocators").get<std::vector<std::string>>();
    for (const auto& c : j.at("metrics")) {
      m.metrics.push_back({c.at("name").get<std::string>(), c.at("label").get<std::string>(), c.at("decimals").get<int>(),
                           c.at("per_task").get<bool>()});
    }
    for (const auto& s : j.at("settings")) m.settings.emplace_back(s.at(0).get<std::string>(), s.at(1).get<std::string>());
    m.notes = j.at("notes").get<std::vector<std::string>>();
    m.validate();
    return {m, parse_shard(j.at("shard").get<std::string>())};
  } catch (const Error& e) {
    throw Error(where + ": " + e.what());
  } catch (const std::exception& e) {
    throw Error(where + ": not a valid bench.json: " + e.what());
  }
}

// ---- aggregates and tables ----

BenchOutputs make_outputs(const BenchMeta& meta, const std::vector<RunRow>& rows, const Shard& shard) {
  BenchOutputs out;
  const std::size_t nv = meta.variants.size();
  const std::size_t nm = meta.metrics.size();

  // runs.csv
  out.runs_csv.reserve(rows.size() * (40 + 16 * nm));
  out.runs_csv += csv_header(meta);
  out.runs_csv += '\n';
  for (const RunRow& r : rows) {
    out.runs_csv += format_row(meta, r);
    out.runs_csv += '\n';
  }

  // groups: overall per variant, per (family, variant), per (family, tasks, robots, variant)
  std::vector<std::vector<std::size_t>> overall(nv);
  std::vector<std::vector<std::size_t>> by_family(meta.families.size() * nv);
  std::map<std::tuple<std::size_t, int, int, std::size_t>, std::vector<std::size_t>> by_set;
  std::vector<std::pair<int, int>> set_order;  // (tasks, robots) in order of first appearance per family
  std::vector<std::vector<std::pair<int, int>>> family_sets(meta.families.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RunRow& r = rows[i];
    overall[r.variant].push_back(i);
    by_family[r.family * nv + r.variant].push_back(i);
    auto& members = by_set[{r.family, r.run.tasks, r.run.robots, r.variant}];
    if (members.empty() && std::find(family_sets[r.family].begin(), family_sets[r.family].end(),
                                     std::pair{r.run.tasks, r.run.robots}) == family_sets[r.family].end()) {
      family_sets[r.family].push_back({r.run.tasks, r.run.robots});
    }
    members.push_back(i);
  }

  std::vector<std::vector<Summary>> fam_sums(by_family.size());
  for (std::size_t g = 0; g < by_family.size(); ++g) fam_sums[g] = summarize_rows(meta, rows, by_family[g]);

  // aggregates.json
  ojson agg;
  agg["suite"] = meta.suite;
  agg["fingerprint"] = meta.fingerprint;
  agg["shard"] = to_string(shard);
  agg["runs"] = rows.size();
  ojson jo = ojson::array();
  for (std::size_t v = 0; v < nv; ++v) {
    if (overall[v].empty()) continue;
    jo.push_back({{"variant", meta.variants[v]}, {"runs", overall[v].size()},
                  {"metrics", metrics_json(meta, summarize_rows(meta, rows, overall[v]))}});
  }
  agg["overall"] = jo;
  ojson jf = ojson::array();
  for (std::size_t f = 0; f < meta.families.size(); ++f) {
    for (std::size_t v = 0; v < nv; ++v) {
      const std::size_t g = f * nv + v;
      if (by_family[g].empty()) continue;
      jf.push_back({{"family", meta.families[f].name}, {"variant", meta.variants[v]}, {"runs", by_family[g].size()},
                    {"metrics", metrics_json(meta, fam_sums[g])}});
    }
  }
  agg["families"] = jf;
  ojson js = ojson::array();
  for (std::size_t f = 0; f < meta.families.size(); ++f) {
    for (const auto& [t, rb] : family_sets[f]) {
      for (std::size_t v = 0; v < nv; ++v) {
        auto it = by_set.find({f, t, rb, v});
        if (it == by_set.end()) continue;
        js.push_back({{"family", meta.families[f].name}, {"tasks", t}, {"robots", rb}, {"variant", meta.variants[v]},
                      {"runs", it->second.size()}, {"metrics", metrics_json(meta, summarize_rows(meta, rows, it->second))}});
      }
    }
  }
  agg["sets"] = js;
  out.aggregates_json = agg.dump(1) + "\n";

  // tables.md: one table per family, one row per variant
  std::vector<std::size_t> table_cols;
  for (std::size_t m = 0; m < nm; ++m) {
    if (!meta.metrics[m].label.empty()) table_cols.push_back(m);
  }
  std::string& md = out.tables_md;
  md += "# " + (meta.title.empty() ? meta.suite : meta.title) + "\n\n";
  md += "Runs: " + std::to_string(rows.size()) + " of " + std::to_string(meta.jobs());
  if (shard.count > 1) md += " (shard " + to_string(shard) + ")";
  md += ". Cells: mean ± half width of the 95% confidence interval (Student t).\n";
  for (std::size_t f = 0; f < meta.families.size(); ++f) {
    bool any = false;
    for (std::size_t v = 0; v < nv; ++v) any = any || !by_family[f * nv + v].empty();
    if (!any) continue;
    md += "\n## " + (meta.families[f].label.empty() ? meta.families[f].name : meta.families[f].label) + "\n\n";
    md += "| allocator |";
    for (std::size_t m : table_cols) md += " " + meta.metrics[m].label + " |";
    md += " runs | runs with none complete |\n|---|";
    for (std::size_t i = 0; i < table_cols.size(); ++i) md += "---:|";
    md += "---:|---:|\n";
    for (std::size_t v = 0; v < nv; ++v) {
      const std::size_t g = f * nv + v;
      if (by_family[g].empty()) continue;
      md += "| " + meta.variants[v] + " |";
      std::size_t none_complete = 0;
      for (std::size_t m : table_cols) {
        md += ' ';
        md += cell(fam_sums[g][m], meta.metrics[m].decimals);
        md += " |";
        if (meta.metrics[m].per_task) none_complete = std::max(none_complete, fam_sums[g][m].undefined);
      }
      md += ' ';
      md += std::to_string(by_family[g].size());
      md += " | ";
      md += std::to_string(none_complete);
      md += " |\n";
    }
  }

  // per-metric summary tables: metric x family x variant
  if (meta.families.size() > 1 || nv > 1) {
    md += "\n## Summary by metric\n";
    for (std::size_t m : table_cols) {
      md += "\n### " + meta.metrics[m].label + "\n\n| allocator |";
      for (const BenchFamily& fam : meta.families) md += " " + fam.name + " |";
      md += "\n|---|";
      for (std::size_t f = 0; f < meta.families.size(); ++f) md += "---:|";
      md += "\n";
      for (std::size_t v = 0; v < nv; ++v) {
        md += "| " + meta.variants[v] + " |";
        for (std::size_t f = 0; f < meta.families.size(); ++f) {
          md += ' ';
          md += cell(fam_sums[f * nv + v][m], meta.metrics[m].decimals);
          md += " |";
        }
        md += "\n";
      }
    }
  }

  // variants that gave identical results in every run of a family
  std::vector<std::string> identical;
  if (nv > 1) {
    std::map<std::size_t, const RunRow*> by_job;
    for (const RunRow& r : rows) by_job[r.job] = &r;
    for (std::size_t f = 0; f < meta.families.size(); ++f) {
      // classes of variants: v joins the first earlier class whose rows equal its rows
      std::vector<std::vector<std::size_t>> classes;
      for (std::size_t v = 0; v < nv; ++v) {
        if (by_family[f * nv + v].empty()) continue;
        bool placed = false;
        for (auto& cls : classes) {
          const auto& a = by_family[f * nv + cls[0]];
          const auto& b = by_family[f * nv + v];
          bool same = a.size() == b.size();
          for (std::size_t i = 0; same && i < a.size(); ++i) {
            same = rows[a[i]].job / nv == rows[b[i]].job / nv && rows[a[i]].values == rows[b[i]].values;
          }
          if (same) {
            cls.push_back(v);
            placed = true;
            break;
          }
        }
        if (!placed) classes.push_back({v});
      }
      for (const auto& cls : classes) {
        if (cls.size() < 2) continue;
        std::string names;
        for (std::size_t v : cls) names += (names.empty() ? "" : ", ") + meta.variants[v];
        identical.push_back("On " + meta.families[f].name + ", " + names + " gave identical results in every run.");
      }
    }
  }
  if (!meta.notes.empty() || !identical.empty()) {
    md += "\n## Notes\n\n";
    for (const std::string& n : identical) md += "- " + n + "\n";
    for (const std::string& n : meta.notes) md += "- " + n + "\n";
  }

  out.bench_json = meta_to_json(meta, shard, rows.size());
  return out;
}

void write_outputs(const std::string& dir, const BenchOutputs& outputs) {
  write_file_atomically(dir + "/runs.csv", outputs.runs_csv);
  write_file_atomically(dir + "/aggregates.json", outputs.aggregates_json);
  write_file_atomically(dir + "/tables.md", outputs.tables_md);
  write_file_atomically(dir + "/bench.json", outputs.bench_json);
}

// ---- merge ----

BenchOutputs merge_results(const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw Error("merge: no result folders given");
  std::optional<BenchMeta> meta;
  std::string first;
  std::map<std::size_t, RunRow> rows;
  for (const std::string& dir : dirs) {
    auto [m, shard] = meta_from_json(read_text(dir + "/bench.json"), dir + "/bench.json");
    if (!meta) {
      meta = m;
      first = dir;
    } else if (m.fingerprint != meta->fingerprint || meta_to_json(m, {}, 0) != meta_to_json(*meta, {}, 0)) {
      throw Error("merge: " + dir + " holds results of another study than " + first + " (fingerprint " +
                  m.fingerprint + " vs " + meta->fingerprint + ")");
    }
    const std::string path = dir + "/runs.csv";
    std::istringstream in(read_text(path));
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      if (line_no == 1) {
        if (line != csv_header(m)) throw Error(path + ":1: the header does not match bench.json");
        continue;
      }
      RunRow r = parse_row(*meta, line, path + ":" + std::to_string(line_no));
      auto [it, inserted] = rows.emplace(r.job, r);
      if (!inserted && !(it->second == r)) {
        throw Error(path + ":" + std::to_string(line_no) + ": job " + std::to_string(r.job) +
                    " appears again with different values");
      }
    }
  }
  if (rows.size() != meta->jobs()) {
    std::size_t missing = 0, first_missing = 0;
    for (std::size_t j = meta->jobs(); j-- > 0;) {
      if (!rows.count(j)) {
        ++missing;
        first_missing = j;
      }
    }
    throw Error("merge: " + std::to_string(missing) + " of " + std::to_string(meta->jobs()) +
                " runs are missing (first: job " + std::to_string(first_missing) +
                "); pass every shard's folder, each finished");
  }
  std::vector<RunRow> all;
  all.reserve(rows.size());
  for (auto& [j, r] : rows) all.push_back(std::move(r));
  return make_outputs(*meta, all, Shard{});
}

}  // namespace dta
