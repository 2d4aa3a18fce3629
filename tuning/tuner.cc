#include "tuning/tuner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "model/error.h"
#include "model/file_io.h"
#include "model/format.h"
#include "model/random.h"
#include "model/results_log.h"
#include "model/seed_streams.h"
#include "sim/parallel.h"

namespace dta {

// ---------------------------------------------------------------------------------------------
// metrics and objectives

const std::vector<NamedValue<TuneMetric>>& tune_metrics() {
  static const std::vector<NamedValue<TuneMetric>> table = {
      {TuneMetric::PctComplete, {"pct_complete"}, "% tasks complete (maximised; undefined with no tasks)"},
      {TuneMetric::UtilityAchieved, {"utility_achieved"}, "mean (1/p)/max(dist,1) over completed tasks; 0 if none (maximised)"},
      {TuneMetric::Fairness, {"fairness"}, "fairness in [0,1], docs/model.md#fairness (maximised; undefined with no tasks)"},
      {TuneMetric::DistancePerTask, {"distance_per_task"}, "distance per completed task (minimised; undefined if none)"},
      {TuneMetric::Communications, {"communications"}, "total message deliveries (minimised)"},
      {TuneMetric::Reactivity, {"reactivity"}, "mean cycles from appearance to start (minimised; undefined if none)"},
  };
  return table;
}

TuneMetric parse_tune_metric(std::string_view name) {
  try {
    return lookup_name(tune_metrics(), name, "metric");
  } catch (const Error& e) {
    throw Error(std::string("--objective: ") + e.what());
  }
}

std::string_view to_string(TuneMetric m) { return name_of(tune_metrics(), m); }

bool maximized(TuneMetric m) {
  return m == TuneMetric::PctComplete || m == TuneMetric::UtilityAchieved || m == TuneMetric::Fairness;
}

bool ObjectiveSpec::maximize() const { return terms.size() == 1 ? maximized(terms.front().metric) : true; }

namespace {

std::optional<double> metric_value(TuneMetric m, const Metrics& r) {
  switch (m) {
    case TuneMetric::PctComplete: return r.pct_complete;
    case TuneMetric::UtilityAchieved: return r.utility_achieved.value_or(0.0);
    case TuneMetric::Fairness: return r.fairness;
    case TuneMetric::DistancePerTask: return r.distance_per_task;
    case TuneMetric::Communications: return static_cast<double>(r.messages);
    case TuneMetric::Reactivity: return r.reactivity;
  }
  return std::nullopt;
}

}  // namespace

std::optional<double> ObjectiveSpec::score(const Metrics& m) const {
  if (terms.size() == 1) {
    const auto v = metric_value(terms.front().metric, m);
    if (!v) return std::nullopt;
    return terms.front().weight * *v;
  }
  double j = 0.0;
  for (const Term& t : terms) {
    const auto v = metric_value(t.metric, m);
    if (!v) return std::nullopt;
    j += t.weight * (maximized(t.metric) ? *v : -*v);
  }
  return j;
}

std::string ObjectiveSpec::text() const {
  if (terms.size() == 1 && terms.front().weight == 1.0) return std::string(to_string(terms.front().metric));
  std::string s;
  for (const Term& t : terms) s += (s.empty() ? "" : ",") + std::string(to_string(t.metric)) + ":" + number_17g(t.weight);
  return s;
}

void ObjectiveSpec::validate() const {
  if (terms.empty()) throw Error("--objective: no metric given");
  for (const Term& t : terms) {
    if (!std::isfinite(t.weight) || t.weight == 0.0) throw Error("--objective: each weight must be finite and non-zero");
  }
  if (terms.size() == 1 && !(terms.front().weight > 0.0)) {
    throw Error("--objective: a single metric takes a positive weight (its sense is the metric's own)");
  }
}

ObjectiveSpec parse_objective(std::string_view text) {
  ObjectiveSpec spec;
  spec.terms.clear();
  std::string s(text);
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    ObjectiveSpec::Term t;
    const std::size_t colon = item.find(':');
    t.metric = parse_tune_metric(item.substr(0, colon));
    if (colon != std::string::npos) {
      const std::string w = item.substr(colon + 1);
      char* end = nullptr;
      t.weight = std::strtod(w.c_str(), &end);
      if (w.empty() || end != w.c_str() + w.size()) {
        throw Error("--objective: '" + w + "' in '" + s + "' is not a number (form: metric:weight,...)");
      }
    }
    spec.terms.push_back(t);
  }
  spec.validate();
  return spec;
}

