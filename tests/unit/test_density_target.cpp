// SPDX-License-Identifier: MIT
// Specimens at a chosen density (DensityTarget): the search lands within
// its tolerance of the target void ratio, relative density is measured
// between the two ends of the preparation, and a target outside them is
// refused naming the range.

#include <gtest/gtest.h>

#include <cstdio>
#include <stdexcept>
#include <string>

#include "helpers.hpp"
#include "solver/specimen.hpp"

namespace ovaldem::solver {
namespace {

using test::small_cell;

PreparationParams targeted(DensityTarget::Kind kind, double value) {
  PreparationParams p;
  p.assembly.count = 150;
  p.sigma_v0 = 98066.5;
  p.settling_damping = 20.0;  // frictionless depositions settle in time
  p.density.kind = kind;
  p.density.value = value;
  return p;
}

void print(const Specimen& s) {
  const DensitySearch& d = *s.density_search;
  std::printf("e_min %.4f, e_max %.4f, target %.4f, reached %.4f in %zu preparations\n", d.e_min, d.e_max, d.e_target,
              s.void_ratio, d.trials.size());
}

TEST(DensityTarget, AVoidRatioBetweenTheEndsIsReachedWithinTheTolerance) {
  // Half-way between the ends of this assembly (measured: 0.2353 and 0.2681).
  const Specimen s = prepare_specimen(small_cell(), targeted(DensityTarget::Kind::kVoidRatio, 0.25));
  ASSERT_TRUE(s.density_search.has_value());
  print(s);
  EXPECT_NEAR(s.void_ratio, 0.25, 0.005);
  const DensitySearch& d = *s.density_search;
  EXPECT_LT(d.e_min, d.e_max);
  EXPECT_EQ(d.trials.front().friction_deg, 0.0);
  EXPECT_EQ(d.trials[1].friction_deg, 45.0);
  EXPECT_EQ(d.trials.back().void_ratio, s.void_ratio);  // the specimen is the last trial
}

TEST(DensityTarget, RelativeDensityIsMeasuredBetweenTheEnds) {
  const Specimen s = prepare_specimen(small_cell(), targeted(DensityTarget::Kind::kRelativeDensity, 0.7));
  print(s);
  const DensitySearch& d = *s.density_search;
  EXPECT_DOUBLE_EQ(d.e_target, d.e_max - 0.7 * (d.e_max - d.e_min));
  EXPECT_NEAR(s.void_ratio, d.e_target, 0.005);
}

// The preparation says where its steps went: the four stages in order, each
// ended by its criterion, together all the steps and all the neighbour-list
// rebuilds the specimen took; the falling cloud is mostly in free flight,
// the settled bed almost never.
TEST(Preparation, ItsStepsAreAccountedByStage) {
  PreparationParams p;
  p.assembly.count = 150;
  p.sigma_v0 = 98066.5;
  const Specimen s = prepare_specimen(small_cell(), p);
  ASSERT_EQ(s.stages.size(), 4u);
  const char* names[] = {"fall", "landing", "settling", "compression"};
  long total = 0, rebuilds = 0;
  for (std::size_t k = 0; k < 4; ++k) {
    const PreparationStage& stage = s.stages[k];
    std::printf("%-12s %7ld steps, %.4f s, %.2f s wall, %ld rebuilds, %.3f in free flight: %s\n", stage.name.c_str(),
                stage.steps, stage.time, stage.wall, stage.rebuilds, stage.free_flight, stage.ended_by.c_str());
    EXPECT_EQ(stage.name, names[k]);
    EXPECT_DOUBLE_EQ(stage.time, static_cast<double>(stage.steps) * small_cell().dt);
    EXPECT_GE(stage.wall, 0.0);
    EXPECT_EQ(stage.ended_by.find("max_time"), std::string::npos) << stage.name << ": " << stage.ended_by;
    EXPECT_GE(stage.free_flight, 0.0);
    EXPECT_LE(stage.free_flight, 1.0);
    total += stage.steps;
    rebuilds += stage.rebuilds;
  }
  EXPECT_EQ(rebuilds, s.world.neighbors().rebuild_count());
  EXPECT_GT(s.stages[0].free_flight, 0.5);  // 22 rows of 7: only the lowest lands at once
  EXPECT_LT(s.stages[2].free_flight, 0.1);
  EXPECT_GT(s.stages[0].steps, 0);      // the cloud falls before it lands
  EXPECT_GT(s.stages[3].steps, 10000);  // compression holds sigma_v0 for 10,000 steps
  EXPECT_EQ(total, s.world.step_count());
}

TEST(DensityTarget, AnUnreachableTargetIsRefusedNamingTheRange) {
  try {
    prepare_specimen(small_cell(), targeted(DensityTarget::Kind::kVoidRatio, 0.1));
    FAIL() << "a void ratio of 0.1 was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    std::printf("%s\n", e.what());
    EXPECT_NE(what.find("preparation.target_void_ratio = 0.1"), std::string::npos);
    EXPECT_NE(what.find("from 0.2"), std::string::npos);
    EXPECT_NE(what.find("(frictionless deposition) to 0.2"), std::string::npos);
  }
}

}  // namespace
}  // namespace ovaldem::solver
