// The named parameters of a setting: the four utility weights, the sigmoid's m and s, D_max
// and CNP's auction period (docs/model.md#utility-function, #contract-net-protocol-cnp). Every
// command that simulates takes them as `--set NAME=VALUE` after its configuration file, and
// `dta tune` searches over them, so one table of names serves both.
//
//   dta::SimOptions o;
//   dta::apply_set(o, "m=200");        // o.utility.sigmoid_m == 200
//   dta::apply_set(o, "cnp_period=4"); // o.cnp_auction_period == 4
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "model/names.h"
#include "model/utility.h"
#include "sim/run.h"

namespace dta {

// one named parameter
enum class TunedParam : std::uint8_t {
  WeightProximity,    // w_d
  WeightPriority,     // w_p
  WeightSuitability,  // w_s
  WeightRarity,       // w_r
  SigmoidM,           // m (distance units)
  SigmoidS,           // s (distance units)
  DMax,               // D_max (distance units)
  CnpPeriod,          // CNP auction period (cycles), a positive integer
};
inline constexpr int kTunedParamCount = 8;
const std::vector<NamedValue<TunedParam>>& tuned_params();
TunedParam parse_tuned_param(std::string_view name);  // throws dta::Error listing the names
std::string_view to_string(TunedParam p);             // "w_d", "w_p", "w_s", "w_r", "m", "s", "d_max", "cnp_period"

// "NAME=VALUE" read: a known name and a finite number (a positive integer for cnp_period);
// throws dta::Error starting "--set ..." otherwise
struct ParamAssignment {
  TunedParam param = TunedParam::SigmoidM;
  double value = 0.0;
};
ParamAssignment parse_assignment(std::string_view text);

// sets one parameter; the caller validates the result (weights summing to 1, s > 0, ...)
void apply_assignment(const ParamAssignment& a, UtilityParams& utility, int& cnp_period);
// parse_assignment then apply_assignment on the options' utility and auction period
void apply_set(SimOptions& options, std::string_view text);

}  // namespace dta
