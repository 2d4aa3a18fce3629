#include "tuning/params.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "model/error.h"

namespace dta {

namespace {

double& weight_ref(UtilityWeights& w, int i) {
  switch (i) {
    case 0: return w.proximity;
    case 1: return w.priority;
    case 2: return w.suitability;
    default: return w.rarity;
  }
}
double weight_at(const UtilityWeights& w, int i) {
  switch (i) {
    case 0: return w.proximity;
    case 1: return w.priority;
    case 2: return w.suitability;
    default: return w.rarity;
  }
}

void check_bounds(const ParamBounds& b, const char* field, double min_lo) {
  if (!std::isfinite(b.lo) || !std::isfinite(b.hi) || !(b.lo < b.hi) || b.lo < min_lo) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "tuning: %s = [%g, %g] must be finite with lo < hi and lo >= %g", field, b.lo,
                  b.hi, min_lo);
    throw Error(msg);
  }
}

void check_inside(double v, const ParamBounds& b, const char* field) {
  if (!(v >= b.lo && v <= b.hi)) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "tuning: the base value %s = %g lies outside its bounds [%g, %g]", field, v, b.lo,
                  b.hi);
    throw Error(msg);
  }
}

// make the weights sum to exactly 1 by moving the last free weight by the rounding error
void make_sum_exact(UtilityWeights& w, int last_free) {
  for (int round = 0; round < 8 && w.sum() != 1.0; ++round) {
    weight_ref(w, last_free) += 1.0 - w.sum();
  }
}

}  // namespace


std::vector<double> stick_breaking(const std::vector<double>& z, double mass, double floor) {
  const std::size_t k = z.size() + 1;
  const double spare = mass - static_cast<double>(k) * floor;  // mass above the floors
  std::vector<double> pieces(k);
  double left = 1.0;  // share of the spare mass not yet given out
  double given = 0.0;
  for (std::size_t i = 0; i + 1 < k; ++i) {
    const double zi = std::clamp(z[i], 0.0, 1.0);
    pieces[i] = floor + spare * (left * zi);
    left *= 1.0 - zi;
    given += pieces[i];
  }
  // the last piece takes the rest, so the pieces sum to the mass
  pieces[k - 1] = std::max(floor, mass - given);
  return pieces;
}

std::vector<double> stick_breaking_inverse(const std::vector<double>& pieces, double mass, double floor) {
  const std::size_t k = pieces.size();
  const double spare = mass - static_cast<double>(k) * floor;
  std::vector<double> z(k - 1, 0.0);
  double left = 1.0;
  for (std::size_t i = 0; i + 1 < k; ++i) {
    const double share = spare > 0.0 ? (pieces[i] - floor) / spare : 0.0;
    z[i] = left > 1e-15 ? std::clamp(share / left, 0.0, 1.0) : 0.0;
    left = std::max(0.0, left - share);
  }
  return z;
}

std::vector<int> ParamSpace::free_weights() const {
  std::vector<int> out;
  for (int i = 0; i < 4; ++i) {
    if (free[static_cast<std::size_t>(i)]) out.push_back(i);
  }
  return out;
}

double ParamSpace::free_mass() const {
  double fixed = 0.0;
  for (int i = 0; i < 4; ++i) {
    if (!free[static_cast<std::size_t>(i)]) fixed += weight_at(base.utility.weights, i);
  }
  return 1.0 - fixed;
}

