// Summary statistics of docs/model.md#metrics: mean, sample standard deviation, count and a 95% confidence
// interval from Student's t, for metrics averaged over runs.
//
//   dta::Summary s = dta::summarize(values, /*undefined=*/2);
//   // s.mean, s.sd, s.count, s.ci_low, s.ci_high; s.undefined = runs where the metric had no value
//
// The t quantile is computed (regularised incomplete beta by its continued fraction, inverted
// by bisection), not looked up, so any degrees of freedom work. Reference: Abramowitz & Stegun
// 26.5.27 (t distribution through the incomplete beta) and 26.5.8 (its continued fraction).
#pragma once

#include <cstddef>
#include <optional>
#include <span>

namespace dta {

// Student's t distribution function P(T <= t) with df > 0 degrees of freedom.
double student_t_cdf(double t, double df);
// Its quantile: the t with P(T <= t) = p, for 0 < p < 1 and df > 0 (throws dta::Error otherwise).
double student_t_quantile(double p, double df);

struct Summary {
  std::size_t count = 0;        // runs where the metric is defined
  std::size_t undefined = 0;    // runs left out because the metric had no value there
  std::optional<double> mean;   // nullopt when count == 0
  std::optional<double> sd;     // sample standard deviation (n - 1); nullopt when count < 2
  std::optional<double> ci_half;  // half width of the 95% interval t_{0.975, n-1} sd / sqrt(n); count >= 2
  // the interval mean -+ ci_half (nullopt when ci_half is)
  std::optional<double> ci_low() const;
  std::optional<double> ci_high() const;
};

// Summary of `values` (in the given order, so results are reproducible bit for bit);
// `undefined` is the number of runs where the metric had no value.
Summary summarize(std::span<const double> values, std::size_t undefined = 0);

}  // namespace dta