// ---------------------------------------------------------------------------------------------
// pools

std::string_view to_string(PoolKind k) {
  switch (k) {
    case PoolKind::Train: return "train";
    case PoolKind::Validation: return "validation";
    case PoolKind::Test: return "test";
  }
  return "?";
}

void PoolSpec::validate() const {
  if (families.empty()) throw Error("tune: --family lists no family");
  if (task_counts.empty() || robot_counts.empty()) throw Error("tune: --tasks and --robots must list counts");
  for (int c : task_counts) {
    if (c < 1) throw Error("tune: --tasks counts must be >= 1");
  }
  for (int c : robot_counts) {
    if (c < 1) throw Error("tune: --robots counts must be >= 1");
  }
}

std::vector<PoolEntry> make_pool(const PoolSpec& spec, PoolKind kind, int size, std::uint64_t seed,
                                 std::uint64_t stream) {
  spec.validate();
  const std::uint64_t tag = seed_streams::kPool + static_cast<std::uint64_t>(kind);
  const std::uint64_t base = derive_seed(seed, {tag, stream});
  const std::size_t nf = spec.families.size();
  const std::size_t ns = spec.task_counts.size() * spec.robot_counts.size();
  std::vector<PoolEntry> pool;
  pool.reserve(static_cast<std::size_t>(std::max(size, 0)));
  for (int i = 0; i < size; ++i) {
    const auto u = static_cast<std::size_t>(i);
    const std::size_t set = (u / nf) % ns;
    PoolEntry e;
    e.key.family = spec.families[u % nf];
    e.key.tasks = spec.task_counts[set / spec.robot_counts.size()];
    e.key.robots = spec.robot_counts[set % spec.robot_counts.size()];
    e.key.index = static_cast<int>(u / (nf * ns));
    e.scenario_seed = scenario_seed(e.key, base);
    e.run_seed = seed_streams::run_seed(e.scenario_seed);  // as the benchmark harness
    pool.push_back(e);
  }
  return pool;
}

// ---------------------------------------------------------------------------------------------
// evaluators

std::optional<double> evaluate_one(const Scenario& scenario, const CapabilityData& data, const SimOptions& base,
                                   AllocatorKind allocator, const TunedSetting& setting,
                                   const ObjectiveSpec& objective, std::uint64_t run_seed, Metrics* metrics) {
  SimOptions o = base;
  o.utility = setting.utility;
  o.cnp_auction_period = setting.cnp_period;
  const RunResult r = run(scenario, data, allocator, o, run_seed);
  if (metrics) *metrics = r.metrics;
  return objective.score(r.metrics);
}

SimPoolEvaluator::SimPoolEvaluator(const CapabilityData& data, SimOptions base, AllocatorKind allocator,
                                   ObjectiveSpec objective, int threads)
    : data_(&data), base_(std::move(base)), allocator_(allocator), objective_(std::move(objective)), threads_(threads) {
  base_.validate();
  objective_.validate();
}

std::vector<std::optional<double>> SimPoolEvaluator::scores(const TunedSetting& setting,
                                                            const std::vector<PoolEntry>& pool) {
  std::vector<std::optional<double>> out(pool.size());
  // every result lands at its own index, so the number of threads does not change it
  parallel_for(pool.size(), threads_, [&](std::size_t i) {
    const Scenario s = generate_scenario_from_seed(pool[i].key, pool[i].scenario_seed, *data_);
    out[i] = evaluate_one(s, *data_, base_, allocator_, setting, objective_, pool[i].run_seed);
    count_scored();
  });
  return out;
}

