// SPDX-License-Identifier: MIT
// Specimen preparation and constant-volume simple shear on a small specimen
// (200 disks in a 3 cm periodic cell).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <utility>
#include <vector>

#include "helpers.hpp"
#include "solver/contact_network.hpp"
#include "solver/measures.hpp"
#include "solver/shear_test.hpp"
#include "solver/specimen.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::solver {
namespace {

using test::small_cell;

PreparationParams small_specimen(double deposition_friction) {
  PreparationParams p;
  p.assembly.count = 200;
  p.deposition_friction_deg = deposition_friction;
  // Frictionless grains keep sliding in their pockets for seconds: damp the
  // landed bed (1/c = 50 ms) so that it settles within max_time.
  p.settling_damping = 20.0;
  return p;
}

class Shear : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { specimen_ = &test::cached_specimen(small_specimen(0.0)); }
  static const Specimen* specimen_;
};
const Specimen* Shear::specimen_ = nullptr;

double plate_stress(const World& w, const Plate& plate) {
  return std::abs(plate.boundary_fy()) / (w.params().width * w.params().thickness);
}

// The servo stops on the top plate's stress; checked here by what it does not
// look at: the bottom plate carries the top's load plus the elements' weight,
// so (bottom force - weight) / area is the vertical stress at the top.
TEST_F(Shear, CompressedToSigmaV0WithinOnePercent) {
  const double target = small_specimen(0.0).sigma_v0;
  const World& w = specimen_->world;
  double weight = 0.0;
  for (double m : w.particles().mass) weight += m * std::abs(w.params().gravity_y);
  const double area = w.params().width * w.params().thickness;
  const double from_bottom = (std::abs(w.bottom().boundary_fy()) - weight) / area;
  std::printf(
      "sigma_v0 target %.1f Pa, bottom plate less the weight %.1f Pa (top plate %.1f Pa, weight %.1f Pa); "
      "packing %.4f, void ratio %.4f, H %.1f mm\n",
      target, from_bottom, plate_stress(w, w.top()), weight / area, specimen_->packing_fraction, specimen_->void_ratio,
      specimen_->height * 1e3);
  EXPECT_NEAR(from_bottom, target, 0.01 * target);
  EXPECT_GT(specimen_->packing_fraction, 0.75);
  EXPECT_LT(specimen_->packing_fraction, 0.91);
}

TEST_F(Shear, RoughDepositionGivesALooserSpecimen) {
  const Specimen& loose = test::cached_specimen(small_specimen(27.0));
  std::printf("packing: frictionless deposition %.4f, deposition at 27 deg %.4f\n", specimen_->packing_fraction,
              loose.packing_fraction);
  EXPECT_GT(specimen_->packing_fraction - loose.packing_fraction, 0.01);
}

TEST_F(Shear, TopPlateHeightIsHeldDuringShear) {
  World world = specimen_->world;
  const double y0 = world.top().y;
  ShearParams p;
  p.final_strain = 0.02;
  ShearTest test(world, p);
  while (!test.done()) test.step();
  EXPECT_EQ(world.top().y, y0);
  EXPECT_NEAR(test.gamma(), 0.02, 1e-3);
}

