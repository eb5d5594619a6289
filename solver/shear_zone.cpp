#include "solver/shear_zone.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace ovaldem {

double mean_diameter(const Snapshot& s) {
  double sum = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) sum += 2.0 * std::sqrt(s.a[i] * s.b[i]);
  return s.size() ? sum / static_cast<double>(s.size()) : 0.0;
}

Profile displacement_profile(const Snapshot& s, double bin) {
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
      sum[static_cast<std::size_t>(k)] += share * s.ux[i];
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

std::optional<BandWidth> snapshot_band(const Snapshot& s, double bin_diameters) {
  if (!s.has_reference || s.size() == 0) return std::nullopt;
  const double d = mean_diameter(s);
  try {
    const BandWidth b = measure_band(displacement_profile(s, bin_diameters * d));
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

// Least squares for u = A + B erf((y - c)/w) by Gauss-Newton with step halving.
void fit_erf(const Profile& p, double& A, double& B, double& c, double& w) {
  auto residual = [&](double a, double b, double cc, double ww) {
    double r2 = 0.0;
    for (std::size_t k = 0; k < p.y.size(); ++k) {
      const double r = a + b * std::erf((p.y[k] - cc) / ww) - p.ux[k];
      r2 += r * r;
    }
    return r2;
  };
  double best = residual(A, B, c, w);
  for (int it = 0; it < 200; ++it) {
    // Normal equations J^T J dx = -J^T r for (A, B, c, w).
    double JTJ[4][4] = {}, JTr[4] = {};
    for (std::size_t k = 0; k < p.y.size(); ++k) {
      const double z = (p.y[k] - c) / w, e = std::erf(z);
      const double g = 2.0 / std::sqrt(std::numbers::pi) * std::exp(-z * z);
      const double J[4] = {1.0, e, -B * g / w, -B * g * z / w};
      const double r = A + B * e - p.ux[k];
      for (int i = 0; i < 4; ++i) {
        JTr[i] += J[i] * r;
        for (int j = 0; j < 4; ++j) JTJ[i][j] += J[i] * J[j];
      }
    }
    for (int i = 0; i < 4; ++i) JTJ[i][i] *= 1.0 + 1e-9;
    // Gaussian elimination.
    double M[4][5];
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) M[i][j] = JTJ[i][j];
      M[i][4] = -JTr[i];
    }
    bool singular = false;
    for (int col = 0; col < 4; ++col) {
      int piv = col;
      for (int r = col + 1; r < 4; ++r)
        if (std::abs(M[r][col]) > std::abs(M[piv][col])) piv = r;
      if (std::abs(M[piv][col]) < 1e-300) { singular = true; break; }
      for (int j = 0; j < 5; ++j) std::swap(M[col][j], M[piv][j]);
      for (int r = 0; r < 4; ++r) {
        if (r == col) continue;
        const double f = M[r][col] / M[col][col];
        for (int j = col; j < 5; ++j) M[r][j] -= f * M[col][j];
      }
    }
    if (singular) return;
    double dx[4];
    for (int i = 0; i < 4; ++i) dx[i] = M[i][4] / M[i][i];
    double step = 1.0, trial = best;
    double a2 = A, b2 = B, c2 = c, w2 = w;
    for (int h = 0; h < 30; ++h, step *= 0.5) {
      a2 = A + step * dx[0];
      b2 = B + step * dx[1];
      c2 = c + step * dx[2];
      w2 = w + step * dx[3];
      // The centre stays inside the profile: a band against a plate is half
      // an erf, and an unconstrained centre would run off beyond the plate.
      if (w2 <= 0.0 || c2 < p.y.front() || c2 > p.y.back()) continue;
      trial = residual(a2, b2, c2, w2);
      if (trial <= best) break;
    }
    if (!(trial <= best) || w2 <= 0.0 || c2 < p.y.front() || c2 > p.y.back()) return;
    const double change = std::abs(w2 - w) + std::abs(c2 - c);
    A = a2; B = b2; c = c2; w = w2;
    best = trial;
    if (change < 1e-12 * (std::abs(w) + std::abs(c) + 1e-30)) return;
  }
}

}  // namespace

BandWidth measure_band(const Profile& p) {
  const std::size_t n = p.y.size();
  if (n < 5) throw std::invalid_argument("the displacement profile has fewer than 5 bins: no band to measure");
  BandWidth out;
  const double u0 = p.ux.front(), u1 = p.ux.back();
  out.jump = u1 - u0;
  if (!(std::abs(out.jump) > 0.0)) throw std::invalid_argument("the displacement profile is flat: no band");
  const double sign = out.jump > 0.0 ? 1.0 : -1.0;

  // (a) FWHM of du/dy.
  std::vector<double> slope(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t a = k == 0 ? 0 : k - 1, b = k + 1 == n ? n - 1 : k + 1;
    slope[k] = sign * (p.ux[b] - p.ux[a]) / (p.y[b] - p.y[a]);
  }
  const std::size_t peak = static_cast<std::size_t>(std::max_element(slope.begin(), slope.end()) - slope.begin());
  const double half = 0.5 * slope[peak];
  double lo = p.y.front(), hi = p.y.back();
  for (std::size_t k = peak; k > 0; --k)
    if (slope[k - 1] < half) {
      const double t = (slope[k] - half) / (slope[k] - slope[k - 1]);
      lo = p.y[k] + t * (p.y[k - 1] - p.y[k]);
      break;
    }
  for (std::size_t k = peak; k + 1 < n; ++k)
    if (slope[k + 1] < half) {
      const double t = (slope[k] - half) / (slope[k] - slope[k + 1]);
      hi = p.y[k] + t * (p.y[k + 1] - p.y[k]);
      break;
    }
  out.fwhm = hi - lo;
  out.fwhm_lo = lo;
  out.fwhm_hi = hi;
  out.slope = slope;
  for (double& v : out.slope) v *= sign;

  // (b) 10%-90% of the jump.
  const double y10 = crossing(p, u0 + 0.1 * out.jump, true);
  const double y90 = crossing(p, u0 + 0.9 * out.jump, false);
  out.w10_90 = std::abs(y90 - y10);
  out.y10 = y10;
  out.y90 = y90;

  // (c) erf fit, started from (a) and (b).
  double A = 0.5 * (u0 + u1), B = 0.5 * out.jump, c = p.y[peak], w = std::max(out.w10_90 / 1.812, 1e-6);
  fit_erf(p, A, B, c, w);
  out.erf = w;
  out.centre = c;
  return out;
}

}  // namespace ovaldem
