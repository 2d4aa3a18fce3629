// The `dta tune` and `dta eval` studies from the values of their flags: the text forms of the
// families, counts, NAME=VALUE settings and NAME=LO:HI bounds become a TuneOptions (or one
// TunedSetting), a --config file gives the base, and the result is printed to a stream.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "model/generator.h"
#include "model/geometry.h"
#include "model/config.h"
#include "sim/allocator.h"
#include "tuning/params.h"
#include "tuning/tuner.h"

namespace dta {

// "ANY,ANY_central,MULTI" -> the families; "_central" (or "-central", either case) puts the
// robots at the centre; empty items are skipped; an empty list is a dta::Error
std::vector<GeneratorFamily> parse_family_list(const std::string& text, Area area);

// "m=200": sets one parameter of `setting`; throws dta::Error naming the --set flag
void apply_setting(TunedSetting& setting, const std::string& assignment);

// "m=0:500": the search bounds of one parameter (not a weight); throws dta::Error naming --bound
void apply_bound(ParamSpace& space, const std::string& text);

// best.cfg of a tuning: the configuration `base` (the --config file, or the defaults) with the
// picked setting in place of its utility parameters and auction period, behind two comment
// lines naming the allocator and the setting. With several repeats, the one whose pick scored
// best on validation (the first of equals). Throws dta::Error when no repeat finished.
std::string picked_config_text(const StudyConfig& base, const TuneReport& report, bool maximize,
                               AllocatorKind allocator);

// the flags of `dta tune`, as given
struct TuneStudyArgs {
  std::string family = "ANY,ANY_central,MULTI";
  std::string tasks = "1,2,5,10,25,50,100";
  std::string robots = "1,2,5,10";
  std::string objective = "pct_complete";
  std::string algorithm = "bobyqa";
  std::string local = "bobyqa";
  std::optional<double> global_share;
  int budget = 200;
  int train = 64;
  int validation = 500;
  int test = 2000;
  int candidates = 5;
  int repeat = 1;
  int bootstrap = 2000;
  std::uint64_t seed = 1;
  int threads = 0;
  std::string out = "tune-out";
  std::string config;
  std::string allocator = "uf";
  std::string free = "weights,m,s";
  std::vector<std::string> bounds;
  std::vector<std::string> sets;
  double weight_floor = 0.0;
  std::string simplex = "stick";
  bool no_random = false;
  bool no_progress = false;  // no progress line, even on a terminal
  bool quiet = false;        // only the summary line: no report, progress or notes
};

// Runs the tuning with the capability data of `data_dir`: the report and a summary line on
// `out`, notes (ignored config keys, a small test pool) on `err`, and a progress line of the
// scenario runs on standard error when it is a terminal. Throws dta::Error on bad input.
void run_tune_study(const TuneStudyArgs& args, const std::string& data_dir, std::ostream& out, std::ostream& err);

// the flags of `dta eval`, as given
struct EvalStudyArgs {
  std::string scenario;  // a scenario file, or empty: generate from the key
  std::string family = "ANY";
  int tasks = 10;
  int robots = 5;
  int index = 0;
  std::uint64_t seed = 1;                 // base seed of the generated scenario
  std::optional<std::uint64_t> run_seed;  // the run's seed (RS, message loss); default from the scenario
  std::vector<std::string> sets;
  bool normalize = false;
  std::string objective = "pct_complete";
  std::string allocator = "uf";
  std::string config;
  bool quiet = false;  // no notes on `err`
};

// One setting on one scenario and seed: the metrics, then the cost to minimise as the last line
// of `out` (irace's target-runner form: -J for a maximised objective, 1e12 when J is undefined,
// which is also noted on `err` unless quiet).
void run_eval_study(const EvalStudyArgs& args, const std::string& data_dir, std::ostream& out, std::ostream& err);

}  // namespace dta
