#include "sim/setting.h"

#include <cmath>

#include "model/error.h"
#include "model/lists.h"

namespace dta {

const std::vector<NamedValue<TunedParam>>& tuned_params() {
  static const std::vector<NamedValue<TunedParam>> table = {
      {TunedParam::WeightProximity, {"w_d", "proximity"}, "proximity weight"},
      {TunedParam::WeightPriority, {"w_p", "priority"}, "priority weight"},
      {TunedParam::WeightSuitability, {"w_s", "suitability"}, "suitability weight"},
      {TunedParam::WeightRarity, {"w_r", "rarity"}, "rarity weight"},
      {TunedParam::SigmoidM, {"m"}, "sigmoid midpoint offset m (distance units)"},
      {TunedParam::SigmoidS, {"s"}, "sigmoid spread s (distance units, searched as log s)"},
      {TunedParam::DMax, {"d_max"}, "D_max, the farthest a robot responds to a task (distance units)"},
      {TunedParam::CnpPeriod, {"cnp_period"}, "CNP auction period (cycles, rounded)"},
  };
  return table;
}

TunedParam parse_tuned_param(std::string_view name) {
  try {
    return lookup_name(tuned_params(), name, "parameter", LookupHints{.also = "or 'weights'"});
  } catch (const Error& e) {
    throw Error(std::string("tuning: ") + e.what());
  }
}

std::string_view to_string(TunedParam p) { return name_of(tuned_params(), p); }

ParamAssignment parse_assignment(std::string_view text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string_view::npos) {
    throw Error("--set '" + std::string(text) + "': the form is NAME=VALUE, e.g. m=200");
  }
  const std::string name(text.substr(0, eq));
  const std::string value(text.substr(eq + 1));
  ParamAssignment a;
  try {
    a.param = lookup_name(tuned_params(), name, "parameter", LookupHints{.also = {}, .suggest = true});
  } catch (const Error& e) {
    throw Error("--set " + std::string(text) + ": " + e.what());
  }
  a.value = parse_finite_number(value, "--set " + name);
  if (a.param == TunedParam::CnpPeriod && (a.value < 1 || a.value > 1e9 || a.value != std::floor(a.value))) {
    throw Error("--set cnp_period: must be a positive integer, got '" + value + "'");
  }
  return a;
}

void apply_assignment(const ParamAssignment& a, UtilityParams& u, int& cnp_period) {
  switch (a.param) {
    case TunedParam::WeightProximity: u.weights.proximity = a.value; break;
    case TunedParam::WeightPriority: u.weights.priority = a.value; break;
    case TunedParam::WeightSuitability: u.weights.suitability = a.value; break;
    case TunedParam::WeightRarity: u.weights.rarity = a.value; break;
    case TunedParam::SigmoidM: u.sigmoid_m = a.value; break;
    case TunedParam::SigmoidS: u.sigmoid_s = a.value; break;
    case TunedParam::DMax: u.d_max = a.value; break;
    case TunedParam::CnpPeriod: cnp_period = static_cast<int>(a.value); break;
  }
}

void apply_set(SimOptions& options, std::string_view text) {
  apply_assignment(parse_assignment(text), options.utility, options.cnp_auction_period);
}

}  // namespace dta
