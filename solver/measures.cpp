#include "solver/measures.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "solver/world.hpp"

namespace ovaldem {

double kinetic_energy(const Particles& p) {
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    e += 0.5 * (p.mass[i] * (p.vx[i] * p.vx[i] + p.vy[i] * p.vy[i]) +
                p.inertia[i] * p.omega[i] * p.omega[i]);
  return e;
}

double packing_fraction(const Particles& p, double width, double y_lo, double y_hi, int nx,
                        int ny) {
  if (!(y_hi > y_lo) || nx <= 0 || ny <= 0) return 0.0;
  // Row-major bitmap of the strip; each element marks the samples inside it.
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), 0);
  const double hx = width / nx, hy = (y_hi - y_lo) / ny;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double a = p.semi_major[i];
    if (p.y[i] + a < y_lo || p.y[i] - a >= y_hi) continue;
    // Inverse shape matrix: (r^T M^-1 r <= 1) is the inside of the ellipse.
    const double det = p.m11[i] * p.m22[i] - p.m12[i] * p.m12[i];
    const double q11 = p.m22[i] / det, q12 = -p.m12[i] / det, q22 = p.m11[i] / det;
    const int j0 = std::max(0, static_cast<int>(std::floor((p.y[i] - a - y_lo) / hy)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::floor((p.y[i] + a - y_lo) / hy)));
    const int k0 = static_cast<int>(std::floor((p.x[i] - a) / hx));
    const int k1 = static_cast<int>(std::floor((p.x[i] + a) / hx));
    for (int j = j0; j <= j1; ++j) {
      const double ry = y_lo + (j + 0.5) * hy - p.y[i];
      for (int k = k0; k <= k1; ++k) {
        const double rx = (k + 0.5) * hx - p.x[i];
        if (q11 * rx * rx + 2.0 * q12 * rx * ry + q22 * ry * ry > 1.0) continue;
        const int kw = ((k % nx) + nx) % nx;  // periodic in x
        covered[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(kw)] = 1;
      }
    }
  }
  std::size_t count = 0;
  for (std::uint8_t c : covered) count += c;
  return static_cast<double>(count) / static_cast<double>(covered.size());
}

double surface_height(const Particles& p, double width, int columns) {
  std::vector<double> top(static_cast<std::size_t>(columns), 0.0);
  for (std::size_t i = 0; i < p.size(); ++i) {
    double x = std::fmod(p.x[i], width);
    if (x < 0) x += width;
    const auto c = std::min<std::size_t>(static_cast<std::size_t>(columns) - 1,
                                         static_cast<std::size_t>(x / width * columns));
    top[c] = std::max(top[c], p.y[i] + std::sqrt(p.m22[i]));
  }
  double sum = 0.0;
  for (double t : top) sum += t;
  return sum / columns;
}

double coordination_number(const World& world) {
  return 2.0 * world.contact_count() / static_cast<double>(world.particles().size());
}

std::uint64_t state_hash(const Particles& p) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const std::vector<double>& v) {
    for (double d : v) {
      std::uint64_t bits;
      std::memcpy(&bits, &d, sizeof bits);
      for (int b = 0; b < 8; ++b) {
        h ^= (bits >> (8 * b)) & 0xffu;
        h *= 1099511628211ull;
      }
    }
  };
  for (const auto* v : {&p.x, &p.y, &p.theta, &p.vx, &p.vy, &p.omega}) mix(*v);
  return h;
}

}  // namespace ovaldem