std::vector<std::optional<double>> FunctionPoolEvaluator::scores(const TunedSetting& setting,
                                                                 const std::vector<PoolEntry>& pool) {
  std::vector<std::optional<double>> out;
  out.reserve(pool.size());
  for (const PoolEntry& e : pool) {
    out.push_back(f_(setting, e));
    count_scored();
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// options

void TuneOptions::validate() const {
  space.validate();
  objective.validate();
  search.validate();
  pools.validate();
  if (space.dimension() == 0) throw Error("tune: every parameter is fixed; free at least one (--free)");
  if (space.encoding == SimplexEncoding::Equality && search.algorithm != Algorithm::Cobyla) {
    throw Error("tune: --simplex equality needs --algorithm cobyla (the others take stick-breaking)");
  }
  if (train < 1) throw Error("tune: --train must be >= 1 scenario");
  if (validation < 1) throw Error("tune: --validation must be >= 1 scenario");
  if (test < 2) throw Error("tune: --test must be >= 2 scenarios");
  if (candidates < 1) throw Error("tune: --candidates must be >= 1");
  if (repeat < 1) throw Error("tune: --repeat must be >= 1");
  if (bootstrap < 100) throw Error("tune: --bootstrap must be >= 100 resamples");
  if (out_dir.empty()) throw Error("tune: --out is empty");
}

namespace {

using Clock = std::chrono::steady_clock;

std::string fingerprint_text(const TuneOptions& o) {
  std::ostringstream s;
  s << "dta tune 1\nobjective " << o.objective.text() << "\nalgorithm " << to_string(o.search.algorithm) << " local "
    << to_string(o.search.local) << " share " << (o.search.global_share ? number_17g(*o.search.global_share) : "none")
    << " budget " << o.search.budget << "\nseed " << o.seed << "\npools " << o.train << " " << o.validation << " "
    << o.test << " candidates " << o.candidates << " random " << o.random_reference << " repeat " << o.repeat
    << "\nfamilies";
  for (const auto& f : o.pools.families) s << " " << f.name() << "@" << number_17g(f.area.width) << "x" << number_17g(f.area.height);
  s << "\ntasks";
  for (int c : o.pools.task_counts) s << " " << c;
  s << "\nrobots";
  for (int c : o.pools.robot_counts) s << " " << c;
  s << "\nbase " << describe(o.space.base) << " exact " << number_17g(o.space.base.utility.weights.proximity) << " "
    << number_17g(o.space.base.utility.weights.priority) << " " << number_17g(o.space.base.utility.weights.suitability) << " "
    << number_17g(o.space.base.utility.weights.rarity) << " proximity " << to_string(o.space.base.utility.proximity)
    << "\nfree";
  for (std::size_t i = 0; i < o.space.free.size(); ++i) {
    if (o.space.free[i]) s << " " << to_string(static_cast<TunedParam>(i));
  }
  s << "\nfloor " << number_17g(o.space.weight_floor) << " m " << number_17g(o.space.m_bounds.lo) << ":"
    << number_17g(o.space.m_bounds.hi) << " s " << number_17g(o.space.s_bounds.lo) << ":" << number_17g(o.space.s_bounds.hi)
    << " d_max " << number_17g(o.space.d_max_bounds.lo) << ":" << number_17g(o.space.d_max_bounds.hi) << " cnp "
    << number_17g(o.space.cnp_period_bounds.lo) << ":" << number_17g(o.space.cnp_period_bounds.hi) << " simplex "
    << (o.space.encoding == SimplexEncoding::StickBreaking ? "stick" : "equality") << "\nbootstrap " << o.bootstrap
    << "\n" << o.settings_text << "\n";
  return s.str();
}

std::vector<std::string> split_csv(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : line) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

// The evaluation log (model/results_log.h, cut at the first bad line). Row k answers the k-th
// evaluation of a replayed run; its key (phase, label, variables, setting) must match what the
// search asks for.
class EvaluationLog {
 public:
  EvaluationLog(const std::string& path, const std::vector<std::string>& variable_names)
      : nvars_(variable_names.size()), log_(path, header(variable_names), ResultsLog::BadLine::CutHere,
                                            [this](std::string_view row, int) { return read_row(row); },
                                            [&path](std::string_view) {
                                              return path + ": the log's columns differ from this command's (use a fresh --out)";
                                            }) {}

  std::size_t size() const { return rows_.size(); }
  std::size_t variables() const { return nvars_; }

  // the key of a row: everything but objective, undefined, seconds and check
  static std::string key(std::size_t nvars, int index, const std::string& phase, const std::string& label, const std::vector<double>& x,
                         const TunedSetting& t) {
    std::string k = std::to_string(index) + "," + phase + "," + label;
    // references have no search variables: empty fields
    for (std::size_t i = 0; i < nvars; ++i) k += "," + (i < x.size() ? number_17g(x[i]) : std::string());
    const UtilityParams& u = t.utility;
    for (double v : {u.weights.proximity, u.weights.priority, u.weights.suitability, u.weights.rarity, u.sigmoid_m,
                     u.sigmoid_s, u.d_max}) {
      k += "," + number_17g(v);
    }
    return k + "," + std::to_string(t.cnp_period);
  }

  // the logged (objective, undefined) of row `index` if present; throws if its key differs
  std::optional<std::pair<double, int>> lookup(int index, const std::string& k) const {
    const auto i = static_cast<std::size_t>(index);
    if (i >= rows_.size()) return std::nullopt;
    if (rows_[i].key != k) {
      throw Error(log_.path() + ": row " + std::to_string(index + 2) +
                  " does not match the evaluation the search asks for; the log belongs to another command "
                  "(use a fresh --out)");
    }
    return std::make_pair(rows_[i].objective, rows_[i].undefined);
  }

  void append(const std::string& k, double objective, int undefined, double seconds) {
    char sec[32];
    std::snprintf(sec, sizeof sec, "%.3f", seconds);
    log_.append(k + "," + number_17g(objective) + "," + std::to_string(undefined) + "," + sec);
    rows_.push_back({k, objective, undefined});
  }

 private:
  struct Row {
    std::string key;
    double objective = 0.0;
    int undefined = 0;
  };

  static std::string header(const std::vector<std::string>& variable_names) {
    std::string h = "eval,phase,label";
    for (const auto& n : variable_names) h += ",x_" + n;  // the search variables
    return h + ",w_d,w_p,w_s,w_r,m,s,d_max,cnp_period,objective,undefined,seconds,check";
  }

  // keeps a row read back from the log if it is the next one in order and whole
  bool read_row(std::string_view row) {
    const std::vector<std::string> f = split_csv(std::string(row));
    // key fields: 3 + nvars + 8, then objective, undefined, seconds
    const std::size_t nkey = 3 + nvars_ + 8;
    if (f.size() != nkey + 3 || f[0] != std::to_string(rows_.size())) return false;
    std::string k = f[0];
    for (std::size_t i = 1; i < nkey; ++i) k += "," + f[i];
    rows_.push_back({k, std::strtod(f[nkey].c_str(), nullptr), std::atoi(f[nkey + 1].c_str())});
    return true;
  }

  std::size_t nvars_;
  std::vector<Row> rows_;  // declared before log_: filled while log_ is opened
  ResultsLog log_;
};

struct PoolMean {
  double mean = 0.0;
  int undefined = 0;
};

// the mean of the defined scores; with none defined, a value worse than any real one
PoolMean pool_mean(const std::vector<std::optional<double>>& scores, bool maximize) {
  PoolMean m;
  double sum = 0.0;
  int defined = 0;
  for (const auto& s : scores) {
    if (s) {
      sum += *s;
      ++defined;
    } else {
      ++m.undefined;
    }
  }
  m.mean = defined > 0 ? sum / defined : (maximize ? -1e12 : 1e12);
  return m;
}

// one repeat's logged evaluations
class Session {
 public:
  Session(EvaluationLog& log, PoolEvaluator& ev, bool maximize, ProgressMeter* progress)
      : log_(log), ev_(ev), maximize_(maximize), progress_(progress) {}

  Evaluation evaluate(const std::string& phase, const std::string& label, const std::vector<double>& x,
                      const TunedSetting& setting, const std::vector<PoolEntry>& pool) {
    Evaluation e;
    e.index = next_++;
    e.phase = phase;
    e.label = label;
    e.x = x;
    e.setting = setting;
    const std::string k = EvaluationLog::key(log_.variables(), e.index, phase, label, x, setting);
    if (auto hit = log_.lookup(e.index, k)) {
      e.objective = hit->first;
      e.undefined = hit->second;
      e.replayed = true;
      ++replayed_;
      if (progress_) progress_->skip(pool.size());
    } else {
      const auto t0 = Clock::now();
      const PoolMean m = pool_mean(ev_.scores(setting, pool), maximize_);
      e.objective = m.mean;
      e.undefined = m.undefined;
      log_.append(k, m.mean, m.undefined, std::chrono::duration<double>(Clock::now() - t0).count());
    }
    return e;
  }
  int count() const { return next_; }
  int replayed() const { return replayed_; }

 private:
  EvaluationLog& log_;
  PoolEvaluator& ev_;
  bool maximize_;
  ProgressMeter* progress_;
  int next_ = 0;
  int replayed_ = 0;
};

bool better(double a, double b, bool maximize) { return maximize ? a > b : a < b; }

nlohmann::json setting_json(const TunedSetting& t) {
  const UtilityParams& u = t.utility;
  return {{"w_d", u.weights.proximity}, {"w_p", u.weights.priority}, {"w_s", u.weights.suitability},
          {"w_r", u.weights.rarity},    {"m", u.sigmoid_m},           {"s", u.sigmoid_s},
          {"d_max", u.d_max},           {"cnp_period", t.cnp_period}};
}

nlohmann::json comparison_json(const PairedComparison& c, std::size_t undefined) {
  return {{"pairs", c.n},
          {"pairs_dropped_undefined", undefined},
          {"mean_tuned", c.mean_tuned},
          {"mean_default", c.mean_default},
          {"mean_difference", c.mean},
          {"sd_difference", c.sd},
          {"t_ci95", {c.t_ci.low, c.t_ci.high}},
          {"bootstrap_ci95", {c.bootstrap_ci.low, c.bootstrap_ci.high}},
          {"wilcoxon_p", c.wilcoxon.p_value},
          {"wilcoxon_z", c.wilcoxon.z},
          {"wilcoxon_nonzero", c.wilcoxon.nonzero},
          {"share_tuned_not_worse", c.share_not_worse}};
}

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

double median_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

TuneReport run_tuning(const TuneOptions& o, PoolEvaluator& evaluator) {
  o.validate();
  const auto t_start = Clock::now();
  namespace fs = std::filesystem;
  make_output_folder(o.out_dir);

  // the command's fingerprint: a folder holds one command's run
  const std::string fp_text = fingerprint_text(o);
  const std::string fp_path = (fs::path(o.out_dir) / "fingerprint.txt").string();
  if (fs::exists(fp_path)) {
    if (read_file_text(fp_path) != fp_text) {
      throw Error(o.out_dir + " holds a tuning run of a different command (see its fingerprint.txt); use a fresh --out");
    }
  } else {
    write_file_atomically(fp_path, fp_text);
  }

  const bool maximize = o.objective.maximize();
  const std::vector<PoolEntry> validation = make_pool(o.pools, PoolKind::Validation, o.validation, o.seed);
  const std::vector<PoolEntry> test = make_pool(o.pools, PoolKind::Test, o.test, o.seed);
  // the pools differ by seed derivation; check no scenario is shared all the same
  std::set<std::uint64_t> held;
  for (const auto& e : validation) held.insert(e.scenario_seed);
  for (const auto& e : test) {
    if (held.count(e.scenario_seed)) throw Error("tune: the validation and test pools share a scenario seed");
  }

  // the progress meter counts scenario runs: at first every one the tuning can make, less the
  // unspent budget of a search that stops early and the candidates it does not find
  ProgressMeter* const progress = o.progress;
  auto plan_fewer = [&](std::size_t runs) {
    if (progress) progress->set_total(progress->total() - std::min(runs, progress->total()));
  };
  struct ProgressHook {  // the evaluator counts for this call only
    PoolEvaluator& evaluator;
    ~ProgressHook() { evaluator.set_progress(nullptr); }
  };
  const ProgressHook hook{evaluator};
  if (progress) {
    std::size_t references = 1;
    for (const NamedWeights& nw : study_weight_sets()) {
      TunedSetting t = o.space.base;
      t.utility.weights = nw.weights;
      if (!(t == o.space.base)) ++references;
    }
    const auto budget = static_cast<std::size_t>(o.search.budget);
    const std::size_t on_train = references + budget + (o.random_reference ? budget : 0);
    const std::size_t on_validation = 1 + static_cast<std::size_t>(o.candidates) + (o.random_reference ? 1 : 0);
    // each repeat scores its pick on the test pool; the default's test scores are shared
    const std::size_t per_repeat = static_cast<std::size_t>(o.train) * on_train + validation.size() * on_validation + test.size();
    progress->set_total(static_cast<std::size_t>(o.repeat) * per_repeat + test.size());
    evaluator.set_progress(progress);
  }

  TuneReport report;
  std::optional<std::vector<std::optional<double>>> test_default;  // shared by the repeats
  double test_seconds = 0.0;

  for (int r = 0; r < o.repeat; ++r) {
    RepeatResult rr;
    rr.search_seed = r == 0 ? o.seed : derive_seed(o.seed, {seed_streams::kRepeat, static_cast<std::uint64_t>(r)});
    const std::vector<PoolEntry> train =
        make_pool(o.pools, PoolKind::Train, o.train, o.seed, static_cast<std::uint64_t>(r));
    for (const auto& e : train) {
      if (held.count(e.scenario_seed)) throw Error("tune: the training pool shares a scenario with validation/test");
    }
    const std::string log_name = o.repeat == 1 ? "evaluations.csv" : "evaluations-r" + std::to_string(r) + ".csv";
    EvaluationLog log((fs::path(o.out_dir) / log_name).string(), o.space.variable_names());
    Session session(log, evaluator, maximize, progress);

    // references on train: the default and the study's five weight sets
    const TunedSetting base = o.space.base;
    const Evaluation def = session.evaluate("reference", "default", {}, base, train);
    rr.references.push_back(def);
    for (const NamedWeights& nw : study_weight_sets()) {
      TunedSetting t = base;
      t.utility.weights = nw.weights;
      if (t == base) continue;
      rr.references.push_back(session.evaluate("reference", nw.name, {}, t, train));
    }
    rr.reference_evaluations = session.count();
    rr.train_default = def.objective;

    // the search on train
    SearchProblem problem;
    problem.lower = o.space.lower();
    problem.upper = o.space.upper();
    problem.x0 = o.space.encode(base);
    problem.step = o.space.initial_steps();
    problem.maximize = maximize;
    std::vector<Evaluation> history;
    std::string phase = "search";
    problem.objective = [&](const std::vector<double>& x) {
      history.push_back(session.evaluate(phase, "", x, o.space.decode(x), train));
      return history.back().objective;
    };
    if (o.space.encoding == SimplexEncoding::Equality) {
      problem.equality = [&](const std::vector<double>& x) { return o.space.equality_residual(x); };
    }
    SearchOptions so = o.search;
    so.seed = rr.search_seed;
    const SearchResult sr = search(problem, so);
    rr.termination = sr.termination;
    rr.restarts = sr.restarts;
    rr.search_evaluations = sr.evaluations;
    plan_fewer(train.size() * static_cast<std::size_t>(std::max(0, o.search.budget - sr.evaluations)));
    const std::vector<Evaluation> search_history = history;

    // the random search with the same budget, a reference
    std::optional<Evaluation> random_best;
    if (o.random_reference) {
      history.clear();
      phase = "random";
      SearchOptions ro = so;
      ro.algorithm = Algorithm::Random;
      ro.global_share.reset();
      SearchProblem rp = problem;
      rp.equality = nullptr;
      const SearchResult rs = search(rp, ro);
      rr.random_evaluations = rs.evaluations;
      plan_fewer(train.size() * static_cast<std::size_t>(std::max(0, o.search.budget - rs.evaluations)));
      rr.best_random_train = rs.best_value;
      for (const Evaluation& e : history) {
        if (!random_best || better(e.objective, random_best->objective, maximize)) random_best = e;
      }
    }

    // validation: the best distinct search points (ties: the earlier), then the default
    std::vector<const Evaluation*> ranked;
    for (const Evaluation& e : search_history) ranked.push_back(&e);
    std::stable_sort(ranked.begin(), ranked.end(),
                     [&](const Evaluation* a, const Evaluation* b) { return better(a->objective, b->objective, maximize); });
    rr.best_search_train = ranked.front()->objective;
    std::vector<const Evaluation*> picks;
    for (const Evaluation* e : ranked) {
      if (static_cast<int>(picks.size()) >= o.candidates) break;
      bool seen = false;
      for (const Evaluation* p : picks) seen = seen || p->setting == e->setting;
      if (!seen) picks.push_back(e);
    }
    plan_fewer(validation.size() * (static_cast<std::size_t>(o.candidates) - picks.size()));
    const int before_validation = session.count();
    const Evaluation val_default = session.evaluate("validation", "default", {}, base, validation);
    rr.validation_default = val_default.objective;
    std::optional<Evaluation> best_val;
    const Evaluation* best_train = nullptr;
    for (std::size_t i = 0; i < picks.size(); ++i) {
      const Evaluation v =
          session.evaluate("validation", "candidate " + std::to_string(i + 1), picks[i]->x, picks[i]->setting, validation);
      if (!best_val || better(v.objective, best_val->objective, maximize)) {
        best_val = v;
        best_train = picks[i];
      }
    }
    if (random_best) {
      rr.validation_random =
          session.evaluate("validation", "random best", random_best->x, random_best->setting, validation).objective;
    }
    rr.validation_evaluations = session.count() - before_validation;
    rr.picked = best_val->setting;
    rr.picked_from = "search";
    rr.validation_picked = best_val->objective;
    rr.train_picked = best_train->objective;
    rr.replayed = session.replayed();
    report.evaluations += session.count();

    // the test pool, scored once: picked against the default, paired by scenario
    const auto t_test = Clock::now();
    if (!test_default) test_default = evaluator.scores(base, test);
    const std::vector<std::optional<double>> test_picked = evaluator.scores(rr.picked, test);
    test_seconds += std::chrono::duration<double>(Clock::now() - t_test).count();
    std::vector<double> a, b;
    for (std::size_t i = 0; i < test.size(); ++i) {
      if ((*test_default)[i] && test_picked[i]) {
        a.push_back(*test_picked[i]);
        b.push_back(*(*test_default)[i]);
      } else {
        ++rr.test_undefined;
      }
    }
    if (a.size() < 2) throw Error("tune: fewer than 2 test scenarios have the objective defined for both settings");
    rr.test = compare_paired(a, b, o.bootstrap, derive_seed(o.seed, {seed_streams::kBootstrap, static_cast<std::uint64_t>(r)}));
    report.repeats.push_back(std::move(rr));
  }

  std::vector<double> gains;
  for (const auto& rr : report.repeats) gains.push_back(rr.test.mean);
  report.gain_median = median_of(gains);
  report.gain_min = *std::min_element(gains.begin(), gains.end());
  report.gain_max = *std::max_element(gains.begin(), gains.end());

  // result.json: everything but timings, so a resumed run writes the same bytes
  nlohmann::json j;
  j["objective"] = o.objective.text();
  j["sense"] = maximize ? "maximise" : "minimise";
  j["algorithm"] = std::string(to_string(o.search.algorithm));
  if (o.search.algorithm == Algorithm::Mlsl || o.search.global_share) j["local_algorithm"] = std::string(to_string(o.search.local));
  if (o.search.global_share) j["global_share"] = *o.search.global_share;
  j["budget"] = o.search.budget;
  j["seed"] = o.seed;
  j["pools"] = {{"train", o.train}, {"validation", o.validation}, {"test", o.test}};
  j["families"] = nlohmann::json::array();
  for (const auto& f : o.pools.families) j["families"].push_back(f.name());
  j["task_counts"] = o.pools.task_counts;
  j["robot_counts"] = o.pools.robot_counts;
  j["default"] = setting_json(o.space.base);
  j["free"] = nlohmann::json::array();
  for (std::size_t i = 0; i < o.space.free.size(); ++i) {
    if (o.space.free[i]) j["free"].push_back(std::string(to_string(static_cast<TunedParam>(i))));
  }
  j["repeats"] = nlohmann::json::array();
  for (const auto& rr : report.repeats) {
    nlohmann::json x;
    x["search_seed"] = rr.search_seed;
    x["termination"] = rr.termination;
    x["restarts"] = rr.restarts;
    x["evaluations"] = {{"reference", rr.reference_evaluations},
                        {"search", rr.search_evaluations},
                        {"random", rr.random_evaluations},
                        {"validation", rr.validation_evaluations}};
    x["picked"] = setting_json(rr.picked);
    x["train"] = {{"default", rr.train_default}, {"picked", rr.train_picked}, {"best_search", rr.best_search_train}};
    if (o.random_reference) x["train"]["best_random"] = rr.best_random_train;
    x["train"]["gain"] = rr.train_picked - rr.train_default;
    x["validation"] = {{"default", rr.validation_default},
                       {"picked", rr.validation_picked},
                       {"gain", rr.validation_picked - rr.validation_default}};
    if (rr.validation_random) x["validation"]["random_best"] = *rr.validation_random;
    x["references_train"] = nlohmann::json::array();
    for (const auto& e : rr.references) x["references_train"].push_back({{"name", e.label}, {"objective", e.objective}});
    x["test"] = comparison_json(rr.test, rr.test_undefined);
    j["repeats"].push_back(x);
  }
  j["gain_over_repeats"] = {{"median", report.gain_median}, {"min", report.gain_min}, {"max", report.gain_max}};
  j["wilcoxon_note"] = "normal approximation with tie correction, zeros dropped, continuity correction";
  report.json = j.dump(2) + "\n";

  // report.md
  std::ostringstream md;
  md << "# dta tune: " << o.objective.text() << " (" << (maximize ? "maximised" : "minimised") << ")\n\n";
  md << "Algorithm " << to_string(o.search.algorithm);
  if (o.search.algorithm == Algorithm::Mlsl || o.search.global_share) md << " with local " << to_string(o.search.local);
  md << ", budget " << o.search.budget << " evaluations, seed " << o.seed << ". Families:";
  for (const auto& f : o.pools.families) md << " " << f.name();
  md << ". Pools (disjoint): train " << o.train << ", validation " << o.validation << ", test " << o.test
     << " scenarios.\n\n";
  md << "Default: " << describe(o.space.base) << "\n\n";
  for (std::size_t r = 0; r < report.repeats.size(); ++r) {
    const RepeatResult& rr = report.repeats[r];
    const PairedComparison& c = rr.test;
    md << "## Repeat " << r << " (search seed " << rr.search_seed << ")\n\n";
    md << "Picked: " << describe(rr.picked) << "\n\n";
    md << "Evaluations: " << rr.reference_evaluations << " reference, " << rr.search_evaluations << " search ("
       << rr.termination << (rr.restarts ? ", " + std::to_string(rr.restarts) + " restarts" : std::string()) << "), " << rr.random_evaluations << " random, " << rr.validation_evaluations
       << " validation.\n\n";
    md << "| pool | default | picked | picked - default |\n|---|---|---|---|\n";
    md << "| train | " << fmt("%.4f", rr.train_default) << " | " << fmt("%.4f", rr.train_picked) << " | "
       << fmt("%+.4f", rr.train_picked - rr.train_default) << " |\n";
    md << "| validation | " << fmt("%.4f", rr.validation_default) << " | " << fmt("%.4f", rr.validation_picked) << " | "
       << fmt("%+.4f", rr.validation_picked - rr.validation_default) << " |\n";
    if (rr.validation_random) {
      md << "| validation, random search's best | " << fmt("%.4f", rr.validation_default) << " | "
         << fmt("%.4f", *rr.validation_random) << " | " << fmt("%+.4f", *rr.validation_random - rr.validation_default)
         << " |\n";
    }
    md << "| test | " << fmt("%.4f", c.mean_default) << " | " << fmt("%.4f", c.mean_tuned) << " | "
       << fmt("%+.4f", c.mean) << " |\n\n";
    md << "Test pool, paired per scenario (" << c.n << " pairs";
    if (rr.test_undefined) md << ", " << rr.test_undefined << " dropped as undefined";
    md << "): mean difference " << fmt("%+.4f", c.mean) << ", 95% CI paired t [" << fmt("%.4f", c.t_ci.low) << ", "
       << fmt("%.4f", c.t_ci.high) << "], bootstrap [" << fmt("%.4f", c.bootstrap_ci.low) << ", "
       << fmt("%.4f", c.bootstrap_ci.high) << "]; Wilcoxon signed-rank p = " << fmt("%.3g", c.wilcoxon.p_value)
       << " (normal approximation, " << c.wilcoxon.nonzero << " non-zero differences); tuned >= default on "
       << fmt("%.1f", 100.0 * c.share_not_worse) << "% of scenarios.\n\n";
    md << "Training-pool references:\n\n| setting | J (train) |\n|---|---|\n";
    for (const auto& e : rr.references) md << "| " << e.label << " | " << fmt("%.4f", e.objective) << " |\n";
    md << "| best of search | " << fmt("%.4f", rr.best_search_train) << " |\n";
    if (o.random_reference) md << "| best of random search (same budget) | " << fmt("%.4f", rr.best_random_train) << " |\n";
    md << "\n";
  }
  if (o.repeat > 1) {
    md << "## Over " << o.repeat << " repeats\n\nTest gain (picked - default): median " << fmt("%+.4f", report.gain_median)
       << ", min " << fmt("%+.4f", report.gain_min) << ", max " << fmt("%+.4f", report.gain_max) << ".\n";
  }
  report.markdown = md.str();

  write_file_atomically((fs::path(o.out_dir) / "result.json").string(), report.json);
  write_file_atomically((fs::path(o.out_dir) / "report.md").string(), report.markdown);
  report.wall_seconds = std::chrono::duration<double>(Clock::now() - t_start).count();
  nlohmann::json tj = {{"wall_seconds", report.wall_seconds}, {"test_seconds", test_seconds},
                       {"evaluations", report.evaluations}};
  int replayed = 0;
  for (const auto& rr : report.repeats) replayed += rr.replayed;
  tj["replayed_from_log"] = replayed;
  write_file_atomically((fs::path(o.out_dir) / "timing.json").string(), tj.dump(2) + "\n");
  return report;
}

}  // namespace dta
