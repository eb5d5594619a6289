// SPDX-License-Identifier: MIT
// The exports' one registry of fields (export/fields.hpp): every field
// reads the snapshot's own value, names are unique, and the components
// of vectors and tensors are named in the order their values come.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "export/fields.hpp"
#include "synthetic_snapshot.hpp"

namespace ovaldem::exports {
namespace {

solver::Snapshot two_elements() {
  solver::Snapshot s = test::empty_cell(0.03, 0.02, "fields");
  test::add_element(s, 0.005, 0.004, 0.3, 2e-3, 1e-3, 1.5e-4);
  test::add_element(s, 0.012, 0.006, -0.2, 1.5e-3, 1.5e-3, -2e-5);
  s.uy = {3e-6, -4e-6};
  s.rotation = {0.01, -0.02};
  s.vx = {0.1, 0.2};
  s.vy = {-0.3, 0.4};
  s.omega = {5.0, -6.0};
  s.coordination = {3, 4};
  s.layer = {0, 2};
  return s;
}

const Field& element_field(const std::string& name) {
  for (const Field& f : element_fields())
    if (name == f.name) return f;
  throw std::invalid_argument("no element field " + name);
}

TEST(ExportFields, EveryColumnNameIsUnique) {
  // A CSV column is a field's name and a component's suffix: "stress_xy".
  for (const auto* list : {&element_fields(), &contact_fields()}) {
    std::set<std::string> columns;
    for (const Field& f : *list)
      for (const std::string& suffix : component_suffixes(f.kind))
        EXPECT_TRUE(columns.insert(f.name + suffix).second) << f.name << suffix;
  }
  EXPECT_EQ(component_suffixes(FieldKind::kScalar), (std::vector<std::string>{""}));
  EXPECT_EQ(component_suffixes(FieldKind::kVector), (std::vector<std::string>{"_x", "_y"}));
  EXPECT_EQ(component_suffixes(FieldKind::kTensor), (std::vector<std::string>{"_xx", "_yy", "_xy"}));
}

TEST(ExportFields, EachFieldReadsTheSnapshotsOwnValue) {
  const solver::Snapshot s = two_elements();
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(element_field("id").value(s, i).v[0], static_cast<double>(i));
    EXPECT_EQ(element_field("layer").value(s, i).v[0], s.layer[i]);
    EXPECT_EQ(element_field("semi_major").value(s, i).v[0], s.a[i]);
    EXPECT_EQ(element_field("semi_minor").value(s, i).v[0], s.b[i]);
    EXPECT_EQ(element_field("angle").value(s, i).v[0], s.theta[i]);
    EXPECT_EQ(element_field("velocity").value(s, i).v[0], s.vx[i]);
    EXPECT_EQ(element_field("velocity").value(s, i).v[1], s.vy[i]);
    EXPECT_EQ(element_field("angular_velocity").value(s, i).v[0], s.omega[i]);
    EXPECT_EQ(element_field("displacement").value(s, i).v[0], s.ux[i]);
    EXPECT_EQ(element_field("displacement").value(s, i).v[1], s.uy[i]);
    EXPECT_EQ(element_field("rotation").value(s, i).v[0], s.rotation[i]);
    EXPECT_EQ(element_field("coordination").value(s, i).v[0], s.coordination[i]);
    // shape = R diag(a, b) R^T: its eigenvalues are the semi-axes, its trace a + b.
    const FieldValue m = element_field("shape").value(s, i);
    const double c = std::cos(s.theta[i]), sn = std::sin(s.theta[i]);
    EXPECT_NEAR(m.v[0], s.a[i] * c * c + s.b[i] * sn * sn, 1e-18);
    EXPECT_NEAR(m.v[1], s.a[i] * sn * sn + s.b[i] * c * c, 1e-18);
    EXPECT_NEAR(m.v[2], (s.a[i] - s.b[i]) * c * sn, 1e-18);
    EXPECT_EQ(m.v[3], s.b[i]);
  }
}

}  // namespace
}  // namespace ovaldem::exports
