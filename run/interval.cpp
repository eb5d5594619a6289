// SPDX-License-Identifier: MIT
#include "run/interval.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ovaldem::run {

namespace {

// The regularised incomplete beta function I_x(a, b) by its continued
// fraction (Lentz's evaluation, as in Numerical Recipes' betacf), on the
// side of x where it converges fast.
double incomplete_beta(double x, double a, double b) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  if (x > (a + 1.0) / (a + b + 2.0)) return 1.0 - incomplete_beta(1.0 - x, b, a);
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x)) / a;
  constexpr double tiny = 1e-300;
  auto guard = [](double v) { return std::abs(v) < tiny ? tiny : v; };
  double c = 1.0, d = 1.0 / guard(1.0 - (a + b) * x / (a + 1.0)), h = d;
  for (int m = 1; m <= 300; ++m) {
    const double even = m * (b - m) * x / ((a + 2.0 * m - 1.0) * (a + 2.0 * m));
    d = 1.0 / guard(1.0 + even * d);
    c = guard(1.0 + even / c);
    h *= d * c;
    const double odd = -(a + m) * (a + b + m) * x / ((a + 2.0 * m) * (a + 2.0 * m + 1.0));
    d = 1.0 / guard(1.0 + odd * d);
    c = guard(1.0 + odd / c);
    const double step = d * c;
    h *= step;
    if (std::abs(step - 1.0) < 1e-15) break;
  }
  return front * h;
}

// P(T <= t) for Student's t with `dof` degrees of freedom.
double student_t_cdf(double t, double dof) {
  const double tail = 0.5 * incomplete_beta(dof / (dof + t * t), 0.5 * dof, 0.5);
  return t >= 0.0 ? 1.0 - tail : tail;
}

}  // namespace

double student_t_quantile(double p, double dof) {
  if (!(p > 0.0 && p < 1.0) || !(dof > 0.0)) throw std::invalid_argument("student_t_quantile: p in (0, 1), dof > 0");
  if (p < 0.5) return -student_t_quantile(1.0 - p, dof);
  double lo = 0.0, hi = 1.0;
  while (student_t_cdf(hi, dof) < p) hi *= 2.0;
  for (int it = 0; it < 200 && hi - lo > 1e-13 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, dof) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SampleMean sample_mean(const std::vector<double>& xs, double confidence) {
  if (xs.empty()) throw std::invalid_argument("sample_mean: no values");
  SampleMean s;
  s.n = xs.size();
  for (double x : xs) s.mean += x / static_cast<double>(s.n);
  if (s.n < 2) {
    s.half_width = std::numeric_limits<double>::quiet_NaN();
    return s;
  }
  double var = 0.0;
  for (double x : xs) var += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(var / static_cast<double>(s.n - 1));
  const double dof = static_cast<double>(s.n - 1);
  s.half_width = student_t_quantile(0.5 + 0.5 * confidence, dof) * s.sd / std::sqrt(static_cast<double>(s.n));
  return s;
}

MeanDifference mean_difference(const std::vector<double>& a, const std::vector<double>& b, double confidence) {
  const SampleMean sa = sample_mean(a, confidence), sb = sample_mean(b, confidence);
  MeanDifference d;
  d.difference = sa.mean - sb.mean;
  if (sa.n < 2 || sb.n < 2) {
    d.half_width = d.dof = std::numeric_limits<double>::quiet_NaN();
    return d;
  }
  const double va = sa.sd * sa.sd / static_cast<double>(sa.n), vb = sb.sd * sb.sd / static_cast<double>(sb.n);
  const double se2 = va + vb;
  if (se2 == 0.0) {  // both samples constant: no spread, an exact difference
    d.dof = static_cast<double>(sa.n + sb.n - 2);
    return d;
  }
  d.dof = se2 * se2 / (va * va / static_cast<double>(sa.n - 1) + vb * vb / static_cast<double>(sb.n - 1));
  d.half_width = student_t_quantile(0.5 + 0.5 * confidence, d.dof) * std::sqrt(se2);
  return d;
}

}  // namespace ovaldem::run
