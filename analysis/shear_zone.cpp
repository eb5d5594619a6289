// SPDX-License-Identifier: MIT
#include "analysis/shear_zone.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <stdexcept>

namespace ovaldem::analysis {

double mean_diameter(const solver::Snapshot& s) {
  double sum = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) sum += 2.0 * std::sqrt(s.a[i] * s.b[i]);
  return s.size() ? sum / static_cast<double>(s.size()) : 0.0;
}

namespace {

// The area-weighted mean of `value` (one per element) in bins of height
// about `bin` between the plates.
Profile area_profile(const solver::Snapshot& s, double bin, const std::vector<double>& value) {
  if (!(bin > 0.0)) throw std::invalid_argument("profile bin must be > 0 m");
  const double lo = s.y_bottom, hi = s.has_top ? s.y_top : lo + 1.0;
  const int n = std::max(1, static_cast<int>(std::floor((hi - lo) / bin)));
  const double h_bin = (hi - lo) / n;
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0), weight(static_cast<std::size_t>(n), 0.0);
  // Each element counts in every bin by the share of its area there, as the
  // pixels of a frame do: an ellipse's horizontal chords follow a half disk
  // in the height t = (y - y_c) / h (h its vertical half-extent), so the
  // share below t is (G(t) + pi/2) / pi with G(t) = t sqrt(1 - t^2) + asin t.
  auto G = [](double t) {
    t = std::clamp(t, -1.0, 1.0);
    return t * std::sqrt(1.0 - t * t) + std::asin(t);
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double sn = std::sin(s.theta[i]), cs = std::cos(s.theta[i]);
    const double h = std::sqrt(s.a[i] * s.a[i] * sn * sn + s.b[i] * s.b[i] * cs * cs);
    const int k0 = std::max(0, static_cast<int>(std::floor((s.y[i] - h - lo) / h_bin)));
    const int k1 = std::min(n - 1, static_cast<int>(std::floor((s.y[i] + h - lo) / h_bin)));
    for (int k = k0; k <= k1; ++k) {
      const double t1 = (lo + k * h_bin - s.y[i]) / h, t2 = (lo + (k + 1) * h_bin - s.y[i]) / h;
      const double share = (G(t2) - G(t1)) / std::numbers::pi;
      sum[static_cast<std::size_t>(k)] += share * value[i];
      weight[static_cast<std::size_t>(k)] += share;
    }
  }
  Profile p;
  for (int k = 0; k < n; ++k)
    if (weight[static_cast<std::size_t>(k)] > 1e-9) {
      p.y.push_back(lo + (k + 0.5) * h_bin);
      p.ux.push_back(sum[static_cast<std::size_t>(k)] / weight[static_cast<std::size_t>(k)]);
    }
  return p;
}

}  // namespace

Profile displacement_profile(const solver::Snapshot& s, double bin) { return area_profile(s, bin, s.ux); }

Profile rotation_profile(const solver::Snapshot& s, double bin) {
  std::vector<double> magnitude(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) magnitude[i] = std::abs(s.rotation[i]);
  return area_profile(s, bin, magnitude);
}

std::optional<BandWidth> snapshot_band(const solver::Snapshot& s, double bin_diameters, const BandWidth* previous) {
  if (!s.has_reference || s.size() == 0) return std::nullopt;
  const double d = mean_diameter(s);
  try {
    const BandWidth b = measure_band(displacement_profile(s, bin_diameters * d), previous);
    if (std::abs(b.jump) < 0.01 * d) return std::nullopt;
    return b;
  } catch (const std::invalid_argument&) {  // too few bins, or flat
    return std::nullopt;
  }
}

namespace {

// Height where the piecewise-linear profile first reaches `level`, scanning
// from index `from` in direction `dir`.
double crossing(const Profile& p, double level, bool from_bottom) {
  const std::size_t n = p.y.size();
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const std::size_t a = from_bottom ? k : n - 1 - k, b = from_bottom ? k + 1 : n - 2 - k;
    const double ua = p.ux[a] - level, ub = p.ux[b] - level;
    if ((ua <= 0.0 && ub >= 0.0) || (ua >= 0.0 && ub <= 0.0)) {
      const double t = ua == ub ? 0.5 : ua / (ua - ub);
      return p.y[a] + t * (p.y[b] - p.y[a]);
    }
  }
  return from_bottom ? p.y.front() : p.y.back();
}

