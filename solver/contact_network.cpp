// SPDX-License-Identifier: MIT
#include "solver/contact_network.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace ovaldem::solver {

double Stress2::deviatoric() const { return std::hypot(0.5 * (xx - yy), xy); }

ContactNetwork contact_network(const World& world) {
  const World::Evaluation e = world.evaluate();  // the forces at the present positions; nothing moves
  const Particles& p = world.particles();
  const double w = world.params().width;
  const std::size_t n = p.size();
  std::vector<double> cx(n), cy(n);
  for (std::size_t s = 0; s < n; ++s) {
    cx[s] = p.x[s] - w * std::floor(p.x[s] / w);
    cy[s] = p.y[s];
  }

  ContactNetwork net;
  net.thickness = world.params().thickness;
  net.specimen = e.stress;
  net.fx.assign(n, 0.0);
  net.fy.assign(n, 0.0);
  net.force.assign(n, 0.0);
  std::vector<std::array<double, 4>> moment(n, {0.0, 0.0, 0.0, 0.0});  // sum f (x) r: xx, yy, xy, yx
  auto add = [&](std::size_t slot, double fx, double fy, double rx, double ry) {
    const auto id = static_cast<std::size_t>(p.id[slot]);
    net.fx[id] += fx;
    net.fy[id] += fy;
    moment[id][0] += fx * rx;
    moment[id][1] += fy * ry;
    moment[id][2] += fx * ry;
    moment[id][3] += fy * rx;
    net.force[id] = std::max(net.force[id], std::hypot(fx, fy));
  };

  const ContactPairs& pairs = e.pairs;
  const PairGeometry& g = e.geometry;
  const PairForces& f = e.forces;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (!(g.overlap[k] > 0.0)) continue;
    const auto i = static_cast<std::size_t>(pairs.i[k]), j = static_cast<std::size_t>(pairs.j[k]);
    Contact c;
    c.i = p.id[i];
    c.j = p.id[j];
    c.nx = g.nx[k];
    c.ny = g.ny[k];
    c.fx = f.fx[k];
    c.fy = f.fy[k];
    c.fn = -(c.fx * c.nx + c.fy * c.ny);
    c.ft = -c.fx * c.ny + c.fy * c.nx;
    c.overlap = g.overlap[k];
    // What turns i beyond the force's moment about its centre, with the
    // kernel's own expression (so exactly 0 without rolling resistance).
    c.rolling_torque = f.torque[k] - (g.ax[k] * c.fy - g.ay[k] * c.fx);
    c.x = cx[i] + g.ax[k];
    c.y = cy[i] + g.ay[k];
    // j's image near i: the two share the contact point.
    c.jx = c.x - g.bx[k];
    c.jy = c.y - g.by[k];
    c.shift = c.jx - cx[j];
    c.shift = std::abs(c.shift) < 0.5 * w ? 0.0 : std::copysign(w, c.shift);
    add(i, c.fx, c.fy, g.ax[k], g.ay[k]);
    add(j, -c.fx, -c.fy, g.bx[k], g.by[k]);
    net.contacts.push_back(c);
  }
  const std::vector<World::PlateContact>& plates = e.plates;
  for (std::size_t s = 0; s < n; ++s)
    for (int side = 0; side < 2; ++side) {
      const World::PlateContact& pc = plates[2 * s + static_cast<std::size_t>(side)];
      if (!pc.touching) continue;
      Contact c;
      c.i = p.id[s];
      c.j = side == 0 ? kBottomPlateId : kTopPlateId;
      c.nx = 0.0;
      c.ny = side == 0 ? -1.0 : 1.0;
      c.fx = pc.fx;
      c.fy = pc.fy;
      c.fn = -(c.fx * c.nx + c.fy * c.ny);
      c.ft = -c.fx * c.ny + c.fy * c.nx;
      c.overlap = pc.overlap;
      c.rolling_torque = pc.rolling_torque;
      c.x = c.jx = cx[s] + pc.ax;
      c.y = c.jy = cy[s] + pc.ay;
      add(s, c.fx, c.fy, pc.ax, pc.ay);
      net.contacts.push_back(c);
    }

  net.stress.resize(n);
  for (std::size_t s = 0; s < n; ++s) {
    const auto id = static_cast<std::size_t>(p.id[s]);
    const double volume = std::numbers::pi * p.semi_major[s] * p.semi_minor[s] * net.thickness;
    const auto& m = moment[id];
    net.stress[id] = {-m[0] / volume, -m[1] / volume, -0.5 * (m[2] + m[3]) / volume};
  }
  return net;
}

}  // namespace ovaldem::solver