void ParamSpace::validate() const {
  base.utility.validate();
  const std::vector<int> fw = free_weights();
  if (fw.size() == 1) {
    throw Error("tuning: free weights: '" + std::string(to_string(static_cast<TunedParam>(fw[0]))) +
                "' cannot be free alone (the sum of the weights pins it); free at least two weights or none");
  }
  if (!(weight_floor >= 0.0 && weight_floor < 1.0)) throw Error("tuning: weight_floor must lie in [0, 1)");
  if (!fw.empty() && static_cast<double>(fw.size()) * weight_floor > free_mass() + 1e-12) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "tuning: weight_floor = %g times %zu free weights exceeds the mass %g the fixed weights leave",
                  weight_floor, fw.size(), free_mass());
    throw Error(msg);
  }
  check_bounds(m_bounds, "m bounds", -1e300);
  check_bounds(s_bounds, "s bounds", 1e-9);
  check_bounds(d_max_bounds, "d_max bounds", 1e-9);
  check_bounds(cnp_period_bounds, "cnp_period bounds", 1.0);
  if (is_free(TunedParam::SigmoidM)) check_inside(base.utility.sigmoid_m, m_bounds, "m");
  if (is_free(TunedParam::SigmoidS)) check_inside(base.utility.sigmoid_s, s_bounds, "s");
  if (is_free(TunedParam::DMax)) check_inside(base.utility.d_max, d_max_bounds, "d_max");
  if (is_free(TunedParam::CnpPeriod)) check_inside(base.cnp_period, cnp_period_bounds, "cnp_period");
  if (base.cnp_period < 1) throw Error("tuning: cnp_period must be >= 1");
}

std::size_t ParamSpace::dimension() const { return variable_names().size(); }

std::vector<std::string> ParamSpace::variable_names() const {
  std::vector<std::string> names;
  const std::vector<int> fw = free_weights();
  if (!fw.empty()) {
    if (encoding == SimplexEncoding::StickBreaking) {
      for (std::size_t i = 1; i < fw.size(); ++i) {
        std::string name = "z";
        name += std::to_string(i);
        names.push_back(name);
      }
    } else {
      for (int i : fw) names.emplace_back(to_string(static_cast<TunedParam>(i)));
    }
  }
  if (is_free(TunedParam::SigmoidM)) names.emplace_back("m");
  if (is_free(TunedParam::SigmoidS)) names.emplace_back("log_s");
  if (is_free(TunedParam::DMax)) names.emplace_back("d_max");
  if (is_free(TunedParam::CnpPeriod)) names.emplace_back("cnp_period");
  return names;
}

std::vector<double> ParamSpace::lower() const {
  std::vector<double> lo;
  const std::vector<int> fw = free_weights();
  if (!fw.empty()) {
    const std::size_t n = encoding == SimplexEncoding::StickBreaking ? fw.size() - 1 : fw.size();
    lo.insert(lo.end(), n, encoding == SimplexEncoding::StickBreaking ? 0.0 : weight_floor);
  }
  if (is_free(TunedParam::SigmoidM)) lo.push_back(m_bounds.lo);
  if (is_free(TunedParam::SigmoidS)) lo.push_back(std::log(s_bounds.lo));
  if (is_free(TunedParam::DMax)) lo.push_back(d_max_bounds.lo);
  if (is_free(TunedParam::CnpPeriod)) lo.push_back(cnp_period_bounds.lo);
  return lo;
}

std::vector<double> ParamSpace::upper() const {
  std::vector<double> hi;
  const std::vector<int> fw = free_weights();
  if (!fw.empty()) {
    if (encoding == SimplexEncoding::StickBreaking) {
      hi.insert(hi.end(), fw.size() - 1, 1.0);
    } else {
      const double top = free_mass() - static_cast<double>(fw.size() - 1) * weight_floor;
      hi.insert(hi.end(), fw.size(), top);
    }
  }
  if (is_free(TunedParam::SigmoidM)) hi.push_back(m_bounds.hi);
  if (is_free(TunedParam::SigmoidS)) hi.push_back(std::log(s_bounds.hi));
  if (is_free(TunedParam::DMax)) hi.push_back(d_max_bounds.hi);
  if (is_free(TunedParam::CnpPeriod)) hi.push_back(cnp_period_bounds.hi);
  return hi;
}

std::vector<double> ParamSpace::initial_steps() const {
  const std::vector<double> lo = lower(), hi = upper();
  std::vector<double> step(lo.size());
  for (std::size_t i = 0; i < lo.size(); ++i) step[i] = 0.25 * (hi[i] - lo[i]);
  return step;
}

