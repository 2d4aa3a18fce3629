// `dta tune` (search the utility parameters with NLopt, honest train/validation/test report)
// and `dta eval` (one setting, one scenario and seed, the cost last: irace's target-runner form).
#include <iostream>
#include <memory>

#include "app/allocator_flags.h"
#include "app/cli_util.h"
#include "app/commands.h"
#include "tuning/tune_study.h"
#include "tuning/tuner.h"

namespace dta::app {

void add_tune_commands(CLI::App& root, const GlobalOptions& global) {
  auto ta = std::make_shared<TuneStudyArgs>();
  CLI::App* tune = root.add_subcommand(
      "tune", "search the utility weights, m and s (and optionally D_max, the CNP period) with NLopt; "
              "train/validation/test pools; resumable");
  std::string algos;
  for (const auto& e : algorithms()) algos += "\n  " + std::string(e.names.front()) + ": " + std::string(e.description);
  std::string metrics;
  for (const auto& e : tune_metrics()) metrics += "\n  " + std::string(e.names.front()) + ": " + std::string(e.description);
  tune->add_option("--family", ta->family, "families, comma separated: BOMB (or another capability), ANY, MULTI, "
                                            "each optionally with _central")->capture_default_str();
  tune->add_option("--tasks", ta->tasks, "task counts the pools cycle through")->capture_default_str();
  tune->add_option("--robots", ta->robots, "robot counts the pools cycle through")->capture_default_str();
  tune->add_option("--objective", ta->objective, "a metric, or metric:weight,... (a maximised combination with "
                                                  "minimised metrics negated)" + metrics)->capture_default_str();
  tune->add_option("--algorithm", ta->algorithm, "search algorithm:" + algos)->capture_default_str();
  tune->add_option("--local", ta->local, "mlsl's local algorithm and the schedule's second stage")->capture_default_str();
  tune->add_option("--global-share", ta->global_share,
                   "global-then-local schedule: this share of the budget for the global --algorithm, the rest "
                   "for --local from its best point");
  tune->add_option("--budget", ta->budget, "evaluations of the search (each on the whole training pool)")
      ->capture_default_str()->check(CLI::Range(1, 10000000));
  tune->add_option("--train", ta->train, "scenarios of the training pool")->capture_default_str()->check(CLI::Range(1, 10000000));
  tune->add_option("--validation", ta->validation, "scenarios of the validation pool")->capture_default_str()->check(CLI::Range(1, 10000000));
  tune->add_option("--test", ta->test, "scenarios of the test pool (>= 1000 recommended)")->capture_default_str()->check(CLI::Range(2, 10000000));
  tune->add_option("--candidates", ta->candidates, "best distinct search points re-scored on validation")->capture_default_str()->check(CLI::Range(1, 1000));
  tune->add_option("--repeat", ta->repeat, "whole tunings with K search seeds and training pools")->capture_default_str()->check(CLI::Range(1, 1000));
  tune->add_option("--bootstrap", ta->bootstrap, "bootstrap resamples")->capture_default_str()->check(CLI::Range(100, 10000000));
  tune->add_option("--seed", ta->seed, "seed of the pools, the search and the bootstrap")->capture_default_str();
  tune->add_option("--threads", ta->threads, "worker threads (default: one per core)")->check(CLI::Range(0, 4096));
  tune->add_option("--out", ta->out, "output folder; rerun the same command to resume")->capture_default_str();
  tune->add_option("--config", ta->config, "a study configuration file (base weights, ranges, cycles, area)")->check(CLI::ExistingFile);
  tune->add_option("--allocator", ta->allocator, "the allocator whose results are optimised:" + allocators_help())->capture_default_str();
  tune->add_option("--free", ta->free, "free parameters: weights (all four) or w_d,w_p,w_s,w_r, m, s, d_max, cnp_period; "
                                        "the others stay fixed at the base")->capture_default_str();
  tune->add_option("--bound", ta->bounds, "NAME=LO:HI for m (0:500), s (10:1000), d_max (100:1000), cnp_period (1:50)");
  tune->add_option("--set", ta->sets, "NAME=VALUE: base (and fixed) value of a parameter, e.g. m=200");
  tune->add_option("--weight-floor", ta->weight_floor, "every free weight >= this")->capture_default_str();
  tune->add_option("--simplex", ta->simplex, "weights encoding: stick (stick-breaking, any algorithm) or equality "
                                              "(cobyla with an equality constraint)")->capture_default_str();
  tune->add_flag("--no-random-reference", ta->no_random, "skip the random search with the same budget");
  tune->add_flag("--no-progress", ta->no_progress,
                 "no progress line of the scenario runs (shown on standard error when it is a terminal)");
  tune->add_flag("--quiet", ta->quiet, "print only the final line: no report (it is in OUT/report.md), progress or notes");
  tune->callback([ta, &global] { run_tune_study(*ta, data_dir(global), std::cout, std::cerr); });

  auto ea = std::make_shared<EvalStudyArgs>();
  CLI::App* ev = root.add_subcommand(
      "eval", "one setting on one scenario and seed; prints the metrics and, last, the cost to minimise "
              "(-J for a maximised objective): irace's target-runner form");
  ev->add_option("--scenario", ea->scenario, "a scenario file (instead of a generated one)")->check(CLI::ExistingFile);
  ev->add_option("--family", ea->family, "family of the generated scenario")->capture_default_str();
  ev->add_option("--tasks", ea->tasks, "tasks of the generated scenario")->capture_default_str();
  ev->add_option("--robots", ea->robots, "robots of the generated scenario")->capture_default_str();
  ev->add_option("--index", ea->index, "index of the generated scenario in its set")->capture_default_str();
  ev->add_option("--seed", ea->seed, "base seed of the generated scenario")->capture_default_str();
  ev->add_option("--run-seed", ea->run_seed, "seed of the run (default: derived from the scenario's seed)");
  ev->add_option("--set", ea->sets, "NAME=VALUE: w_d, w_p, w_s, w_r, m, s, d_max, cnp_period");
  ev->add_flag("--normalize-weights", ea->normalize, "scale the four weights to sum to 1 (for tuners that draw them freely)");
  ev->add_option("--objective", ea->objective, "a metric, or metric:weight,...")->capture_default_str();
  ev->add_option("--allocator", ea->allocator, "the allocator:" + allocators_help())->capture_default_str();
  ev->add_option("--config", ea->config, "a study configuration file")->check(CLI::ExistingFile);
  ev->add_flag("--quiet", ea->quiet, "no notes on standard error (ignored configuration keys, an undefined objective)");
  ev->callback([ea, &global] { run_eval_study(*ea, data_dir(global), std::cout, std::cerr); });
}

}  // namespace dta::app
