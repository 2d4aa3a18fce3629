#include "oracle/gap_study.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "model/format.h"

namespace dta {

namespace {


// mean and sample standard deviation of the gaps of one allocator over rows
GapCell cell(const GapStudy& study, const std::vector<const GapRow*>& rows, std::size_t a) {
  std::vector<double> g;
  for (const GapRow* r : rows) {
    if (a < r->achieved.size() && r->achieved[a]) g.push_back(gap_of(r->bounds.best(), *r->achieved[a]));
  }
  (void)study;
  GapCell c;
  c.count = g.size();
  if (g.empty()) return c;
  double s = 0.0;
  for (double x : g) s += x;
  c.mean = s / static_cast<double>(g.size());
  if (g.size() > 1) {
    double q = 0.0;
    for (double x : g) q += (x - c.mean) * (x - c.mean);
    c.sd = std::sqrt(q / static_cast<double>(g.size() - 1));
  }
  return c;
}

GapGroup group(const GapStudy& study, const std::string& label, int tasks, int robots,
               const std::vector<const GapRow*>& rows) {
  GapGroup g;
  g.family = label;
  g.tasks = tasks;
  g.robots = robots;
  g.scenarios = rows.size();
  double b = 0.0;
  for (const GapRow* r : rows) {
    b += static_cast<double>(r->bounds.best());
    if (r->bounds.mkp_proven || r->bounds.route) ++g.bounds_proven;
    if (r->exact_proven) {
      ++g.exact_runs;
      if (*r->exact_proven) ++g.exact_proven;
    }
  }
  g.mean_bound = rows.empty() ? 0.0 : b / static_cast<double>(rows.size());
  for (std::size_t a = 0; a < study.allocators.size(); ++a) g.cells.push_back(cell(study, rows, a));
  return g;
}

std::string opt(const std::optional<std::int64_t>& v) { return v ? std::to_string(*v) : ""; }

nlohmann::json group_json(const GapStudy& study, const GapGroup& g) {
  nlohmann::json j;
  j["family"] = g.family;
  if (g.tasks > 0) j["tasks"] = g.tasks;
  if (g.robots > 0) j["robots"] = g.robots;
  j["scenarios"] = g.scenarios;
  j["mean_bound"] = g.mean_bound;
  j["bounds_proven"] = g.bounds_proven;
  if (g.exact_runs > 0) j["exact_proven"] = {{"proven", g.exact_proven}, {"runs", g.exact_runs}};
  for (std::size_t a = 0; a < g.cells.size(); ++a) {
    j["gap"][study.allocators[a]] = {{"mean", g.cells[a].mean}, {"sd", g.cells[a].sd}, {"count", g.cells[a].count}};
  }
  return j;
}

}  // namespace

double gap_of(std::int64_t bound, std::int64_t achieved) {
  if (bound <= 0) return 0.0;
  return static_cast<double>(bound - achieved) / static_cast<double>(bound);
}

std::vector<GapGroup> gaps_by(const GapStudy& study, const std::vector<std::string>& row_keys) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const GapRow*>> members;
  for (std::size_t i = 0; i < study.rows.size() && i < row_keys.size(); ++i) {
    auto [it, fresh] = members.try_emplace(row_keys[i]);
    if (fresh) order.push_back(row_keys[i]);
    it->second.push_back(&study.rows[i]);
  }
  std::vector<GapGroup> out;
  for (const std::string& k : order) out.push_back(group(study, k, 0, 0, members[k]));
  return out;
}

std::vector<GapGroup> gaps_by_set(const GapStudy& study) {
  std::vector<std::string> keys;
  for (const GapRow& r : study.rows) keys.push_back(r.family + "\t" + std::to_string(r.tasks) + "\t" + std::to_string(r.robots));
  std::vector<GapGroup> out = gaps_by(study, keys);
  for (GapGroup& g : out) {
    // split the key back into its parts
    const std::size_t a = g.family.find('\t'), b = g.family.rfind('\t');
    g.tasks = std::stoi(g.family.substr(a + 1, b - a - 1));
    g.robots = std::stoi(g.family.substr(b + 1));
    g.family = g.family.substr(0, a);
  }
  return out;
}

std::vector<GapGroup> gaps_by_family(const GapStudy& study) {
  std::vector<std::string> keys;
  for (const GapRow& r : study.rows) keys.push_back(r.family);
  return gaps_by(study, keys);
}

