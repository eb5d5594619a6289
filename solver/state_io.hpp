#pragma once
// Binary state files: everything needed to continue a run bit for bit or to
// re-render a frame later.
//
// Layout (little-endian, as written by this machine; version 3):
//   8 bytes   magic "OVALDEM\0"
//   u32       format version (3; 1 and 2 are still read)
//   u32       content flags (bit 0: a shear test is in progress)
//   World     parameters (WorldParams, field by field as f64/u8), time (f64),
//             step count (i64), particles (count u64, then every array of
//             Particles in declaration order, each as count values, in the
//             order the world stores them: the id array says which is which),
//             the two plates (scalars, then spring and touching arrays), the
//             neighbour list (skin, width, rebuild count, built positions,
//             [v2] built angles and the turn limit (f64), the pair records
//             with their contact history)
//   Shear     (flag bit 0) ShearParams, strain path travelled, height, mean
//             diameter, reference x (unwrapped), y and theta of every element
//             by id, [v3] the world's step count when the shear began (i64),
//             the stress-control parameters (waveform u32, csr, sigma_v0,
//             frequency, servo gain, integral time and rate cap, the two
//             liquefaction criteria, f64) and trackers (cycle i32, gamma's
//             extremes, the cycles at which each criterion was met, the
//             servo's integral, f64), gravity during shear (u8)
// Arrays are a u64 count followed by the raw values. Readers check the magic,
// the version and every count, and name the file in their errors.

#include <optional>
#include <string>
#include <vector>

#include "solver/shear_test.hpp"
#include "solver/world.hpp"

namespace ovaldem {

struct SavedState {
  World world;
  std::optional<ShearState> shear;
};

// Throws std::runtime_error naming the path when it cannot be written.
// Writes to a temporary name and renames, so a file is never half-written.
void save_state(const std::string& path, const World& world, const ShearTest* shear = nullptr);

// Throws std::runtime_error naming the path on a missing, truncated or
// foreign file.
SavedState load_state(const std::string& path);

// The state files (*.bin, *.state) in a directory, sorted by name (the order
// they were written in). Throws std::runtime_error naming the directory when
// it cannot be read or holds none.
std::vector<std::string> state_files(const std::string& dir);

}  // namespace ovaldem
