// The search space of a tuning run: the four utility weights, the sigmoid's m and s, and
// optionally D_max and CNP's auction period, each free (searched within bounds) or fixed.
//
// Weights live on the simplex w_d + w_p + w_s + w_r = 1, w >= floor. Two encodings:
//  - stick-breaking (every algorithm, bounds only): k free weights are encoded by k - 1 numbers
//    z in [0, 1]; piece 1 takes z_1 of the free mass, piece 2 takes z_2 of what is left, ..., the
//    last piece takes the rest. The map is onto the face {w >= floor, sum = 1} and the weights
//    sum to exactly 1 in floating point (the last free weight absorbs the rounding).
//  - equality (COBYLA only): the k free weights are variables in [floor, free mass] with the
//    constraint sum = free mass; the decoder rescales onto the simplex so every point the
//    optimiser tries is a valid utility function.
// s is searched as log(s); D_max as is; the auction period as a real rounded to an integer.
//
//   dta::ParamSpace space;                         // weights, m, s free; the study's defaults
//   space.validate();
//   std::vector<double> x = space.encode(space.base);
//   dta::TunedSetting t = space.decode(x);         // t.utility.weights.sum() == 1.0
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "model/utility.h"
#include "sim/setting.h"  // TunedParam: the named parameters

namespace dta {

// how the simplex of weights is encoded
enum class SimplexEncoding : std::uint8_t {
  StickBreaking,  // k - 1 variables in [0, 1], bounds only (any algorithm)
  Equality,       // k variables with an equality constraint (COBYLA only)
};

// a full parameter setting as the simulator needs it
struct TunedSetting {
  UtilityParams utility;
  int cnp_period = 10;  // CNP auction period (cycles)
  friend bool operator==(const TunedSetting&, const TunedSetting&) = default;
};

// closed interval of one parameter, in its own units (s and D_max in distance units, not log)
struct ParamBounds {
  double lo = 0.0;
  double hi = 1.0;
};

struct ParamSpace {
  TunedSetting base;  // values of fixed parameters, and the default point
  // which parameters are free; the default: the four weights, m and s
  std::array<bool, kTunedParamCount> free = {true, true, true, true, true, true, false, false};
  double weight_floor = 0.0;                 // each free weight >= this, in [0, 1)
  ParamBounds m_bounds{0.0, 500.0};          // m (distance units)
  ParamBounds s_bounds{10.0, 1000.0};        // s (distance units), lo > 0 (log scale)
  ParamBounds d_max_bounds{100.0, 1000.0};   // D_max (distance units), lo > 0
  ParamBounds cnp_period_bounds{1.0, 50.0};  // auction period (cycles), lo >= 1
  SimplexEncoding encoding = SimplexEncoding::StickBreaking;
  // throws dta::Error naming the bad field: one free weight alone (the sum pins it), floors
  // that do not fit the free mass, empty or inverted bounds, base outside the bounds
  void validate() const;

  bool is_free(TunedParam p) const { return free[static_cast<std::size_t>(p)]; }
  // indices 0..3 of the free weights, in the order w_d, w_p, w_s, w_r
  std::vector<int> free_weights() const;
  // 1 minus the fixed weights: the mass the free weights share
  double free_mass() const;

  // search variables: count, names ("z1", "w_d", "m", "log_s", ...), bounds, initial steps
  std::size_t dimension() const;
  std::vector<std::string> variable_names() const;
  std::vector<double> lower() const;
  std::vector<double> upper() const;
  // a quarter of each range: the objective is piecewise constant at small scales
  std::vector<double> initial_steps() const;

  // a setting to search variables (the weights' preimage under stick-breaking); the setting's
  // free weights must lie on the face (>= floor, fixed ones as in base); values are clamped
  // into the bounds
  std::vector<double> encode(const TunedSetting& setting) const;
  // search variables to a valid setting (throws dta::Error on a wrong dimension or non-finite x)
  TunedSetting decode(const std::vector<double>& x) const;
  // equality encoding: sum of the weight variables minus the free mass (0 when feasible)
  double equality_residual(const std::vector<double>& x) const;
};

// Stick-breaking on its own: z in [0, 1]^(k-1) -> k pieces >= floor summing to `mass`.
std::vector<double> stick_breaking(const std::vector<double>& z, double mass, double floor);
// Its inverse: pieces (>= floor, summing to mass) -> z in [0, 1]^(k-1).
std::vector<double> stick_breaking_inverse(const std::vector<double>& pieces, double mass, double floor);

// The study's five weight sets (docs/model.md#scenario-generation): all 0.25, then each weight in turn 0.50 with the
// others 0.17 / 0.17 / 0.16 (in the order w_d, w_p, w_s, w_r); the first 0.50 one is the default.
struct NamedWeights {
  std::string name;
  UtilityWeights weights;
};
std::vector<NamedWeights> study_weight_sets();

// "w_d=0.5,w_p=0.17,w_s=0.17,w_r=0.16,m=250,s=100,d_max=500,cnp_period=10"
std::string describe(const TunedSetting& setting);

}  // namespace dta
