// SPDX-License-Identifier: MIT
#pragma once
// What an export writes of a snapshot, once for every format (one
// registry): the fields of an element and of a contact, each a scalar, a
// 2D vector or a symmetric 2D tensor, with its unit. The VTK writer widens
// vectors to 3 components and tensors to 3x3, the CSV writer spells out
// their components (name_x, name_xx, ...), the LAMMPS dump names them as
// OVITO expects.

#include <cstddef>
#include <string>
#include <vector>

#include "solver/snapshot.hpp"

namespace ovaldem::exports {

enum class FieldKind { kInteger, kScalar, kVector, kTensor };

// A symmetric tensor's components; zz is what a 3x3 view puts out of plane.
struct TensorValue {
  double xx, yy, xy, zz;
};

struct FieldValue {
  double v[4];  // scalar: v[0]; vector: x, y; tensor: xx, yy, xy, zz
};

struct Field {
  const char* name;
  FieldKind kind;
  const char* unit;
  const char* meaning;
  FieldValue (*value)(const solver::Snapshot&, std::size_t);  // element or contact index
};

// The in-plane components a field writes and their names' suffixes:
// {""}, {"_x", "_y"} or {"_xx", "_yy", "_xy"} (FieldValue's order).
std::vector<std::string> component_suffixes(FieldKind kind);

// Per element, by id (positions are each format's geometry, not a field).
const std::vector<Field>& element_fields();
// Per contact of Snapshot::network (element pairs, then plates).
const std::vector<Field>& contact_fields();

}  // namespace ovaldem::exports