// The least-squares slope of y over x.
double fitted_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    sx += x[i];
    sy += y[i];
    sxx += x[i] * x[i];
    sxy += x[i] * y[i];
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Tiny: relative contact displacements (gamma d ~ 1e-8 m) far below the
// overlaps (~3e-7 m at 5.9 kPa), so no contact opens and no new one slides,
// and tau must rise linearly with gamma: the fitted slope of the second half
// of the ramp equals that of the first. (At 4e-5 they are half an overlap
// and the response softens.) Slow: the stress wave of the start, rho c v,
// stays far below the elastic rise.
//
// What one sample of tau cannot show: a specimen that passed preparation's
// kinetic-energy criterion may still move by itself. Of eight 200-disk
// specimens (four seeds, two orders of the force sums), one had a grain
// give way a quarter into the ramp and one rang throughout, by up to 47
// and 55 Pa on the top plate, against an elastic rise of 50 Pa: secants
// through single samples gave 2.30 and 0.37 there, where the other six gave
// 1.77-1.98.
// So the response is tau of the sheared specimen less tau of its twin left
// at rest for the same steps, fitted, and the median over four specimens.
TEST_F(Shear, TinyStrainIsElastic) {
  std::vector<double> ratios;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    PreparationParams prep = small_specimen(0.0);
    prep.assembly.seed = seed;
    const Specimen& specimen = test::cached_specimen(prep);
    ShearParams p;
    p.strain_rate = 1e-4;
    p.final_strain = 4e-6;
    ShearParams rest = p;  // the same steps, a strain a million times smaller
    rest.strain_rate *= 1e-6;
    rest.final_strain *= 1e-6;
    World sheared_world = specimen.world, rest_world = specimen.world;
    ShearTest sheared(sheared_world, p), at_rest(rest_world, rest);
    std::vector<double> gamma[2], rise[2];
    double tau0 = 0.0;
    for (long k = 0; !sheared.done(); ++k) {
      sheared.step(true);
      at_rest.step(true);
      const double response = sheared.sample().tau - at_rest.sample().tau;
      if (k == 0) tau0 = response;
      const int half = sheared.gamma() < 0.5 * p.final_strain ? 0 : 1;
      gamma[half].push_back(sheared.gamma());
      rise[half].push_back(response - tau0);
    }
    ASSERT_TRUE(at_rest.done());
    const double first = fitted_slope(gamma[0], rise[0]), second = fitted_slope(gamma[1], rise[1]);
    std::printf("seed %d: tau rise at gamma 4e-6 %.2f Pa, fitted slopes %.3g and %.3g Pa (ratio %.3f)\n",
                static_cast<int>(seed), rise[1].back(), first, second, second / first);
    EXPECT_GT(first, 0.0) << "seed " << seed;
    ratios.push_back(second / first);
  }
  const double median = test::median(ratios);
  std::printf("median ratio of the halves' slopes %.3f\n", median);
  EXPECT_NEAR(median, 1.0, 0.2);
}

// Between bare plates (the compressed specimen, before the boundary layers
// are glued) the Love-Weber mean over the cell is the mean of the top and
// bottom plate stresses: self-weight makes sigma_yy grow with depth.
TEST_F(Shear, LoveWeberStressMatchesTheMeanPlateStress) {
  World world = specimen_->world;
  world.step({.stress = true});
  const double top = plate_stress(world, world.top()), bottom = plate_stress(world, world.bottom());
  const double plates = 0.5 * (top + bottom);
  std::printf("sigma_v top %.1f, bottom %.1f, mean %.1f; Love-Weber syy %.1f, sxx %.1f Pa\n", top, bottom, plates,
              world.stress().yy, world.stress().xx);
  EXPECT_NEAR(world.stress().yy, plates, 0.02 * plates);
  EXPECT_GT(bottom, top);  // self-weight
}