// A model of four parameters q of a profile: its value at y and, in `grad`,
// the derivatives in q.
using Model = std::function<double(double y, const double* q, double* grad)>;

// Bounds on the four parameters (infinite where there are none).
struct Bounds {
  double lo[4], hi[4];
};

// Least squares of `model` over the profile from q, by Gauss-Newton kept
// inside the bounds: a parameter at a bound whose step would leave it is
// held there while the others take their step (a band against a plate has
// its centre at the plate and still a width to find), and every trial point
// is projected into the bounds, its step halved until the fit improves.
// Returns the sum of squared residuals at the end.
double least_squares(const Profile& p, const Model& model, const Bounds& bounds, double* q) {
  auto residual = [&](const double* qq) {
    double r2 = 0.0, grad[4];
    for (std::size_t k = 0; k < p.y.size(); ++k) {
      const double r = model(p.y[k], qq, grad) - p.ux[k];
      r2 += r * r;
    }
    return r2;
  };
  double best = residual(q);
  for (int it = 0; it < 200; ++it) {
    // Normal equations J^T J dx = -J^T r.
    double JTJ[4][4] = {}, JTr[4] = {};
    for (std::size_t k = 0; k < p.y.size(); ++k) {
      double J[4];
      const double r = model(p.y[k], q, J) - p.ux[k];
      for (int i = 0; i < 4; ++i) {
        JTr[i] += J[i] * r;
        for (int j = 0; j < 4; ++j) JTJ[i][j] += J[i] * J[j];
      }
    }
    for (int i = 0; i < 4; ++i) JTJ[i][i] *= 1.0 + 1e-9;
    bool held[4] = {false, false, false, false};
    double dx[4] = {0.0, 0.0, 0.0, 0.0};
    for (int round = 0; round < 4; ++round) {
      // Gaussian elimination, the held parameters' rows made dx_i = 0.
      double M[4][5];
      for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) M[i][j] = held[i] || held[j] ? (i == j ? 1.0 : 0.0) : JTJ[i][j];
        M[i][4] = held[i] ? 0.0 : -JTr[i];
      }
      for (int col = 0; col < 4; ++col) {
        int piv = col;
        for (int r = col + 1; r < 4; ++r)
          if (std::abs(M[r][col]) > std::abs(M[piv][col])) piv = r;
        if (std::abs(M[piv][col]) < 1e-300) return best;  // singular
        for (int j = 0; j < 5; ++j) std::swap(M[col][j], M[piv][j]);
        for (int r = 0; r < 4; ++r) {
          if (r == col) continue;
          const double f = M[r][col] / M[col][col];
          for (int j = col; j < 5; ++j) M[r][j] -= f * M[col][j];
        }
      }
      for (int i = 0; i < 4; ++i) dx[i] = M[i][4] / M[i][i];
      bool more = false;
      for (int i = 0; i < 4; ++i)
        if (!held[i] && ((q[i] <= bounds.lo[i] && dx[i] < 0.0) || (q[i] >= bounds.hi[i] && dx[i] > 0.0)))
          held[i] = more = true;
      if (!more) break;
    }
    double step = 1.0, trial = best, q2[4];
    bool taken = false;
    for (int h = 0; h < 30; ++h, step *= 0.5) {
      for (int i = 0; i < 4; ++i) q2[i] = std::clamp(q[i] + step * dx[i], bounds.lo[i], bounds.hi[i]);
      trial = residual(q2);
      if (trial <= best) {
        taken = true;
        break;
      }
    }
    if (!taken) return best;
    const double change = std::abs(q2[2] - q[2]) + std::abs(q2[3] - q[3]);
    for (int i = 0; i < 4; ++i) q[i] = q2[i];
    best = trial;
    if (change < 1e-12 * (std::abs(q[2]) + std::abs(q[3]) + 1e-30)) return best;
  }
  return best;
}