std::vector<double> ParamSpace::encode(const TunedSetting& setting) const {
  std::vector<double> x;
  const std::vector<int> fw = free_weights();
  if (!fw.empty()) {
    std::vector<double> pieces;
    for (int i : fw) pieces.push_back(weight_at(setting.utility.weights, i));
    if (encoding == SimplexEncoding::StickBreaking) {
      const std::vector<double> z = stick_breaking_inverse(pieces, free_mass(), weight_floor);
      x.insert(x.end(), z.begin(), z.end());
    } else {
      x.insert(x.end(), pieces.begin(), pieces.end());
    }
  }
  if (is_free(TunedParam::SigmoidM)) x.push_back(setting.utility.sigmoid_m);
  if (is_free(TunedParam::SigmoidS)) x.push_back(std::log(setting.utility.sigmoid_s));
  if (is_free(TunedParam::DMax)) x.push_back(setting.utility.d_max);
  if (is_free(TunedParam::CnpPeriod)) x.push_back(static_cast<double>(setting.cnp_period));
  const std::vector<double> lo = lower(), hi = upper();
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::clamp(x[i], lo[i], hi[i]);
  return x;
}

TunedSetting ParamSpace::decode(const std::vector<double>& x) const {
  if (x.size() != dimension()) {
    throw Error("tuning: a point has " + std::to_string(x.size()) + " variables, the space has " +
                std::to_string(dimension()));
  }
  for (double v : x) {
    if (!std::isfinite(v)) throw Error("tuning: a point has a non-finite variable");
  }
  const std::vector<double> lo = lower(), hi = upper();
  auto at = [&](std::size_t i) { return std::clamp(x[i], lo[i], hi[i]); };
  TunedSetting t = base;
  std::size_t pos = 0;
  const std::vector<int> fw = free_weights();
  if (!fw.empty()) {
    std::vector<double> pieces;
    const double mass = free_mass();
    if (encoding == SimplexEncoding::StickBreaking) {
      std::vector<double> z;
      for (std::size_t i = 0; i + 1 < fw.size(); ++i) z.push_back(at(pos++));
      pieces = stick_breaking(z, mass, weight_floor);
    } else {
      // rescale the part above the floors onto the free mass
      double above = 0.0;
      for (std::size_t i = 0; i < fw.size(); ++i) {
        pieces.push_back(at(pos++) - weight_floor);
        above += pieces.back();
      }
      const double spare = mass - static_cast<double>(fw.size()) * weight_floor;
      for (double& p : pieces) {
        p = weight_floor + (above > 0.0 ? p * (spare / above) : spare / static_cast<double>(fw.size()));
      }
    }
    for (std::size_t i = 0; i < fw.size(); ++i) weight_ref(t.utility.weights, fw[i]) = pieces[i];
    make_sum_exact(t.utility.weights, fw.back());
  }
  if (is_free(TunedParam::SigmoidM)) t.utility.sigmoid_m = at(pos++);
  if (is_free(TunedParam::SigmoidS)) t.utility.sigmoid_s = std::exp(at(pos++));
  if (is_free(TunedParam::DMax)) t.utility.d_max = at(pos++);
  if (is_free(TunedParam::CnpPeriod)) t.cnp_period = static_cast<int>(std::lround(at(pos++)));
  return t;
}

double ParamSpace::equality_residual(const std::vector<double>& x) const {
  const std::size_t k = free_weights().size();
  double s = 0.0;
  for (std::size_t i = 0; i < k && i < x.size(); ++i) s += x[i];
  return s - free_mass();
}

std::vector<NamedWeights> study_weight_sets() {
  return {
      {"all 0.25", {0.25, 0.25, 0.25, 0.25}},
      {"proximity 0.50 (default)", {0.50, 0.17, 0.17, 0.16}},
      {"priority 0.50", {0.17, 0.50, 0.17, 0.16}},
      {"suitability 0.50", {0.17, 0.17, 0.50, 0.16}},
      {"rarity 0.50", {0.17, 0.17, 0.16, 0.50}},
  };
}

std::string describe(const TunedSetting& t) {
  char buf[320];
  std::snprintf(buf, sizeof buf, "w_d=%.6g,w_p=%.6g,w_s=%.6g,w_r=%.6g,m=%.6g,s=%.6g,d_max=%.6g,cnp_period=%d",
                t.utility.weights.proximity, t.utility.weights.priority, t.utility.weights.suitability,
                t.utility.weights.rarity, t.utility.sigmoid_m, t.utility.sigmoid_s, t.utility.d_max, t.cnp_period);
  return buf;
}

}  // namespace dta
