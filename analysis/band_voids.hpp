// SPDX-License-Identifier: MIT
#pragma once
// The void ratio inside a shear band against outside it: Iwashita and Oda
// (1998) found large voids inside the band of sheared disks with rolling
// resistance, which disks without it lack and ellipses have (Mahmood and
// Iwashita 2009). Each free element counts where its centre lies, its area
// pi a b; the band is the strip of the given height about its centre, the
// outside the rest of the specimen between the glued layers' mean centre
// heights (where the Love-Weber stress is taken: World::stress_height),
// across the periodic width:
//   e = (strip area - element area) / element area.

#include "solver/snapshot.hpp"

namespace ovaldem::analysis {

struct BandVoids {
  double inside = 0.0, outside = 0.0;  // void ratios
  int elements_inside = 0, elements_outside = 0;
};

// centre, height [m]: the band's centre (a height in the world) and its
// height. Throws std::invalid_argument where either part holds no element
// (a band wider than the specimen, or one outside it).
BandVoids band_void_ratios(const solver::Snapshot& s, double centre, double height);

}  // namespace ovaldem::analysis
