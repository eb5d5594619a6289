// SPDX-License-Identifier: MIT
#pragma once
// Binary state files: everything needed to continue a run bit for bit or to
// re-render a frame later.
//
// Layout, version 8: little-endian, fixed-width values written one by one
// (no structs, no padding: identical states give identical files). bool is
// u8 (0 or 1), an enum its underlying i32, int i32, long i64, double f64; an
// array is a u64 count and then its values.
//   8 bytes   magic "OVALDEM\0"
//   u32       format version (8; 1 to 7 are still read)
//   u32       content flags (bit 0: a shear test is in progress)
//   u64       the file's length in bytes (so a truncated file says so)
//   World     parameters (WorldParams: width, thickness, density, dt,
//             gravity x, y, skin; the particle and the wall ContactParams:
//             kn, kt, eta_n, eta_t, friction_deg, cohesion, no_tension,
//             rolling friction, stiffness and damping; the geometry guard's
//             ratio), the energy ledger (plate work, normal and tangential
//             damping, sliding, rolling), time (f64), step
//             count (i64), particles (count u64, then every array of
//             Particles in declaration order, each as count values, in the
//             order the world stores them: the id array says which is
//             which), the two plates (scalars, then
//             spring, touching and rolling-spring arrays), the neighbour list (skin, width,
//             rebuild count, built positions and angles, the turn limit (f64),
//             the pairs: count u64, then per pair i, j (i32), shift, spring,
//             the warm start nx, ny, inv_sa, inv_sb, inv_g2 (f64), touching,
//             then the rolling springs as one array)
//   Shear     (flag bit 0) ShearParams (loading, strain_rate, final_strain,
//             amplitude, cycles, glue_reach), strain path travelled, height,
//             mean diameter, reference x (unwrapped), y and theta of every
//             element by id, the world's step count when the shear began
//             (i64), the stress-control parameters (waveform, csr, sigma_v0,
//             frequency, servo gain, integral time and rate cap, the two
//             liquefaction criteria) and trackers (cycle, gamma's extremes,
//             the cycles at which each criterion was met, the servo's
//             integral), gravity during shear, the energy guard's limit,
//             whether the balance has its reference and that reference
//             (kinetic, elastic, potential energy), the stress servo's
//             filter time and the filtered tau it reads
//   u32       CRC-32 (IEEE, as zlib) of every byte before it
// Versions 1-7 have no servo filter (read as 0: unfiltered, as they ran);
// 1-6 no rolling law, springs or ledger column (read as none).
// Versions 1-5 have the last step's net forces (fx, fy, torque) after the
// angular velocities (read and dropped: a step's forces are not state).
// Versions 1-4 have the old guard's overlap fraction where 5 has the ratio
// (read and dropped: the default guard) and no ledger or energy fields (the
// balance counts from the next sample). Versions 1-3 have no length and no
// checksum, write a pair as a padded 72-byte record and the shear
// parameters as a padded 48-byte one; 1 lacks the built angles and the turn
// limit, 1 and 2 everything after the reference arrays. Readers check the
// magic, the version, the length, the checksum, every count and the values
// the solver indexes with, and name the file in their errors.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "solver/shear_test.hpp"
#include "solver/world.hpp"

namespace ovaldem::solver {

struct SavedState {
  World world;
  std::optional<ShearState> shear;
};

// Throws std::runtime_error naming the path when it cannot be written.
// Writes to a temporary name and renames, so a file is never half-written.
void save_state(const std::string& path, const World& world, const ShearTest* shear = nullptr);

// Throws std::runtime_error naming the path on a missing, truncated,
// damaged or foreign file.
SavedState load_state(const std::string& path);
// The same from a file's bytes; `path` names it in errors.
SavedState parse_state(std::string_view bytes, const std::string& path);

// The state files (*.bin, *.state) in a directory, sorted by name (the order
// they were written in). Throws std::runtime_error naming the directory when
// it cannot be read or holds none.
std::vector<std::string> state_files(const std::string& dir);

}  // namespace ovaldem::solver
