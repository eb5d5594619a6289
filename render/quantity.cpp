// SPDX-License-Identifier: MIT
#include "render/quantity.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "analysis/shear_zone.hpp"

namespace ovaldem::render {

namespace {

// Every quantity a figure can colour by, once (render, movie, the viewer and
// the exports list these).
const QuantityInfo kQuantities[] = {
    {Quantity::kUx, "ux", "horizontal displacement u_x [mm]", "u\xe2\x82\x93 [mm]", 1e3, true, false, false, {}},
    {Quantity::kUy, "uy", "vertical displacement u_y [mm]", "u\xe1\xb5\xa7 [mm]", 1e3, true, false, false, {}},
    {Quantity::kDisplacement, "u", "displacement |u| [mm]", "|u| [mm]", 1e3, true, false, false, {}},
    {Quantity::kRotation,
     "rotation",
     "rotation [deg]",
     "\xce\xb8 [deg]",
     180.0 / std::numbers::pi,
     true,
     false,
     false,
     {}},
    // The active band: u_x over the window as a share of the top plate's
    // displacement over it (0 with the bottom plate, 1 with the top) ...
    {Quantity::kDux, "dux", "u_x over the strain window / the top plate's displacement over it",
     "\xce\x94u\xe2\x82\x93/\xce\x94U", 1.0, true, false, true, std::pair{0.0, 1.0}},
    // ... and the rotation over it per mean diameter d of the top plate's
    // travel, d dtheta / dU: -1 is a disk of diameter d rolling without
    // slip between the plates, the most one contact's rolling can give.
    {Quantity::kDrotation, "drotation",
     "rotation over the strain window x mean diameter / the top plate's displacement over it",
     "d \xce\x94\xce\xb8/\xce\x94U", 1.0, true, false, true, std::pair{-1.0, 1.0}},
    {Quantity::kSpeed, "speed", "speed [mm/s]", "|v| [mm/s]", 1e3, false, false, false, {}},
    {Quantity::kCoordination, "coordination", "contacts per element", "contacts", 1.0, false, false, false, {}},
    // Love-Weber stress of the element (contact_network.hpp), compressive positive.
    {Quantity::kMeanStress,
     "mean-stress",
     "mean stress of the element (sxx + syy)/2 [kPa]",
     "p [kPa]",
     1e-3,
     false,
     true,
     false,
     {}},
    {Quantity::kDeviatoricStress,
     "deviatoric-stress",
     "deviatoric stress of the element, Mohr radius [kPa]",
     "q [kPa]",
     1e-3,
     false,
     true,
     false,
     {}},
    {Quantity::kContactForce,
     "force",
     "largest contact force on the element [N]",
     "|f| [N]",
     1.0,
     false,
     true,
     false,
     {}},
};

}  // namespace

QuantityInfo info(Quantity q) {
  for (const QuantityInfo& i : kQuantities)
    if (i.quantity == q) return i;
  throw std::logic_error("quantity without an entry in kQuantities");
}

std::vector<std::string> quantity_keys() {
  std::vector<std::string> keys;
  for (const QuantityInfo& i : kQuantities) keys.emplace_back(i.key);
  return keys;
}

std::string default_colormap(Quantity q) { return q == Quantity::kDrotation ? "coolwarm" : "viridis"; }

Quantity parse_quantity(const std::string& key) {
  std::string all;
  for (const QuantityInfo& i : kQuantities) {
    if (key == i.key) return i.quantity;
    all += (all.empty() ? "" : ", ") + std::string(i.key);
  }
  throw std::invalid_argument("unknown quantity '" + key + "' (use " + all + ")");
}

std::vector<double> element_values(const solver::Snapshot& s, Quantity q) {
  if (info(q).contacts && s.network.stress.size() != s.size())
    throw std::invalid_argument(std::string("colouring by ") + info(q).key +
                                " needs the contact forces, and this snapshot has none");
  if (info(q).window && !s.window)
    throw std::invalid_argument(std::string("colouring by ") + info(q).key +
                                " needs a strain window (--window STRAIN), and this snapshot has none");
  // A window in which the top plate did not move (the first frame of a
  // shear) has no increments to share out: zero.
  const double top_dx = s.window ? s.window->top_dx : 0.0;
  const double per_travel = top_dx != 0.0 ? 1.0 / top_dx : 0.0;
  const double d = q == Quantity::kDrotation ? analysis::mean_diameter(s) : 0.0;
  std::vector<double> v(s.size());
  const double scale = info(q).scale;
  for (std::size_t i = 0; i < s.size(); ++i) {
    switch (q) {
      case Quantity::kUx:
        v[i] = s.ux[i];
        break;
      case Quantity::kUy:
        v[i] = s.uy[i];
        break;
      case Quantity::kDisplacement:
        v[i] = std::hypot(s.ux[i], s.uy[i]);
        break;
      case Quantity::kRotation:
        v[i] = s.rotation[i];
        break;
      case Quantity::kDux:
        v[i] = s.ux[i] * per_travel;
        break;
      case Quantity::kDrotation:
        v[i] = s.rotation[i] * d * per_travel;
        break;
      case Quantity::kSpeed:
        v[i] = std::hypot(s.vx[i], s.vy[i]);
        break;
      case Quantity::kCoordination:
        v[i] = s.coordination[i];
        break;
      case Quantity::kMeanStress:
        v[i] = s.network.stress[i].mean();
        break;
      case Quantity::kDeviatoricStress:
        v[i] = s.network.stress[i].deviatoric();
        break;
      case Quantity::kContactForce:
        v[i] = s.network.force[i];
        break;
    }
    v[i] *= scale;
  }
  return v;
}

}  // namespace ovaldem::render
