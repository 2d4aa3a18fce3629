// Random instances of the standard knapsack classes and assignment cost matrices.
#include "solvers/instance_generator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "model/error.h"
#include "model/random.h"
#include "solvers/assignment_io.h"
#include "solvers/instance_io.h"

namespace dta::solvers {

namespace {

// the one table of class names
struct ClassName {
  InstanceClass value;
  std::string_view name;
};
constexpr std::array<ClassName, 6> kClassNames{{
    {InstanceClass::Uncorrelated, "unc"},
    {InstanceClass::WeaklyCorrelated, "wcor"},
    {InstanceClass::StronglyCorrelated, "scor"},
    {InstanceClass::InverseStronglyCorrelated, "iscor"},
    {InstanceClass::SubsetSum, "ss"},
    {InstanceClass::AlmostStronglyCorrelated, "ascor"},
}};

struct CapacityName {
  CapacityKind value;
  std::string_view name;
};
constexpr std::array<CapacityName, 2> kCapacityNames{{
    {CapacityKind::Similar, "sim"},
    {CapacityKind::Dissimilar, "dis"},
}};

// uniform integer in [lo, hi], lo <= hi
std::int64_t uniform_in(Rng& rng, std::int64_t lo, std::int64_t hi) {
  return lo + static_cast<std::int64_t>(rng.uniform_int(static_cast<std::uint64_t>(hi - lo) + 1));
}

// one draw of the items of a class
void draw_items(Rng& rng, const GeneratorOptions& o, std::vector<std::int64_t>& p, std::vector<std::int64_t>& w) {
  const auto n = static_cast<std::size_t>(o.n);
  p.assign(n, 0);
  w.assign(n, 0);
  const std::int64_t r = o.range;
  for (std::size_t i = 0; i < n; ++i) {
    switch (o.instance_class) {
      case InstanceClass::Uncorrelated:
        w[i] = uniform_in(rng, 10, r);
        p[i] = uniform_in(rng, 10, r);
        break;
      case InstanceClass::WeaklyCorrelated:
        w[i] = uniform_in(rng, 10, r);
        p[i] = std::max<std::int64_t>(1, uniform_in(rng, w[i] - r / 10, w[i] + r / 10));
        break;
      case InstanceClass::StronglyCorrelated:
        w[i] = uniform_in(rng, 10, r);
        p[i] = w[i] + 10;
        break;
      case InstanceClass::InverseStronglyCorrelated:
        p[i] = uniform_in(rng, 10, r);
        w[i] = p[i] + 10;
        break;
      case InstanceClass::SubsetSum:
        w[i] = uniform_in(rng, 10, r);
        p[i] = w[i];
        break;
      case InstanceClass::AlmostStronglyCorrelated:
        w[i] = uniform_in(rng, 10, r);
        p[i] = uniform_in(rng, w[i] + r / 10 - r / 500, w[i] + r / 10 + r / 500);
        break;
    }
  }
}

// one draw of m capacities summing to floor(W/2)
std::vector<std::int64_t> draw_capacities(Rng& rng, CapacityKind kind, int m, std::int64_t total_weight) {
  const std::int64_t half = total_weight / 2;
  std::vector<std::int64_t> c(static_cast<std::size_t>(m), 0);
  std::int64_t used = 0;
  for (int j = 0; j + 1 < m; ++j) {
    std::int64_t v = 0;
    if (kind == CapacityKind::Similar) {
      const std::int64_t lo = total_weight * 4 / (10 * static_cast<std::int64_t>(m));
      const std::int64_t hi = total_weight * 6 / (10 * static_cast<std::int64_t>(m));
      v = uniform_in(rng, lo, hi);
    } else {
      v = uniform_in(rng, 0, std::max<std::int64_t>(0, half - used) / 2);
    }
    c[static_cast<std::size_t>(j)] = v;
    used += v;
  }
  c[static_cast<std::size_t>(m - 1)] = half - used;
  return c;
}

// the redraw condition: every capacity holds the smallest item, the largest fits the largest
bool acceptable(const std::vector<std::int64_t>& w, const std::vector<std::int64_t>& c) {
  const std::int64_t wmin = *std::min_element(w.begin(), w.end());
  const std::int64_t wmax = *std::max_element(w.begin(), w.end());
  const std::int64_t cmin = *std::min_element(c.begin(), c.end());
  const std::int64_t cmax = *std::max_element(c.begin(), c.end());
  return cmin >= wmin && cmax >= wmax;
}

constexpr int kMaxDraws = 10000;

}  // namespace

std::string_view to_string(InstanceClass c) {
  for (const ClassName& e : kClassNames) {
    if (e.value == c) return e.name;
  }
  return "?";
}

std::string_view to_string(CapacityKind c) {
  for (const CapacityName& e : kCapacityNames) {
    if (e.value == c) return e.name;
  }
  return "?";
}

std::optional<InstanceClass> parse_instance_class(std::string_view name) {
  for (const ClassName& e : kClassNames) {
    if (e.name == name) return e.value;
  }
  return std::nullopt;
}

std::optional<CapacityKind> parse_capacity_kind(std::string_view name) {
  for (const CapacityName& e : kCapacityNames) {
    if (e.name == name) return e.value;
  }
  return std::nullopt;
}

std::string instance_class_names() {
  std::string out;
  for (const ClassName& e : kClassNames) {
    if (!out.empty()) out += '|';
    out += e.name;
  }
  return out;
}

std::string capacity_kind_names() {
  std::string out;
  for (const CapacityName& e : kCapacityNames) {
    if (!out.empty()) out += '|';
    out += e.name;
  }
  return out;
}

namespace {

// the size rules the generator shares with the readers; the library's and the command line's
// messages name them differently (fields, flags), the rules are these
// 6 W (W the total weight, at most n (R + 10)) stays within 64-bit integers
bool total_weight_fits(const GeneratorOptions& o) { return static_cast<double>(o.n) * static_cast<double>(o.range + 10) <= 1e17; }
// restrictions list at most kMaxFileAllowEntries (item, knapsack) pairs
bool restrictions_fit(const GeneratorOptions& o) {
  return o.allow_probability >= 1.0 || static_cast<double>(o.n) * static_cast<double>(o.m) <= static_cast<double>(kMaxFileAllowEntries);
}
// an assignment matrix of n rows and m columns fits the reader
bool matrix_fits(const GeneratorOptions& o) {
  return o.n <= kMaxFileSide && o.m <= kMaxFileSide &&
         static_cast<double>(o.n) * static_cast<double>(o.m) <= static_cast<double>(kMaxFileCells);
}

}  // namespace

void GeneratorOptions::validate() const {
  // the readers' limits, so that every generated instance can be read back
  if (n < 1 || n > kMaxFileItems) {
    throw Error("GeneratorOptions.n: must be in [1, " + std::to_string(kMaxFileItems) + "], got " + std::to_string(n));
  }
  if (m < 1 || m > kMaxFileKnapsacks) {
    throw Error("GeneratorOptions.m: must be in [1, " + std::to_string(kMaxFileKnapsacks) + "], got " + std::to_string(m));
  }
  if (range < 10 || range > 1'000'000'000'000) {
    throw Error("GeneratorOptions.range: must be in [10, 10^12], got " + std::to_string(range));
  }
  if (!total_weight_fits(*this)) {
    throw Error("GeneratorOptions: n * (range + 10) must be at most 10^17, got n = " + std::to_string(n) +
                ", range = " + std::to_string(range));
  }
  if (!(allow_probability >= 0.0 && allow_probability <= 1.0)) {
    throw Error("GeneratorOptions.allow_probability: must be in [0, 1], got " + std::to_string(allow_probability));
  }
}

MkpInstance generate_mkp(const GeneratorOptions& options) {
  options.validate();
  if (!restrictions_fit(options)) {
    throw Error("GeneratorOptions: restrictions on n * m = " + std::to_string(static_cast<double>(options.n) * options.m) +
                " pairs exceed the " + std::to_string(kMaxFileAllowEntries) + " entries a file may list");
  }
  Rng rng(options.seed);
  MkpInstance out;
  int draw = 0;
  for (;; ++draw) {
    if (draw == kMaxDraws) {
      throw Error("instance generator: no draw of " + std::to_string(options.n) + " items and " +
                  std::to_string(options.m) + " " + std::string(to_string(options.capacities)) +
                  " capacities where every capacity holds the smallest item and the largest item fits (" +
                  std::to_string(kMaxDraws) + " tries); use more items or fewer knapsacks");
    }
    draw_items(rng, options, out.profits, out.weights);
    std::int64_t total = 0;
    for (std::int64_t w : out.weights) total += w;
    out.capacities = draw_capacities(rng, options.capacities, options.m, total);
    if (acceptable(out.weights, out.capacities)) break;
  }
  // restrictions after the accepted draw, so they do not change the items of a seed
  if (options.allow_probability < 1.0) {
    out.allowed.assign(static_cast<std::size_t>(options.n), std::vector<bool>(static_cast<std::size_t>(options.m), false));
    for (auto& row : out.allowed) {
      for (std::size_t j = 0; j < row.size(); ++j) row[j] = rng.bernoulli(options.allow_probability);
    }
  }
  return out;
}

KnapsackInstance generate_knapsack(const GeneratorOptions& options) {
  if (options.m != 1) {
    throw Error("GeneratorOptions.m: a single knapsack has m = 1, got " + std::to_string(options.m));
  }
  GeneratorOptions single = options;
  single.allow_probability = 1.0;
  MkpInstance mkp = generate_mkp(single);
  KnapsackInstance out;
  out.profits = std::move(mkp.profits);
  out.weights = std::move(mkp.weights);
  out.capacity = mkp.capacities[0];
  return out;
}

AssignmentInstance generate_assignment(const GeneratorOptions& options) {
  options.validate();
  if (!matrix_fits(options)) {
    throw Error("GeneratorOptions: an assignment matrix has at most " + std::to_string(kMaxFileSide) + " rows and columns and " +
                std::to_string(kMaxFileCells) + " cells, got " + std::to_string(options.n) + " x " + std::to_string(options.m));
  }
  Rng rng(options.seed);
  AssignmentInstance out;
  out.rows = options.n;
  out.cols = options.m;
  const std::size_t cells = static_cast<std::size_t>(options.n) * static_cast<std::size_t>(options.m);
  out.cost.resize(cells);
  for (double& c : out.cost) {
    c = options.real_costs ? rng.uniform01() : static_cast<double>(rng.uniform_int(static_cast<std::uint64_t>(options.range)));
  }
  return out;
}

InstanceClass instance_class_of_flag(std::string_view name, std::string_view flag) {
  const auto c = parse_instance_class(name);
  if (!c) throw Error(std::string(flag) + ": expected " + instance_class_names() + ", got '" + std::string(name) + "'");
  return *c;
}

std::string generate_instance_text(const InstanceFileSpec& f) {
  GeneratorOptions g = f.options;
  const InstanceClass c = instance_class_of_flag(f.instance_class, "--class");
  const auto k = parse_capacity_kind(f.capacities);
  if (!k) throw Error("--capacities: expected " + capacity_kind_names() + ", got '" + f.capacities + "'");
  g.instance_class = c;
  g.capacities = *k;
  // the generator's own checks, reported by the flags' names
  if (!total_weight_fits(g)) {
    throw Error("--n, --range: n * (R + 10) must be at most 10^17, got n = " + std::to_string(g.n) + ", R = " +
                std::to_string(g.range));
  }
  const long long pairs = static_cast<long long>(g.n) * g.m;
  std::ostringstream text;
  if (f.problem == "kp") {
    if (g.allow_probability < 1.0) throw Error("--allow-probability: restrictions need --problem mkp");
    write_knapsack(text, generate_knapsack(g));
  } else if (f.problem == "mkp") {
    if (!restrictions_fit(g)) {
      throw Error("--n, --m: restrictions (--allow-probability below 1) on " + std::to_string(pairs) +
                  " pairs exceed the " + std::to_string(kMaxFileAllowEntries) + " entries a file may list");
    }
    write_mkp(text, generate_mkp(g));
  } else if (f.problem == "lap") {
    if (f.costs != "int" && f.costs != "real") throw Error("--costs: expected int or real, got '" + f.costs + "'");
    if (!matrix_fits(g)) {
      throw Error("--n, --m: a lap instance has at most " + std::to_string(kMaxFileSide) + " rows and " +
                  std::to_string(kMaxFileCells) + " cells (rows x columns), got " + std::to_string(g.n) + " x " +
                  std::to_string(g.m));
    }
    g.real_costs = f.costs == "real";
    write_assignment(text, generate_assignment(g));
  } else {
    throw Error("--problem: expected kp, mkp or lap, got '" + f.problem + "'");
  }
  return text.str();
}

}  // namespace dta::solvers
