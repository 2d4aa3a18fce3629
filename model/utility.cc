#include "model/utility.h"

#include <cmath>
#include <cstdio>
#include <limits>

#include "model/error.h"
#include "model/format.h"

namespace dta {

// the name tables: our name first, then the study's class name
const std::vector<NamedValue<ProximityKind>>& proximity_kinds() {
  static const std::vector<NamedValue<ProximityKind>> table = {
      {ProximityKind::Sigmoid,
       {"sigmoid", "SigmoidProximityCalculator"},
       "D(d) = 1 / (1 + exp(-(2/s) ((D_max - d) - m)))"},
      {ProximityKind::Linear,
       {"linear", "LinearProximityCalculator"},
       "D(d) = max(0, 1 - d / D_max)"},
  };
  return table;
}

const std::vector<NamedValue<PriorityKind>>& priority_kinds() {
  static const std::vector<NamedValue<PriorityKind>> table = {
      {PriorityKind::Linear, {"linear", "LinearPriorityCalculator"}, "P(p) = 1 / p"},
  };
  return table;
}

const std::vector<NamedValue<SuitabilityKind>>& suitability_kinds() {
  static const std::vector<NamedValue<SuitabilityKind>> table = {
      {SuitabilityKind::Simple,
       {"simple", "SimpleSuitabilityCalculator"},
       "S(a,t) = min over needed k of max over robot c of S[c][k]"},
  };
  return table;
}

const std::vector<NamedValue<RarityKind>>& rarity_kinds() {
  static const std::vector<NamedValue<RarityKind>> table = {
      {RarityKind::Simple,
       {"simple", "SimpleRarityCalculator"},
       "R(a,t) = mean over needed k of the rarity of the robot capability used for k"},
  };
  return table;
}

ProximityKind parse_proximity_kind(std::string_view name) {
  return lookup_class_name(proximity_kinds(), name, "proximity calculator");
}
PriorityKind parse_priority_kind(std::string_view name) {
  return lookup_class_name(priority_kinds(), name, "priority calculator");
}
SuitabilityKind parse_suitability_kind(std::string_view name) {
  return lookup_class_name(suitability_kinds(), name, "suitability calculator");
}
RarityKind parse_rarity_kind(std::string_view name) {
  return lookup_class_name(rarity_kinds(), name, "rarity calculator");
}

std::string_view to_string(ProximityKind k) { return name_of(proximity_kinds(), k); }
std::string_view to_string(PriorityKind k) { return name_of(priority_kinds(), k); }
std::string_view to_string(SuitabilityKind k) { return name_of(suitability_kinds(), k); }
std::string_view to_string(RarityKind k) { return name_of(rarity_kinds(), k); }

std::string_view to_string(Eligibility e) {
  switch (e) {
    case Eligibility::Eligible:
      return "eligible";
    case Eligibility::Unsuitable:
      return "unsuitable";
    case Eligibility::OutOfRange:
      return "out of range";
    case Eligibility::OutOfEnergy:
      return "out of energy";
  }
  return "?";
}

UtilityWeights UtilityWeights::normalized() const {
  const double s = sum();
  if (!std::isfinite(s) || s <= 0.0) {
    throw Error("utility weights sum to " + number_6g(s) +
                ": cannot normalise weights whose sum is not positive");
  }
  return {proximity / s, priority / s, suitability / s, rarity / s};
}

void UtilityParams::validate() const {
  // each weight finite and non-negative
  const struct {
    const char* field;
    double value;
  } weight_fields[] = {{"weights.proximity", weights.proximity},
                       {"weights.priority", weights.priority},
                       {"weights.suitability", weights.suitability},
                       {"weights.rarity", weights.rarity}};
  for (const auto& w : weight_fields) {
    if (!std::isfinite(w.value))
      throw Error(std::string("utility ") + w.field + " is not a finite number");
    if (w.value < 0.0)
      throw Error(std::string("utility ") + w.field + " = " + number_6g(w.value) + " is negative");
  }
  // the weights sum to 1
  const double s = weights.sum();
  if (std::fabs(s - 1.0) > 1e-6) {
    throw Error("utility weights sum to " + number_6g(s) + " (proximity " + number_6g(weights.proximity) +
                " + priority " + number_6g(weights.priority) + " + suitability " +
                number_6g(weights.suitability) + " + rarity " + number_6g(weights.rarity) +
                "), not 1: correct them, or ask for normalisation (--normalize-weights) to scale "
                "them to sum to 1");
  }
  if (!std::isfinite(d_max) || d_max <= 0.0)
    throw Error("utility d_max = " + number_6g(d_max) + " must be a positive number");
  if (!std::isfinite(sigmoid_m)) throw Error("utility sigmoid_m is not a finite number");
  if (!std::isfinite(sigmoid_s) || sigmoid_s <= 0.0) {
    throw Error("utility sigmoid_s = " + number_6g(sigmoid_s) + " must be a positive number");
  }
}

UtilityFunction::UtilityFunction(const UtilityParams& params, const CapabilityData& data)
    : params_(params), data_(&data) {
  params_.validate();
}

double UtilityFunction::suitability(CapabilitySet robot, CapabilitySet task) const {
  if (robot.empty() || task.empty()) return -1.0;
  double worst = std::numeric_limits<double>::infinity();
  for (Capability k : task.members()) {
    // the robot's best capability for requirement k
    double best = -1.0;
    for (Capability c : robot.members()) best = std::max(best, data_->suitability(c, k));
    if (best <= -1.0) return -1.0;
    worst = std::min(worst, best);
  }
  return worst;
}

double UtilityFunction::rarity(CapabilitySet robot, CapabilitySet task) const {
  if (robot.empty() || task.empty()) return 0.0;
  double sum = 0.0;
  for (Capability k : task.members()) {
    // the capability the robot would use for k: highest S[c][k], ties to the lower rarity
    bool first = true;
    double best_s = 0.0;
    double used_r = 0.0;
    for (Capability c : robot.members()) {
      const double s = data_->suitability(c, k);
      const double r = data_->rarity(c);
      if (first || s > best_s || (s == best_s && r < used_r)) {
        best_s = s;
        used_r = r;
        first = false;
      }
    }
    sum += used_r;
  }
  return sum / static_cast<double>(task.size());
}

double UtilityFunction::proximity(double distance) const {
  switch (params_.proximity) {
    case ProximityKind::Sigmoid:
      return 1.0 / (1.0 + std::exp(-(2.0 / params_.sigmoid_s) *
                                   ((params_.d_max - distance) - params_.sigmoid_m)));
    case ProximityKind::Linear:
      return std::max(0.0, 1.0 - distance / params_.d_max);
  }
  return 0.0;
}

double UtilityFunction::priority(int p) const {
  switch (params_.priority) {
    case PriorityKind::Linear:
      return 1.0 / static_cast<double>(p);
  }
  return 0.0;
}

double UtilityFunction::static_part(CapabilitySet robot, CapabilitySet task, int p) const {
  const UtilityWeights& w = params_.weights;
  return w.priority * priority(p) + w.suitability * suitability(robot, task) +
         w.rarity * rarity(robot, task);
}

UtilityTerms UtilityFunction::evaluate(CapabilitySet robot, CapabilitySet task, int p,
                                       double distance, double energy) const {
  UtilityTerms terms;
  terms.proximity = proximity(distance);
  terms.priority = priority(p);
  terms.suitability = suitability(robot, task);
  terms.rarity = rarity(robot, task);
  // the first rule that fails names the reason
  if (!(terms.suitability > 0.0)) {
    terms.eligibility = Eligibility::Unsuitable;
  } else if (!(distance <= params_.d_max)) {
    terms.eligibility = Eligibility::OutOfRange;
  } else if (!(distance <= energy)) {
    terms.eligibility = Eligibility::OutOfEnergy;
  }
  // U = w_d D + (w_p P + w_s S + w_r R), the same sum as proximity + static_part
  if (terms.eligibility == Eligibility::Eligible) {
    const UtilityWeights& w = params_.weights;
    terms.total =
        w.proximity * terms.proximity +
        (w.priority * terms.priority + w.suitability * terms.suitability + w.rarity * terms.rarity);
  }
  return terms;
}

}  // namespace dta
