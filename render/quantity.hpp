// SPDX-License-Identifier: MIT
#pragma once
// The quantities an element can be coloured by: one registry of their keys,
// labels, units and needs (a shear reference, the contact forces, a strain
// window), which the figure, movies, the viewer's menu, the CLI's
// --color-by and `ovaldem band`'s checks all read; and each element's value.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "solver/snapshot.hpp"

namespace ovaldem::render {

enum class Quantity {
  kUx,
  kUy,
  kDisplacement,
  kRotation,
  kDux,
  kDrotation,
  kSpeed,
  kCoordination,
  kMeanStress,
  kDeviatoricStress,
  kContactForce
};

struct QuantityInfo {
  Quantity quantity;
  const char* key;          // command-line and metadata name
  const char* label;        // long label, with units (metadata)
  const char* short_label;  // over the colorbar
  double scale;             // SI value times scale = the unit shown
  bool reference;           // counts from the start of shear (zero without it)
  bool contacts;            // from the snapshot's contact network
  // Over a strain window (an incremental snapshot, analysis/strain_window.hpp),
  // normalised so that its range is fixed by construction.
  bool window;
  std::optional<std::pair<double, double>> fixed_range;
};
QuantityInfo info(Quantity q);
// The keys, in the order the help lists them.
std::vector<std::string> quantity_keys();
// The colormap a quantity is drawn with unless one is asked for: coolwarm
// (diverging about zero) for drotation, viridis for the others.
std::string default_colormap(Quantity q);
// A key of quantity_keys(); throws std::invalid_argument naming the text
// otherwise.
Quantity parse_quantity(const std::string& key);

// The per-element values of q, in the shown unit.
std::vector<double> element_values(const solver::Snapshot& s, Quantity q);

}  // namespace ovaldem::render
