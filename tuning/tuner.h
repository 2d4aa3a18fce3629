// A tuning run: search the utility parameters on a fixed training pool of scenarios
// (common random numbers, so the objective is deterministic), re-score the best few
// candidates on a validation pool, pick one, and score it once on a test pool against the
// default setting with paired statistics. Every evaluation is appended to a CSV log as it
// finishes; a killed run restarted with the same command replays the search, answering the
// evaluations already in the log, and ends with the same outputs.
//
//   dta::TuneOptions o;                       // bobyqa, 200 evaluations, pools 64/500/2000
//   o.out_dir = "tune-out";
//   dta::SimPoolEvaluator sim(data, dta::SimOptions{}, dta::AllocatorKind::Utility, o.objective, threads);
//   dta::TuneReport r = dta::run_tuning(o, sim);
//
// The evaluation order: references (the default, the study's five weight sets), the search,
// the random-search reference with the same budget, the validation re-scoring; all logged.
// The test scores are recomputed on a resume (they are deterministic).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/capability_data.h"
#include "model/generator.h"
#include "model/progress.h"
#include "sim/allocator.h"
#include "sim/run.h"
#include "tuning/paired_stats.h"
#include "tuning/params.h"
#include "tuning/search.h"

namespace dta {

// the metrics of docs/model.md#metrics a tuning run can optimise
enum class TuneMetric : std::uint8_t {
  PctComplete,      // pct_complete: % tasks complete, maximised; undefined with no tasks
  UtilityAchieved,  // utility_achieved: mean (1/p)/max(dist,1), maximised; 0 with no task completed
  Fairness,         // fairness, maximised; undefined with no tasks
  DistancePerTask,  // distance_per_task, minimised; undefined with no task completed
  Communications,   // communications: total deliveries, minimised
  Reactivity,       // reactivity (cycles), minimised; undefined with no task completed
};
const std::vector<NamedValue<TuneMetric>>& tune_metrics();
TuneMetric parse_tune_metric(std::string_view name);
std::string_view to_string(TuneMetric m);
bool maximized(TuneMetric m);

// J = the metric (one term, its own sense), or sum of weight * (+-metric) maximised, where the
// sign is + for maximised metrics and - for minimised ones (several terms)
struct ObjectiveSpec {
  struct Term {
    TuneMetric metric = TuneMetric::PctComplete;
    double weight = 1.0;  // multiplier in the combination
  };
  std::vector<Term> terms = {{TuneMetric::PctComplete, 1.0}};
  bool maximize() const;
  // J of one run; nullopt when a term is undefined for it (no completed task, or no task at all)
  std::optional<double> score(const Metrics& m) const;
  std::string text() const;  // "pct_complete" or "pct_complete:1,communications:0.001"
  void validate() const;
};
// "pct_complete" or "metric:weight,metric:weight,..." (throws dta::Error)
ObjectiveSpec parse_objective(std::string_view text);

// which of the three disjoint pools
enum class PoolKind : std::uint8_t { Train, Validation, Test };
std::string_view to_string(PoolKind k);

// one scenario of a pool and the seed of its run
struct PoolEntry {
  ScenarioKey key;
  std::uint64_t scenario_seed = 0;
  std::uint64_t run_seed = 0;
};

struct PoolSpec {
  std::vector<GeneratorFamily> families;  // cycled through, entry i uses family i % F
  std::vector<int> task_counts = {1, 2, 5, 10, 25, 50, 100};  // the study's sets, cycled
  std::vector<int> robot_counts = {1, 2, 5, 10};
  void validate() const;
};

// The pool: entry i has family i % F, (tasks, robots) set (i / F) % S, index i / (F S), and
// its scenario seed from the pool's base seed derive_seed(seed, {kind tag, stream}), so the
// three pools (and the streams of --repeat) never share a scenario.
std::vector<PoolEntry> make_pool(const PoolSpec& spec, PoolKind kind, int size, std::uint64_t seed,
                                 std::uint64_t stream = 0);

// Scores of one setting on every scenario of a pool (J per scenario, nullopt where undefined).
// Must be a deterministic function of its arguments.
class PoolEvaluator {
 public:
  virtual ~PoolEvaluator() = default;
  virtual std::vector<std::optional<double>> scores(const TunedSetting& setting,
                                                    const std::vector<PoolEntry>& pool) = 0;
  // advance()d once per scenario scored from now on (nullptr: none); run_tuning sets it
  void set_progress(ProgressMeter* meter) { progress_ = meter; }

 protected:
  void count_scored() const {
    if (progress_) progress_->advance();
  }

