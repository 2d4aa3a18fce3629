// Optimality gaps of allocators against the best valid upper bound (docs/model.md#upper-bounds), per scenario,
// per set (family, tasks, robots) and per family, and the tables and files of `dta gap`.
//
// The gap of an allocator on a scenario is (bound - achieved) / bound, achieved the profit of
// the tasks it completed (oracle/models.h units) and bound BoundReport::best(); 0 when the
// bound is 0 (nothing could be done, nothing was missed). The runs themselves are made by the
// caller (the simulator is a layer above); this file only holds, aggregates and writes them.
//
//   dta::GapStudy study{.allocators = {"uf", "ks-exact"}, .profit = dta::ProfitKind::Count, .rows = {}};
//   study.rows.push_back(row);          // bounds and achieved values of one scenario
//   std::string md = dta::gap_markdown(study);
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "oracle/bounds.h"
#include "oracle/models.h"

namespace dta {

struct GapRow {
  std::string name;          // scenario file name (or the generated name)
  std::string family;        // generator family name ("any_central"), or "file"
  int tasks = 0;
  int robots = 0;
  int index = 0;             // scenario of its set
  bool central = false;      // every robot starts at the area's centre
  std::int64_t total = 0;    // profit of every task of the scenario
  BoundReport bounds;
  // the exact oracle's plan was proven optimal on the star model (nullopt: ks-exact not run)
  std::optional<bool> exact_proven;
  // per allocator column of GapStudy::allocators: the profit completed (nullopt: not run)
  std::vector<std::optional<std::int64_t>> achieved;
};

struct GapStudy {
  std::vector<std::string> allocators;  // column names ("uf", "rs", "cnp", "ks-firstfit", ...)
  ProfitKind profit = ProfitKind::Count;
  std::vector<GapRow> rows;
};

// (bound - achieved) / bound, 0 for a zero bound
double gap_of(std::int64_t bound, std::int64_t achieved);

// mean gap over a group of rows
struct GapCell {
  double mean = 0.0;
  double sd = 0.0;        // sample standard deviation (0 for fewer than two)
  std::size_t count = 0;  // rows with a value
};

struct GapGroup {
  std::string family;
  int tasks = 0;    // 0 in a per-family group
  int robots = 0;   // 0 in a per-family group
  std::size_t scenarios = 0;
  double mean_bound = 0.0;  // mean best bound
  // scenarios whose bound is proven: the bound-model MKP solved to optimality, or the route
  // optimum computed (else the bound is the solver's open-node bound: valid, looser)
  std::size_t bounds_proven = 0;
  std::size_t exact_runs = 0;    // scenarios where the exact oracle ran (ks-exact)
  std::size_t exact_proven = 0;  // ... and its plan was proven optimal on the star model
  std::vector<GapCell> cells;  // per allocator
};

// per (family, tasks, robots), in order of first appearance
std::vector<GapGroup> gaps_by_set(const GapStudy& study);
// per family
std::vector<GapGroup> gaps_by_family(const GapStudy& study);
// grouped by a key of each row (e.g. tasks per robot), label in GapGroup::family
std::vector<GapGroup> gaps_by(const GapStudy& study, const std::vector<std::string>& row_keys);

// one line per scenario: its bounds, the achieved values and gaps
std::string gap_csv(const GapStudy& study);
// the rows, the per-set and per-family groups
std::string gap_json(const GapStudy& study);
// the tables per family and per set (mean gap in %, with the number of scenarios, of proven
// bounds and of proven exact plans)
std::string gap_markdown(const GapStudy& study);
// a Markdown table of groups
std::string gap_table(const GapStudy& study, const std::vector<GapGroup>& groups, const std::string& key_header);

}  // namespace dta
