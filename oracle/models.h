// Solver models of a scenario (docs/model.md#models-oracles-and-bounds): the star-weight knapsack model of the study, the
// nearest-predecessor bound model, and the assignment model of one moment.
//
// Star model (docs/model.md#knapsack-view): robots are knapsacks of capacity E, tasks items, w_ij =
// distance(initial position of robot j, task i), a task only to a robot suitable for it
// (S > 0). The weights depend on the robot, so in general it is a max-profit generalised
// assignment problem (solvers/gap.h); when they do not (every robot starts at one point) it is
// exactly the 0-1 multiple knapsack with assignment restrictions, and the solver treats it as
// one (solve_gap hands it to solve_mkp).
//
// Bound model (docs/model.md#upper-bounds): task i costs robot j at least
//   b_ij = min(distance(start of j, i), min over other tasks k of distance(k, i)),
// since every route enters a task it visits from the start or from another task. The MKP
// needs one weight per item, so the model charges b_i = min over suitable robots j of b_ij
// (smaller, so still a valid relaxation): the MKP optimum with these weights bounds what any
// allocator, online or offline, completes. The GAP form keeps b_ij (tighter, also valid).
//
// Rounding to integers at a resolution q (distance units per weight unit): a bound rounds
// weights down (floor(w/q)) and capacities up (ceil(E/q)), so every real route stays feasible
// in the model; a plan rounds weights up and capacities down, so every plan of the model fits
// the real endurance.
//
// Profits: 1 per task (count), or 60/p (priority: 60, 30, 20, 15, 12 for p = 1..5, integral
// and proportional to the value 1/p).
//
//   dta::UtilityFunction f(params, data);
//   dta::ModelOptions o;  o.profit = dta::ProfitKind::Priority;
//   dta::solvers::MkpInstance bound = dta::bound_model_mkp(scenario, f, o);
//   dta::solvers::GapInstance star = dta::star_model(scenario, f, o);
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "model/scenario.h"
#include "model/utility.h"
#include "solvers/gap.h"
#include "solvers/problems.h"

namespace dta {

// what a completed task is worth in the models
enum class ProfitKind {
  Count,     // count: 1 per task
  Priority,  // priority: 60 / p, the value 1/p scaled to integers
};
const std::vector<NamedValue<ProfitKind>>& profit_kinds();
ProfitKind parse_profit_kind(std::string_view name);  // throws dta::Error listing the names
std::string_view to_string(ProfitKind kind);

// the integer profit of a task of priority p (1..5)
std::int64_t task_profit(ProfitKind kind, int priority);
// the common denominator of the priority profits: profit / kPriorityScale = 1/p
inline constexpr std::int64_t kPriorityScale = 60;

// which way to round real weights and capacities to integers
enum class Rounding {
  Bound,  // weights down, capacities up: the model's optimum bounds the real one
  Plan,   // weights up, capacities down: every model solution is realisable
};

struct ModelOptions {
  ProfitKind profit = ProfitKind::Count;  // what a task is worth
  double resolution = 0.01;               // q: distance units per integer weight unit, > 0
  double endurance = 1500.0;              // E: every robot's capacity (distance units), >= 0
  // per-robot capacities overriding `endurance` (distance units, one per robot); empty: E for all
  std::vector<double> capacities;
  // throws dta::Error naming the bad field
  void validate() const;
  // the capacity of robot j (distance units)
  double capacity(std::size_t robot) const { return capacities.empty() ? endurance : capacities[robot]; }
};

// real distance -> integer weight, rounded the given way at resolution q
std::int64_t round_weight(double distance, double resolution, Rounding rounding);
std::int64_t round_capacity(double capacity, double resolution, Rounding rounding);

// suitable[j * tasks + i]: robot j may complete task i (S > 0)
std::vector<char> suitability_table(const Scenario& scenario, const UtilityFunction& utility);

// the star model of docs/model.md#knapsack-view, rounded for plans (items = tasks, knapsacks = robots)
solvers::GapInstance star_model(const Scenario& scenario, const UtilityFunction& utility, const ModelOptions& options,
                                Rounding rounding = Rounding::Plan);

// the nearest-predecessor weights b_ij in distance units, row-major tasks x robots
std::vector<double> bound_weights(const Scenario& scenario);

// the bound model of docs/model.md#upper-bounds as an MKP (b_i = min over suitable robots), rounded for bounds
solvers::MkpInstance bound_model_mkp(const Scenario& scenario, const UtilityFunction& utility,
                                     const ModelOptions& options);
// the same with robot-dependent weights b_ij (a tighter bound)
solvers::GapInstance bound_model_gap(const Scenario& scenario, const UtilityFunction& utility,
                                     const ModelOptions& options);

// the profit of completing a set of tasks
std::int64_t plan_value(const Scenario& scenario, ProfitKind kind, const std::vector<TaskId>& tasks);

// ---------------------------------------------------------------------------------------------
// the assignment model at one moment (docs/model.md#assignment-model)

enum class AssignmentCost {
  Distance,        // minimise the distance robots travel to their tasks
  NegatedUtility,  // minimise -U, i.e. maximise the total utility
};

// where a robot is and what it has left at that moment
struct RobotState {
  RobotId id;
  Vec2 position;
  double energy = 0.0;  // distance it may still travel
};

struct AssignmentSnapshot {
  std::vector<RobotState> robots;  // the robots present and working
  std::vector<TaskId> tasks;       // the active tasks
};

// the snapshot at cycle k assuming no robot moved and no task was completed yet: robots that
// have entered (at their entry points, full energy E), tasks that have appeared
AssignmentSnapshot static_snapshot(const Scenario& scenario, int cycle, double endurance);

struct AssignmentModel {
  solvers::AssignmentInstance instance;  // rows = snapshot robots, cols = snapshot tasks
  AssignmentSnapshot snapshot;           // what the rows and columns are
};

// robots x active tasks; a pair is forbidden where the robot is unsuitable, the task is beyond
// D_max or beyond the robot's energy (the eligibility of docs/model.md#utility-function)
AssignmentModel assignment_model(const Scenario& scenario, const UtilityFunction& utility,
                                 const AssignmentSnapshot& snapshot, AssignmentCost cost);

}  // namespace dta