// The element stresses of the network, weighted by their areas, add up to
// the solver's own Love-Weber stress of the specimen (World::stress, a sum
// over the contacts' branch vectors): between bare plates every contact
// counts in both. And each element's net contact force is the one the
// solver's next step puts on it.
TEST_F(Shear, ElementStressesSumToTheSpecimenStress) {
  const World& world = specimen_->world;
  const ContactNetwork net = contact_network(world);
  const double w = world.params().width;
  double xx = 0.0, yy = 0.0, xy = 0.0;
  const Particles& p = world.particles();
  for (std::size_t s = 0; s < p.size(); ++s) {
    const Stress2& e = net.stress[static_cast<std::size_t>(p.id[s])];
    const double area = std::numbers::pi * p.semi_major[s] * p.semi_minor[s];
    xx += area * e.xx;
    yy += area * e.yy;
    xy += area * e.xy;
  }
  const double cell = w * world.stress_height();  // V / t
  const double scale = std::abs(net.specimen.xx) + std::abs(net.specimen.yy);
  std::printf("Love-Weber over the cell: xx %.3f yy %.3f xy %.4f Pa; from the elements: %.3f %.3f %.4f Pa\n",
              net.specimen.xx, net.specimen.yy, net.specimen.xy, xx / cell, yy / cell, xy / cell);
  ASSERT_GT(scale, 0.5 * small_specimen(0.0).sigma_v0);
  EXPECT_NEAR(xx / cell, net.specimen.xx, 1e-9 * scale);
  EXPECT_NEAR(yy / cell, net.specimen.yy, 1e-9 * scale);
  EXPECT_NEAR(xy / cell, net.specimen.xy, 1e-9 * scale);

  World next = world;
  next.step({.net_forces = true});
  const Particles& q = std::as_const(next).particles();
  const World::NetForces& f = next.net_forces();
  double largest = 0.0;
  for (double fy : f.fy) largest = std::max(largest, std::abs(fy));
  for (std::size_t s = 0; s < q.size(); ++s) {
    const auto id = static_cast<std::size_t>(q.id[s]);
    EXPECT_NEAR(net.fx[id], f.fx[s], 1e-12 * largest) << "element " << id;
    EXPECT_NEAR(net.fy[id], f.fy[s], 1e-12 * largest) << "element " << id;
  }
}

// In a sheared specimen (glued boundary layers, periodic contacts) the
// element stresses summed over every element equal the sum over the
// network's contacts of f (x) (j's image - i) and, for plates, f (x) arm:
// the contacts' points and images agree with the elements' stresses.
TEST_F(Shear, ElementStressesSumToTheContactsBranchSum) {
  World world = specimen_->world;
  ShearParams params;
  params.final_strain = 0.02;
  ShearTest test(world, params);
  while (!test.done()) test.step();
  const ContactNetwork net = contact_network(world);
  const Particles& p = std::as_const(world).particles();
  std::vector<double> cx(p.size()), cy(p.size());
  const double w = world.params().width;
  for (std::size_t s = 0; s < p.size(); ++s) {
    cx[static_cast<std::size_t>(p.id[s])] = p.x[s] - w * std::floor(p.x[s] / w);
    cy[static_cast<std::size_t>(p.id[s])] = p.y[s];
  }
  double branch[3] = {0, 0, 0}, elements[3] = {0, 0, 0};
  int periodic = 0;
  for (const Contact& c : net.contacts) {
    const auto i = static_cast<std::size_t>(c.i);
    const double lx = c.j < 0 ? c.x - cx[i] : c.jx - cx[i], ly = c.j < 0 ? c.y - cy[i] : c.jy - cy[i];
    branch[0] += c.fx * lx;
    branch[1] += c.fy * ly;
    branch[2] += 0.5 * (c.fx * ly + c.fy * lx);
    if (c.shift != 0.0) {
      ++periodic;
      const auto j = static_cast<std::size_t>(c.j);
      EXPECT_NEAR(c.jx - c.shift, cx[j], 1e-12) << "contact " << c.i << "-" << c.j;
    }
  }
  for (std::size_t s = 0; s < p.size(); ++s) {
    const Stress2& e = net.stress[static_cast<std::size_t>(p.id[s])];
    const double vol = std::numbers::pi * p.semi_major[s] * p.semi_minor[s] * world.params().thickness;
    elements[0] -= vol * e.xx;
    elements[1] -= vol * e.yy;
    elements[2] -= vol * e.xy;
  }
  std::printf("%zu contacts, %d periodic; sum f (x) l: %.6g %.6g %.6g N m\n", net.contacts.size(), periodic, branch[0],
              branch[1], branch[2]);
  EXPECT_GT(periodic, 0);
  const double scale = std::abs(branch[0]) + std::abs(branch[1]);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(elements[k], branch[k], 1e-9 * scale) << "component " << k;
}