// u = A + B erf((y - c)/w), q = (A, B, c, w). The centre stays inside the
// profile: a band against a plate is half an erf, and an unconstrained
// centre would run off beyond the plate. Returns the squared residual.
double fit_erf(const Profile& p, double& A, double& B, double& c, double& w) {
  const Model erf_model = [](double y, const double* q, double* J) {
    const double z = (y - q[2]) / q[3], e = std::erf(z);
    const double g = 2.0 / std::sqrt(std::numbers::pi) * std::exp(-z * z);
    J[0] = 1.0;
    J[1] = e;
    J[2] = -q[1] * g / q[3];
    J[3] = -q[1] * g * z / q[3];
    return q[0] + q[1] * e;
  };
  double q[4] = {A, B, c, w};
  const double span = p.y.back() - p.y.front();
  const Bounds bounds{{-INFINITY, -INFINITY, p.y.front(), 1e-9 * span}, {INFINITY, INFINITY, p.y.back(), INFINITY}};
  const double r2 = least_squares(p, erf_model, bounds, q);
  A = q[0];
  B = q[1];
  c = q[2];
  w = q[3];
  return r2;
}

// How much less squared residual a fit from another start must leave than
// the first start's to be taken (measure_band (c)).
constexpr double kErfMargin = 0.1;

// The bins' heights where the slope is at least half of its highest, as
// runs of bins: each run is a peak of the shear (a band), its highest bin
// the candidate. As for the FWHM's edges, one bin under half does not end a
// run (two do): else a run that one profile holds whole, another a percent
// off splits in two, and the tracked peak jumps to the other half.
std::vector<std::size_t> slope_peaks(const std::vector<double>& slope) {
  const double half = 0.5 * *std::max_element(slope.begin(), slope.end());
  const std::size_t n = slope.size();
  auto in_run = [&](std::size_t k) { return slope[k] >= half || (k + 1 < n && slope[k + 1] >= half); };
  std::vector<std::size_t> peaks;
  for (std::size_t k = 0; k < n;) {
    if (slope[k] < half) {
      ++k;
      continue;
    }
    std::size_t top = k;
    for (; k < n && in_run(k); ++k)
      if (slope[k] > slope[top]) top = k;
    peaks.push_back(top);
  }
  return peaks;
}

}  // namespace

