// The registry of allocators: one AllocatorInfo per allocator says what it is (names, one-line
// description, the section of docs/model.md that describes it, its options) and how the
// simulator builds it for a run (its robots' agents, its central party). Each allocator fills
// its own in its file sim/<name>_allocator.cc; the list DTA_ALLOCATORS of sim/allocator.h
// registers them. Everything that names allocators reads this: the simulator, `dta run
// --allocator` and its --help, the option flags, the config file's MobileRobotType, the bench
// suites. Names are read once, at the edges (find_allocator); inside, an allocator is its
// AllocatorKind.
//
//   const dta::AllocatorInfo& a = dta::find_allocator("cnp");   // or throws, listing the names
//   std::printf("%s: %s\n", a.name.data(), a.description.data());
//   for (const dta::AllocatorOption& o : a.options) ...           // --auction-period, ...
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "oracle/plan.h"
#include "sim/allocator.h"
#include "sim/coordinators.h"
#include "sim/robot_api.h"
#include "sim/run.h"

namespace dta {

class FleetView;  // sim/planner.h

// how the command line reads an option's value
enum class OptionType {
  Integer,  // an int
  Real,     // a double
  Name,     // one name of a table (e.g. an oracle), parsed by the option's set
};
// an option's value: int for Integer, double for Real, the name for Name
using OptionValue = std::variant<int, double, std::string>;

// One option of an allocator: a field of SimOptions, the flag that sets it, and its check.
// Captureless lambdas fill the three functions; see sim/cnp_allocator.cc.
struct AllocatorOption {
  std::string_view flag;   // the flag without "--": "auction-period"
  std::string_view field;  // the SimOptions field, as errors and the bench settings name it
  OptionType type = OptionType::Integer;
  std::string_view help;  // one line for --help; the default is added from SimOptions{}
  // sets the field from a value of the option's type; a Name is parsed here (throws dta::Error
  // listing the valid names)
  void (*set)(SimOptions& options, const OptionValue& value) = nullptr;
  // the field's value, of the option's type (a Name as its name)
  OptionValue (*get)(const SimOptions& options) = nullptr;
  // throws dta::Error "sim option FIELD = VALUE must be ..." if out of range; nullptr: any value
  void (*check)(const SimOptions& options) = nullptr;
};

// what the simulator hands an allocator to build its central party
struct CoordinatorContext {
  const SimOptions& options;
  const FleetView* fleet;          // the working robots, for a central planner
  const UtilityFunction* utility;  // the run's utility function
};

struct AllocatorInfo {
  AllocatorKind kind = AllocatorKind::Utility;
  std::string_view name;                  // "uf": flags, CSV and JSON columns, traces
  std::vector<std::string_view> aliases;  // other accepted names: the study's class name
  std::string_view label;                 // "UF": its column in the bench tables
  std::string_view description;           // one line for --help
  std::string_view reference;             // "docs/model.md#utility-robot-uf"
  std::vector<AllocatorOption> options;   // its own options (the shared ones are SimOptions')

  // the robot side: one agent per robot (dta::make_agent of sim/robot_api.h calls it too)
  std::unique_ptr<RobotAgent> (*make_agent)(const AgentConfig& config) = nullptr;
  // copies this allocator's options into a robot's config before make_agent; nullptr: none
  void (*configure_agent)(AgentConfig& config, const SimOptions& options) = nullptr;
  // the central party every run has (a broadcaster at least): it sees the scenario's steps
  std::unique_ptr<Coordinator> (*make_coordinator)(const CoordinatorContext& context) = nullptr;
  // an allocator that plans ahead (KS): the plan of the whole scenario, made before the run;
  // the simulator hands each robot its list as it enters. nullptr: it does not plan ahead
  Plan (*make_plan)(const Scenario& scenario, const UtilityFunction& utility, const SimOptions& options) = nullptr;
  // whether each decision is told the working robots within comm range (RobotSelf::neighbours)
  bool needs_neighbours = false;
};

// the functions that fill each allocator's info, one per line of DTA_ALLOCATORS
#define DTA_DECLARE_ALLOCATOR_INFO(kind, info) AllocatorInfo info();
DTA_ALLOCATORS(DTA_DECLARE_ALLOCATOR_INFO)
#undef DTA_DECLARE_ALLOCATOR_INFO

// every allocator, in the order of DTA_ALLOCATORS (indexed by AllocatorKind)
const std::vector<AllocatorInfo>& allocators();
const AllocatorInfo& allocator_info(AllocatorKind kind);
// by name or alias (a Java class name with its package too); throws dta::Error "unknown
// allocator 'x' (valid: uf, UtilityMobileRobot, ...)", with "did you mean" for a near miss
const AllocatorInfo& find_allocator(std::string_view name);

// "sim option FIELD = VALUE must be WHAT", the message of an option's check
std::string option_error(std::string_view field, const OptionValue& value, std::string_view what);

}  // namespace dta