 private:
  ProgressMeter* progress_ = nullptr;
};

// The simulator, in parallel over the scenarios of a pool (oneTBB, `threads` workers; 0 = all).
class SimPoolEvaluator : public PoolEvaluator {
 public:
  SimPoolEvaluator(const CapabilityData& data, SimOptions base, AllocatorKind allocator, ObjectiveSpec objective,
                   int threads);
  std::vector<std::optional<double>> scores(const TunedSetting& setting, const std::vector<PoolEntry>& pool) override;

 private:
  const CapabilityData* data_;
  SimOptions base_;
  AllocatorKind allocator_;
  ObjectiveSpec objective_;
  int threads_;
};

// A cheap deterministic evaluator for tests: calls f for every entry.
class FunctionPoolEvaluator : public PoolEvaluator {
 public:
  using Function = std::function<std::optional<double>(const TunedSetting&, const PoolEntry&)>;
  explicit FunctionPoolEvaluator(Function f) : f_(std::move(f)) {}
  std::vector<std::optional<double>> scores(const TunedSetting& setting, const std::vector<PoolEntry>& pool) override;

 private:
  Function f_;
};

struct TuneOptions {
  ParamSpace space;                 // what is searched, bounds, the default setting (base)
  ObjectiveSpec objective;          // what is optimised
  SearchOptions search;             // algorithm, budget (evaluations of the search), seed
  PoolSpec pools;                   // families and (tasks, robots) sets of the three pools
  int train = 64;                   // scenarios of the training pool, >= 1
  int validation = 500;             // scenarios of the validation pool, >= 1
  int test = 2000;                  // scenarios of the test pool, >= 2 (default >= 1000)
  int candidates = 5;               // best distinct search points re-scored on validation, >= 1
  bool random_reference = true;     // also run a random search with the same budget
  int repeat = 1;                   // whole tunings with different search seeds and train pools
  int bootstrap = 2000;             // bootstrap resamples, >= 100
  std::uint64_t seed = 1;           // pools, search, bootstrap
  std::string out_dir;              // outputs and the evaluation log (created if missing)
  std::string settings_text;        // extra settings that change results (allocator, config), for the fingerprint
  // counts the scenario runs of the whole tuning (its total set by run_tuning, evaluations
  // answered from the log skipped); nullptr: none. Not part of the fingerprint.
  ProgressMeter* progress = nullptr;
  // throws dta::Error naming the bad field
  void validate() const;
};

// one scored evaluation
struct Evaluation {
  int index = 0;             // order in the log, from 0
  std::string phase;         // reference, search, random, validation
  std::string label;         // reference name, or empty
  std::vector<double> x;     // search variables (empty for references)
  TunedSetting setting;
  double objective = 0.0;    // J averaged over the pool's defined scenarios
  int undefined = 0;         // scenarios where J was undefined
  bool replayed = false;     // answered from the log
};

struct RepeatResult {
  std::uint64_t search_seed = 0;
  std::string termination;
  int restarts = 0;                       // restarts of a local search that converged early
  int search_evaluations = 0;
  int random_evaluations = 0;
  int reference_evaluations = 0;
  int validation_evaluations = 0;
  int replayed = 0;                       // evaluations answered from the log
  TunedSetting picked;                    // the setting picked on validation
  std::string picked_from;                // "search" or a reference's label
  double train_default = 0.0, train_picked = 0.0;       // J on train
  double validation_default = 0.0, validation_picked = 0.0;
  std::optional<double> validation_random;  // the random search's best, re-scored (a reference)
  double best_search_train = 0.0;         // the search's best J on train
  double best_random_train = 0.0;         // the random search's best J on train (if run)
  std::vector<Evaluation> references;     // default and the five weight sets on train
  PairedComparison test;                  // picked - default on the test pool
  std::size_t test_undefined = 0;         // test scenarios dropped (J undefined for either)
};

struct TuneReport {
  std::vector<RepeatResult> repeats;
  // over the repeats: the test gain (mean of picked - default) median, min, max
  double gain_median = 0.0, gain_min = 0.0, gain_max = 0.0;
  std::string json;      // result.json (deterministic: no timings)
  std::string markdown;  // report.md (deterministic)
  double wall_seconds = 0.0;
  int evaluations = 0;   // logged evaluations over all repeats
};

// Runs the tuning, writes DIR/result.json, DIR/report.md, DIR/evaluations*.csv,
// DIR/timing.json. Throws dta::Error if DIR holds a log of a different command.
TuneReport run_tuning(const TuneOptions& options, PoolEvaluator& evaluator);

// J of one setting on one scenario with the simulator (what `dta eval` prints), nullopt if undefined
std::optional<double> evaluate_one(const Scenario& scenario, const CapabilityData& data, const SimOptions& base,
                                   AllocatorKind allocator, const TunedSetting& setting,
                                   const ObjectiveSpec& objective, std::uint64_t run_seed, Metrics* metrics = nullptr);

}  // namespace dta