std::string gap_csv(const GapStudy& study) {
  std::ostringstream out;
  out << "scenario,family,tasks,robots,index,central,profit,total,eligible,matching,mkp,mkp_proven,lp,route,bound,bound_name,"
         "exact_proven";
  for (const std::string& a : study.allocators) out << ',' << a;
  for (const std::string& a : study.allocators) out << ",gap_" << a;
  out << '\n';
  for (const GapRow& r : study.rows) {
    const BoundReport& b = r.bounds;
    out << r.name << ',' << r.family << ',' << r.tasks << ',' << r.robots << ',' << r.index << ',' << (r.central ? 1 : 0)
        << ',' << to_string(study.profit) << ',' << r.total << ',' << b.eligible << ',' << opt(b.matching) << ','
        << b.mkp << ',' << (b.mkp_proven ? 1 : 0) << ',' << (b.lp ? number_fixed(*b.lp, 6) : "") << ',' << opt(b.route) << ','
        << b.best() << ',' << b.best_name() << ',' << (r.exact_proven ? (*r.exact_proven ? "1" : "0") : "");
    for (const auto& v : r.achieved) out << ',' << opt(v);
    for (const auto& v : r.achieved) out << ',' << (v ? number_fixed(gap_of(b.best(), *v), 6) : "");
    out << '\n';
  }
  return out.str();
}

std::string gap_json(const GapStudy& study) {
  nlohmann::json j;
  j["profit"] = std::string(to_string(study.profit));
  j["allocators"] = study.allocators;
  j["scenarios"] = nlohmann::json::array();
  for (const GapRow& r : study.rows) {
    nlohmann::json s;
    s["name"] = r.name;
    s["family"] = r.family;
    s["tasks"] = r.tasks;
    s["robots"] = r.robots;
    s["index"] = r.index;
    s["central"] = r.central;
    s["total"] = r.total;
    const BoundReport& b = r.bounds;
    s["bounds"] = {{"eligible", b.eligible}, {"mkp", b.mkp}, {"mkp_proven", b.mkp_proven}, {"best", b.best()},
                   {"best_name", b.best_name()}};
    if (b.matching) s["bounds"]["matching"] = *b.matching;
    if (b.lp) s["bounds"]["lp"] = *b.lp;
    if (b.route) s["bounds"]["route"] = *b.route;
    if (r.exact_proven) s["exact_proven"] = *r.exact_proven;
    for (std::size_t a = 0; a < r.achieved.size() && a < study.allocators.size(); ++a) {
      if (!r.achieved[a]) continue;
      s["achieved"][study.allocators[a]] = *r.achieved[a];
      s["gap"][study.allocators[a]] = gap_of(b.best(), *r.achieved[a]);
    }
    j["scenarios"].push_back(s);
  }
  j["sets"] = nlohmann::json::array();
  for (const GapGroup& g : gaps_by_set(study)) j["sets"].push_back(group_json(study, g));
  j["families"] = nlohmann::json::array();
  for (const GapGroup& g : gaps_by_family(study)) j["families"].push_back(group_json(study, g));
  return j.dump(1) + "\n";
}

std::string gap_table(const GapStudy& study, const std::vector<GapGroup>& groups, const std::string& key_header) {
  std::ostringstream out;
  const bool sets = !groups.empty() && groups.front().tasks > 0;
  out << "| " << key_header << (sets ? " | tasks | robots" : "") << " | n | bound proven | exact proven | mean bound |";
  for (const std::string& a : study.allocators) out << ' ' << a << " |";
  out << "\n|---" << (sets ? "|---:|---:" : "") << "|---:|---:|---:|---:|";
  for (std::size_t a = 0; a < study.allocators.size(); ++a) out << "---:|";
  out << '\n';
  for (const GapGroup& g : groups) {
    out << "| " << g.family;
    if (sets) out << " | " << g.tasks << " | " << g.robots;
    out << " | " << g.scenarios << " | " << g.bounds_proven << " | "
        << (g.exact_runs > 0 ? std::to_string(g.exact_proven) + "/" + std::to_string(g.exact_runs) : std::string("-"))
        << " | " << number_fixed(g.mean_bound, 2) << " |";
    for (const GapCell& c : g.cells) {
      if (c.count == 0) {
        out << " - |";
      } else {
        out << ' ' << number_fixed(100.0 * c.mean, 1) << '%';
        if (c.count != g.scenarios) out << " (" << c.count << ')';
        out << " |";
      }
    }
    out << '\n';
  }
  return out.str();
}

std::string gap_markdown(const GapStudy& study) {
  std::ostringstream out;
  out << "Mean gap (bound - achieved) / bound, profit = " << to_string(study.profit)
      << "; bound = the smallest valid bound per scenario (route optimum, bound-model MKP, matching, LP).\n"
      << "bound proven: scenarios whose bound-model MKP was solved to optimality or whose route optimum was "
         "computed (the others use the solver's open-node bound, valid but looser); exact proven: exact-oracle "
         "plans proven optimal on the star model / scenarios it planned (the others stopped at the node limit "
         "with their best plan).\n\n";
  out << "### Per family\n\n" << gap_table(study, gaps_by_family(study), "family") << '\n';
  out << "### Per set\n\n" << gap_table(study, gaps_by_set(study), "family");
  return out.str();
}

}  // namespace dta
