// SPDX-License-Identifier: MIT
#pragma once
// Shear-zone width from a horizontal displacement profile u_x(y) averaged
// over x (paper section 4.1: "the ratio of width of shear zone to the mean
// diameter ... about 7.5 and 4.5 for circular and oval elements"). Three
// definitions, all in metres:
//  (a) fwhm:  full width at half maximum of du_x/dy (the peak of the
//             derivative of the binned profile, central differences);
//  (b) w10_90: the height over which u_x climbs from 10% to 90% of its jump
//             between the lowest and the highest bin;
//  (c) erf:   the width parameter w of a least-squares fit
//             u_x = A + B erf((y - c) / w); for an erf profile
//             fwhm = 2 sqrt(ln 2) w = 1.665 w and w10_90 = 1.812 w.
// The band's centre is the fit's c, kept inside the profile (a band against
// a plate is fitted as the part of an erf that fits in the specimen).
// And from the elements' rotations (an incremental field's, over a strain
// window: analysis/strain_window.hpp):
//  (d) rotation: the standard deviation s of a least-squares Gaussian
//             |dtheta|(y) = r0 + R exp(-(y - c)^2 / (2 s^2)) over its
//             background r0; the spin of a continuum sheared in an erf
//             band is du_x/dy / 2, a Gaussian of s = w / sqrt(2).

#include <optional>
#include <string>
#include <vector>

#include "solver/snapshot.hpp"

namespace ovaldem::analysis {

struct Profile {
  std::vector<double> y, ux;  // bin centres [m], mean u_x [m]; empty bins dropped
};

struct BandWidth {
  double fwhm = 0.0, w10_90 = 0.0, erf = 0.0;  // [m]
  double centre = 0.0;                         // [m]
  double jump = 0.0;                           // u_x(top) - u_x(bottom) [m]
  double y10 = 0.0, y90 = 0.0;                 // where u_x reaches 10% and 90% [m]
  double fwhm_lo = 0.0, fwhm_hi = 0.0;         // edges of the half maximum [m]
  double peak = 0.0;                           // the height of the peak the fwhm is of [m]
  std::vector<double> slope;                   // du_x/dy at the bins [-]
};

// Area-weighted mean u_x of the elements (glued layers included, as a frame
// shows them) in bins of height about `bin` [m] between the plates.
Profile displacement_profile(const solver::Snapshot& s, double bin);

// Throws std::invalid_argument when the profile is too short or flat to
// have a band (fewer than 5 bins, or no displacement jump). With the band
// of the previous window of a sequence, the band is tracked: the erf fit
// starts from its centre, and the fwhm is of the peak nearest its peak
// (docs/shear-band.md "Shear-zone width": two bands of near-equal slope).
BandWidth measure_band(const Profile& p, const BandWidth* previous = nullptr);

// The area-weighted mean |rotation| of the elements in bins (as
// displacement_profile), in the profile's `ux`.
Profile rotation_profile(const solver::Snapshot& s, double bin);
// (d) above [m]. Throws std::invalid_argument for fewer than 5 bins or a
// flat profile.
double rotation_width(const Profile& p);

// Mean equivalent diameter sqrt(4 A B) of the elements [m].
double mean_diameter(const solver::Snapshot& s);

// The band of a sheared snapshot from its particles, in bins of
// `bin_diameters` mean diameters; none without a shear reference, or while the displacement jump
// is under 1% of a mean diameter (before the shear there is no band, only
// the noise of settling).
std::optional<BandWidth> snapshot_band(const solver::Snapshot& s, double bin_diameters = 1.0,
                                       const BandWidth* previous = nullptr);

}  // namespace ovaldem::analysis
