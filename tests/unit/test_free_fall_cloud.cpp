// SPDX-License-Identifier: MIT
// The cloud a preparation falls from (AssemblySpec::cloud): the packed rows
// hold every element clear of every other and of the plate, span the
// periodic cell, and stand lower than the lattice's cloud of the same
// elements; the lattice is the cloud of before (same bits).

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "solver/measures.hpp"
#include "solver/scenes.hpp"

namespace ovaldem::solver {
namespace {

double cloud_top(const World& w) {
  const Particles& p = w.particles();
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.y[i] + p.semi_major[i]);
  return top;
}

// Overlaps by the solver's own contact detection, from a list built at
// these positions; and the lowest point of any element's bounding circle.
void expect_clear(const World& w, const char* what) {
  const World::Evaluation e = w.evaluate();
  int overlapping = 0;
  for (double o : e.geometry.overlap) overlapping += o > 0.0;
  int on_plate = 0;
  for (const World::PlateContact& c : e.plates) on_plate += c.touching;
  EXPECT_EQ(overlapping, 0) << what;
  EXPECT_EQ(on_plate, 0) << what;
}

TEST(FreeFallCloud, PackedRowsAreClearAndStandLowerThanTheLattice) {
  for (const double flatness : {1.0, 0.5}) {
    AssemblySpec spec;
    spec.flatness = flatness;
    const World lattice = make_free_fall(WorldParams{}, spec);
    spec.cloud = AssemblySpec::Cloud::kRows;
    const World rows = make_free_fall(WorldParams{}, spec);
    ASSERT_EQ(rows.particles().size(), 1000u);
    expect_clear(lattice, "lattice");
    expect_clear(rows, "rows");
    // Every x of the periodic cell is covered: no column of holes.
    const Particles& p = rows.particles();
    std::vector<int> hits(40, 0);
    for (std::size_t i = 0; i < p.size(); ++i)
      ++hits[std::min<std::size_t>(39, static_cast<std::size_t>(p.x[i] / rows.params().width * 40.0))];
    const auto [fewest, most] = std::minmax_element(hits.begin(), hits.end());
    std::printf("flatness %.1f: cloud top %.1f mm on the lattice, %.1f mm in rows; elements per 2 mm of width %d-%d\n",
                flatness, 1e3 * cloud_top(lattice), 1e3 * cloud_top(rows), *fewest, *most);
    EXPECT_GT(*fewest, 0);
    // A row is as tall as its tallest element, as a lattice row is, but
    // holds each element in its own width at its angle: the disks gain
    // only across (a mean diameter against the largest), the ovals also the
    // long axis the lattice gives every angle (measured 0.88 and 0.60).
    EXPECT_LT(cloud_top(rows), (flatness < 1.0 ? 0.65 : 0.92) * cloud_top(lattice));
  }
}

TEST(FreeFallCloud, TheLatticeIsTheCloudOfBefore) {
  // state_hash of the clouds as the build of 8f7eed0 (before packed rows)
  // made them: the default disks, and ovals of flatness 0.5 at seed 3.
  AssemblySpec spec;
  EXPECT_EQ(state_hash(make_free_fall(WorldParams{}, spec).particles()), 18054800338214700276ull);
  spec.flatness = 0.5;
  spec.seed = 3;
  EXPECT_EQ(state_hash(make_free_fall(WorldParams{}, spec).particles()), 10299399458445069351ull);
}

}  // namespace
}  // namespace ovaldem::solver
