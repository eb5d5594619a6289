// SPDX-License-Identifier: MIT
#include "solver/snapshot.hpp"

#include <cmath>

namespace ovaldem::solver {

Snapshot make_snapshot(const World& world, const ShearState* reference, const std::string& case_name) {
  const Particles& p = world.particles();
  const double w = world.params().width;
  Snapshot s;
  s.case_name = case_name;
  s.step = world.step_count();
  s.time = world.time();
  s.width = w;
  s.y_bottom = world.bottom().y;
  s.y_top = world.top().y;
  s.has_top = world.top().active;
  s.has_reference = reference != nullptr;
  s.gamma = reference ? world.top().x / reference->height : 0.0;
  s.top_x = reference ? world.top().x : 0.0;
  const double area = w * world.params().thickness;
  s.tau = -world.top().boundary_fx() / area;
  s.sigma_v = world.top().boundary_fy() / area;
  // Per element in the order of the stable ids, wherever they are stored.
  const std::size_t n = p.size();
  std::vector<int> contacts(n, 0);
  const ContactPairs& pairs = world.neighbors().pairs();
  for (std::size_t k = 0; k < pairs.size(); ++k)
    if (pairs.touching[k]) {
      ++contacts[static_cast<std::size_t>(pairs.i[k])];
      ++contacts[static_cast<std::size_t>(pairs.j[k])];
    }
  for (std::size_t id = 0; id < n; ++id) {
    const std::size_t i = world.slot_of(static_cast<std::int32_t>(id));
    const double x = p.x[i] - w * std::floor(p.x[i] / w);
    s.x.push_back(x);
    s.y.push_back(p.y[i]);
    s.theta.push_back(p.theta[i]);
    s.a.push_back(p.semi_major[i]);
    s.b.push_back(p.semi_minor[i]);
    s.vx.push_back(p.vx[i]);
    s.vy.push_back(p.vy[i]);
    s.omega.push_back(p.omega[i]);
    s.layer.push_back(p.layer[i]);
    s.coordination.push_back(contacts[i]);
    if (reference) {
      s.ux.push_back(p.x[i] + p.image[i] * w - reference->x0[id]);
      s.uy.push_back(p.y[i] - reference->y0[id]);
      s.rotation.push_back(p.theta[i] - reference->theta0[id]);
    } else {
      s.ux.push_back(0.0);
      s.uy.push_back(0.0);
      s.rotation.push_back(0.0);
    }
  }
  s.network = contact_network(world);
  return s;
}

}  // namespace ovaldem::solver