// The shear strain carried inside the specimen: the difference of u_x
// between the free elements next to the top and to the bottom boundary (the
// highest and lowest 15% of their height range), over their distance. If
// the plates' shear did not reach the specimen it would be 0. (A
// least-squares slope of u_x(y) over all free elements is no measure of
// that: it also depends on where the strain localises, 0.7 to 1.4 gamma
// over six seeds at 1%.) One specimen is one sample, and a band may form
// at a boundary layer, whose strain the measure leaves out: over four seeds
// it gave 1.01, 0.95, 0.91 and 0.82 gamma, and with the rebuild's pairs in
// another order (the same pairs, other rounding) 0.51, 0.90, 0.96 and
// -0.14. So the median over six seeds, at least 0.6 gamma.
double strain_inside(const World& world, const ShearTest& test) {
  const Particles& q = world.particles();
  const ShearState& st = test.state();
  double y_low = 1e9, y_high = -1e9;
  for (std::size_t i = 0; i < q.size(); ++i)
    if (q.layer[i] == kFree) {
      y_low = std::min(y_low, q.y[i]);
      y_high = std::max(y_high, q.y[i]);
    }
  const double span = y_high - y_low;
  double u_top = 0, y_top = 0, n_top = 0, u_bottom = 0, y_bottom = 0, n_bottom = 0;
  for (std::size_t i = 0; i < q.size(); ++i) {
    if (q.layer[i] != kFree) continue;
    const double ux = q.x[i] + q.image[i] * world.params().width - st.x0[static_cast<std::size_t>(q.id[i])];
    if (q.y[i] > y_high - 0.15 * span) {
      u_top += ux;
      y_top += q.y[i];
      ++n_top;
    } else if (q.y[i] < y_low + 0.15 * span) {
      u_bottom += ux;
      y_bottom += q.y[i];
      ++n_bottom;
    }
  }
  return (u_top / n_top - u_bottom / n_bottom) / (y_top / n_top - y_bottom / n_bottom);
}

TEST_F(Shear, StrainGoesIntoTheSpecimen) {
  std::vector<double> ratios;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    PreparationParams prep = small_specimen(0.0);
    prep.assembly.seed = seed;
    World world = test::cached_specimen(prep).world;
    ShearParams p;
    p.final_strain = 0.01;
    ShearTest test(world, p);
    while (!test.done()) test.step();
    ratios.push_back(strain_inside(world, test) / test.gamma());
    std::printf("seed %d: strain inside the specimen %.3f gamma\n", static_cast<int>(seed), ratios.back());
  }
  const double median = test::median(ratios);
  std::printf("median %.3f gamma\n", median);
  EXPECT_GT(median, 0.6);
  EXPECT_LT(median, 1.3);
}

TEST_F(Shear, SaveLoadContinueIsBitIdentical) {
  World world = specimen_->world;
  ShearParams p;
  p.final_strain = 0.01;
  ShearTest test(world, p);
  for (int k = 0; k < 3000; ++k) test.step();
  const std::string path = (std::filesystem::temp_directory_path() / "ovaldem_test.state").string();
  save_state(path, world, &test);
  for (int k = 0; k < 3000; ++k) test.step(k % 1000 == 0);
  const std::uint64_t straight = state_hash(world.particles());

  SavedState saved = load_state(path);
  ASSERT_TRUE(saved.shear.has_value());
  ShearTest resumed(saved.world, *saved.shear);
  for (int k = 0; k < 3000; ++k) resumed.step(k % 1000 == 0);
  EXPECT_EQ(state_hash(saved.world.particles()), straight);
  EXPECT_EQ(resumed.sample().tau, test.sample().tau);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ovaldem::solver