BandWidth measure_band(const Profile& p, const BandWidth* previous) {
  const std::size_t n = p.y.size();
  if (n < 5) throw std::invalid_argument("the displacement profile has fewer than 5 bins: no band to measure");
  BandWidth out;
  const double u0 = p.ux.front(), u1 = p.ux.back();
  out.jump = u1 - u0;
  if (!(std::abs(out.jump) > 0.0)) throw std::invalid_argument("the displacement profile is flat: no band");
  const double sign = out.jump > 0.0 ? 1.0 : -1.0;

  std::vector<double> slope(n, 0.0);  // du/dy, central differences, positive across the band
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? n - 1 : k + 1;
    slope[k] = sign * (p.ux[b] - p.ux[a]) / (p.y[b] - p.y[a]);
  }
  const std::size_t highest = static_cast<std::size_t>(std::max_element(slope.begin(), slope.end()) - slope.begin());

  // (b) 10%-90% of the jump.
  const double y10 = crossing(p, u0 + 0.1 * out.jump, true);
  const double y90 = crossing(p, u0 + 0.9 * out.jump, false);
  out.w10_90 = std::abs(y90 - y10);
  out.y10 = y10;
  out.y90 = y90;

  // (c) erf fit, from several starts (each with the 10-90 width): the
  // previous window's centre (the band is tracked) or else the highest
  // slope, then every peak (below). Another start's fit is taken only where
  // it leaves a tenth less of squared residual than the first start's: a
  // band against a plate, or two near-equal bands, leave fits of near-equal
  // residual with different widths, and the codec's or one window's noise
  // must not choose among them.
  const std::vector<std::size_t> peaks = slope_peaks(slope);
  std::vector<double> starts{previous ? std::clamp(previous->centre, p.y.front(), p.y.back()) : p.y[highest]};
  if (previous) starts.push_back(p.y[highest]);
  for (const std::size_t k : peaks) starts.push_back(p.y[k]);
  double first = INFINITY, best = INFINITY;
  for (const double c0 : starts) {
    double A = 0.5 * (u0 + u1), B = 0.5 * out.jump, c = c0, w = std::max(out.w10_90 / 1.812, 1e-6);
    const double r2 = fit_erf(p, A, B, c, w);
    if (first == INFINITY) first = r2;
    if (best == INFINITY || (r2 < best && r2 < (1.0 - kErfMargin) * first)) {
      best = r2;
      out.erf = w;
      out.centre = c;
    }
  }
  const double c = out.centre;

  // (a) FWHM of du/dy about one peak: of the peaks at least half as high
  // as the highest, the one nearest the previous window's (tracked), else
  // the one nearest the erf centre. Two near-equal peaks (two bands) then
  // give one answer that stays from window to window, and a peak is left
  // only when it falls under half of the other.
  const double anchor = previous ? previous->peak : c;
  std::size_t peak = highest;
  for (const std::size_t k : peaks)
    if (std::abs(p.y[k] - anchor) < std::abs(p.y[peak] - anchor)) peak = k;
  const double half = 0.5 * slope[peak];
  // An edge is where the slope falls under half for two bins running: a
  // dip of one bin (one row of grains) near half the peak does not end the
  // band, or frame and particles, one a percent off the other, would
  // measure bands of a few diameters and of twenty.
  auto below = [&](std::size_t k) { return slope[k] < half; };
  double lo = p.y.front(), hi = p.y.back();
  for (std::size_t k = peak; k > 0; --k)
    if (below(k - 1) && (k < 2 || below(k - 2))) {
      const double t = (slope[k] - half) / (slope[k] - slope[k - 1]);
      lo = p.y[k] + t * (p.y[k - 1] - p.y[k]);
      break;
    }
  for (std::size_t k = peak; k + 1 < n; ++k)
    if (below(k + 1) && (k + 2 >= n || below(k + 2))) {
      const double t = (slope[k] - half) / (slope[k] - slope[k + 1]);
      hi = p.y[k] + t * (p.y[k + 1] - p.y[k]);
      break;
    }
  out.fwhm = hi - lo;
  out.fwhm_lo = lo;
  out.fwhm_hi = hi;
  out.peak = p.y[peak];
  out.slope = slope;
  for (double& v : out.slope) v *= sign;
  return out;
}

double rotation_width(const Profile& p) {
  const std::size_t n = p.y.size();
  if (n < 5) throw std::invalid_argument("the rotation profile has fewer than 5 bins: no band to measure");
  std::vector<double> sorted = p.ux;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t top = static_cast<std::size_t>(std::max_element(p.ux.begin(), p.ux.end()) - p.ux.begin());
  const double background = sorted[n / 4], height = p.ux[top] - background;
  if (!(height > 0.0)) throw std::invalid_argument("the rotation profile is flat: no band");
  // Started from the highest bin and the half-height width of the excess.
  std::size_t k0 = top, k1 = top;
  while (k0 > 0 && p.ux[k0 - 1] - background >= 0.5 * height) --k0;
  while (k1 + 1 < n && p.ux[k1 + 1] - background >= 0.5 * height) ++k1;
  const double bin = (p.y.back() - p.y.front()) / static_cast<double>(n - 1);
  double q[4] = {background, height, p.y[top], std::max(bin, (p.y[k1] - p.y[k0] + bin) / 2.3548)};
  const Model gauss = [](double y, const double* q, double* J) {
    const double z = (y - q[2]) / q[3], g = std::exp(-0.5 * z * z);
    J[0] = 1.0;
    J[1] = g;
    J[2] = q[1] * g * z / q[3];
    J[3] = q[1] * g * z * z / q[3];
    return q[0] + q[1] * g;
  };
  // The band lies between the plates and is narrower than the specimen.
  const double span = p.y.back() - p.y.front();
  const Bounds bounds{{-INFINITY, 1e-300, p.y.front(), 1e-9 * span}, {INFINITY, INFINITY, p.y.back(), span}};
  least_squares(p, gauss, bounds, q);
  return q[3];
}

}  // namespace ovaldem::analysis
