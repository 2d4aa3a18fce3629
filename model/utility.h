// The utility function of docs/model.md#utility-function:
//   U(a,t) = w_d D(d) + w_p P(p) + w_s S(a,t) + w_r R(a,t)  if eligible, else 0,
// eligible meaning S(a,t) > 0, d <= D_max and d <= remaining energy.
// Multi-capability suitability and rarity follow the decision of docs/model.md#suitability.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/capability.h"
#include "model/capability_data.h"
#include "model/ids.h"
#include "model/names.h"

namespace dta {

// components, each selectable by name (the study's class names map onto them)
enum class ProximityKind { Sigmoid, Linear };  // SigmoidProximityCalculator, LinearProximityCalculator
enum class PriorityKind { Linear };             // LinearPriorityCalculator: P(p) = 1/p
enum class SuitabilityKind { Simple };          // SimpleSuitabilityCalculator
enum class RarityKind { Simple };               // SimpleRarityCalculator

const std::vector<NamedValue<ProximityKind>>& proximity_kinds();
const std::vector<NamedValue<PriorityKind>>& priority_kinds();
const std::vector<NamedValue<SuitabilityKind>>& suitability_kinds();
const std::vector<NamedValue<RarityKind>>& rarity_kinds();
// Look up by any name; throws dta::Error listing the valid names.
ProximityKind parse_proximity_kind(std::string_view name);
PriorityKind parse_priority_kind(std::string_view name);
SuitabilityKind parse_suitability_kind(std::string_view name);
RarityKind parse_rarity_kind(std::string_view name);
std::string_view to_string(ProximityKind k);
std::string_view to_string(PriorityKind k);
std::string_view to_string(SuitabilityKind k);
std::string_view to_string(RarityKind k);

struct UtilityWeights {
  double proximity = 0.50;    // w_d
  double priority = 0.17;     // w_p
  double suitability = 0.17;  // w_s
  double rarity = 0.16;       // w_r
  double sum() const { return proximity + priority + suitability + rarity; }
  // the same weights scaled to sum to 1 (throws dta::Error if the sum is not positive)
  UtilityWeights normalized() const;
  friend bool operator==(const UtilityWeights&, const UtilityWeights&) = default;
};

struct UtilityParams {
  UtilityWeights weights;
  ProximityKind proximity = ProximityKind::Sigmoid;
  PriorityKind priority = PriorityKind::Linear;
  SuitabilityKind suitability = SuitabilityKind::Simple;
  RarityKind rarity = RarityKind::Simple;
  double d_max = 500.0;      // D_max: the farthest a robot responds to a task (distance units)
  double sigmoid_m = 250.0;  // m: sigmoid midpoint offset (distance units)
  double sigmoid_s = 100.0;  // s: sigmoid spread (distance units), > 0
  // Throws dta::Error naming the bad field: weights negative or not summing to 1 within 1e-6
  // (the message says how to normalise), d_max <= 0, s <= 0, non-finite values.
  void validate() const;
  friend bool operator==(const UtilityParams&, const UtilityParams&) = default;
};

// why a pair is not eligible
enum class Eligibility { Eligible, Unsuitable, OutOfRange, OutOfEnergy };
std::string_view to_string(Eligibility e);

struct UtilityTerms {
  double proximity = 0.0;    // D(d)
  double priority = 0.0;     // P(p)
  double suitability = 0.0;  // S(a,t)
  double rarity = 0.0;       // R(a,t)
  double total = 0.0;        // U(a,t): the weighted sum if eligible, else 0
  Eligibility eligibility = Eligibility::Eligible;
};

class UtilityFunction {
 public:
  // params are validated here (throws dta::Error)
  UtilityFunction(const UtilityParams& params, const CapabilityData& data);

  const UtilityParams& params() const { return params_; }

  // S(a,t) = min over needed k of max over robot c of S[c][k]; -1 if any is -1
  double suitability(CapabilitySet robot, CapabilitySet task) const;
  // R(a,t) = mean over needed k of r of the robot capability used for k (ties: lower rarity)
  double rarity(CapabilitySet robot, CapabilitySet task) const;
  // D(d): sigmoid 1/(1+exp(-(2/s)((D_max-d)-m))) or linear max(0, 1-d/D_max)
  double proximity(double distance) const;
  // P(p) = 1/p
  double priority(int p) const;

  // the part of U that does not depend on distance: w_p P + w_s S + w_r R (valid if S > 0)
  double static_part(CapabilitySet robot, CapabilitySet task, int priority) const;

  // every term, the total and the eligibility, for a robot with `energy` left at `distance`
  UtilityTerms evaluate(CapabilitySet robot, CapabilitySet task, int priority, double distance,
                        double energy) const;

 private:
  UtilityParams params_;
  const CapabilityData* data_;
};

// The tie rule of docs/model.md#utility-function: a beats b if u_a > u_b + 1e-12, or |u_a - u_b| <= 1e-12 and a's id is lower.
inline constexpr double kUtilityTieTolerance = 1e-12;
inline bool utility_better(double u_a, TaskId a, double u_b, TaskId b) {
  if (u_a > u_b + kUtilityTieTolerance) return true;
  if (u_b > u_a + kUtilityTieTolerance) return false;
  return a < b;
}

}  // namespace dta
