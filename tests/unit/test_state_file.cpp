// SPDX-License-Identifier: MIT
// State files (solver/state_io): the present layout is deterministic and
// checked, so that a damaged or cut file is refused naming it, and files of
// versions 3, 4 and 6 (kept in tests/data) still load.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "helpers.hpp"
#include "solver/shear_test.hpp"
#include "solver/specimen.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::solver {
namespace {

std::string read_bytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

std::string temp_path(const char* name) { return (std::filesystem::temp_directory_path() / name).string(); }

// A small sheared specimen: 24 ovals, a few hundred steps into the shear, so
// that every part of the format (pairs with history, plates, the shear's
// trackers) holds something.
class StateFile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    PreparationParams p;
    p.assembly.count = 24;
    p.assembly.flatness = 0.5;
    p.settling_damping = 20.0;
    const Specimen& specimen = test::cached_specimen(p);
    world_ = new World(specimen.world);
    ShearParams s;
    s.final_strain = 0.01;
    shear_ = new ShearTest(*world_, s);
    for (int k = 0; k < 500; ++k) shear_->step();
    path_ = temp_path("ovaldem_state_file_test.state");
    save_state(path_, *world_, shear_);
    bytes_ = read_bytes(path_);
  }
  static void TearDownTestSuite() {
    std::filesystem::remove(path_);
    delete shear_;
    delete world_;
  }
  static World* world_;
  static ShearTest* shear_;
  static std::string path_, bytes_;
};
World* StateFile::world_ = nullptr;
ShearTest* StateFile::shear_ = nullptr;
std::string StateFile::path_, StateFile::bytes_;

// Every array and scalar that the format carries, compared by re-encoding:
// a state that loads and saves again gives the same bytes.
TEST_F(StateFile, SavedLoadedAndSavedAgainIsByteIdentical) {
  SavedState loaded = parse_state(bytes_, path_);
  ASSERT_TRUE(loaded.shear.has_value());
  ShearTest again(loaded.world, *loaded.shear);
  const std::string second = temp_path("ovaldem_state_file_test_2.state");
  save_state(second, loaded.world, &again);
  EXPECT_EQ(read_bytes(second), bytes_);
  std::filesystem::remove(second);
  EXPECT_EQ(loaded.world.particles().x, world_->particles().x);
  EXPECT_EQ(loaded.world.step_count(), world_->step_count());
}

TEST_F(StateFile, EverySingleByteFlipIsRefusedNamingTheFile) {
  int accepted = 0;
  for (std::size_t k = 0; k < bytes_.size(); ++k)
    for (const unsigned char mask : {0x01u, 0xFFu}) {
      std::string damaged = bytes_;
      damaged[k] = static_cast<char>(static_cast<unsigned char>(damaged[k]) ^ mask);
      try {
        parse_state(damaged, "flipped.state");
        ++accepted;
        ADD_FAILURE() << "byte " << k << " ^ " << int{mask} << " accepted";
      } catch (const std::runtime_error& e) {
        EXPECT_EQ(std::string(e.what()).rfind("state file flipped.state: ", 0), 0u) << e.what();
      }
      if (accepted > 5) return;
    }
  std::printf("%zu bytes, each flipped two ways: all refused\n", bytes_.size());
}

TEST_F(StateFile, TruncationAtEveryPercentIsRefused) {
  for (int percent = 0; percent < 100; ++percent) {
    const std::string cut = bytes_.substr(0, bytes_.size() * static_cast<std::size_t>(percent) / 100);
    try {
      parse_state(cut, "cut.state");
      ADD_FAILURE() << "cut at " << percent << "% accepted";
    } catch (const std::runtime_error& e) {
      const std::string why = e.what();
      EXPECT_TRUE(why.find("truncated") != std::string::npos ||
                  why.find("not an ovaldem state file") != std::string::npos)
          << percent << "%: " << why;
    }
  }
  // One byte short and one byte long are refused too.
  EXPECT_THROW(parse_state(bytes_.substr(0, bytes_.size() - 1), "short.state"), std::runtime_error);
  EXPECT_THROW(parse_state(bytes_ + '\0', "long.state"), std::runtime_error);
}

// An old state file, loaded, continues exactly as the same state saved in
// the current version and loaded back does; returns its energy balance
// error 1000 steps on.
double continues_as_saved_now(const std::string& name, SavedState& old) {
  ShearTest old_test(old.world, *old.shear);
  const std::string now = temp_path(("ovaldem_now_of_" + name).c_str());
  save_state(now, old.world, &old_test);
  SavedState again = load_state(now);
  std::filesystem::remove(now);
  ShearTest again_test(again.world, *again.shear);
  for (int k = 0; k < 1001; ++k) {
    old_test.step(k % 500 == 0);
    again_test.step(k % 500 == 0);
  }
  EXPECT_EQ(old.world.particles().x, again.world.particles().x);
  EXPECT_EQ(old.world.particles().theta, again.world.particles().theta);
  EXPECT_EQ(old.world.particles().omega, again.world.particles().omega);
  EXPECT_EQ(old_test.gamma(), again_test.gamma());
  EXPECT_TRUE(old_test.state().energy_reference);
  EXPECT_EQ(old_test.sample().energy_balance_error, again_test.sample().energy_balance_error);
  return old_test.sample().energy_balance_error;
}

SavedState load_old(const std::string& name, char version) {
  const std::string path = std::string(OVALDEM_SOURCE_DIR) + "/tests/data/" + name;
  EXPECT_EQ(read_bytes(path).substr(8, 4), std::string(1, version) + std::string("\0\0\0", 3));
  SavedState old = load_state(path);
  EXPECT_TRUE(old.shear.has_value());
  EXPECT_EQ(old.world.particles().size(), 150u);
  return old;
}

// tests/data/tiny-shear-v3.state and -v4.state: the tiny CLI case's final
// state as versions 3 (before checksums) and 4 (before the energy balance
// and the present guard) wrote it. Each loads with the default guard and no
// energy reference; its balance counts from its next sample.
void expect_old_version_continues(const std::string& name, char version) {
  SavedState old = load_old(name, version);
  ASSERT_TRUE(old.shear.has_value());
  EXPECT_EQ(old.world.params().max_overlap_ratio, WorldParams{}.max_overlap_ratio);
  EXPECT_FALSE(old.shear->energy_reference);
  EXPECT_LT(std::abs(continues_as_saved_now(name, old)), 0.05);
}

TEST(StateFileVersions, VersionThreeStillLoadsAndContinues) { expect_old_version_continues("tiny-shear-v3.state", 3); }
TEST(StateFileVersions, VersionFourStillLoadsAndContinues) { expect_old_version_continues("tiny-shear-v4.state", 4); }

// tests/data/tiny-shear-v6.state: the same as version 6 wrote it (at
// 72160e0), before the rolling resistance: it loads with none and keeps its
// energy balance.
TEST(StateFileVersions, VersionSixLoadsWithoutRollingResistanceAndContinues) {
  SavedState old = load_old("tiny-shear-v6.state", 6);
  ASSERT_TRUE(old.shear.has_value());
  EXPECT_FALSE(old.world.resists_rolling());
  EXPECT_TRUE(old.world.neighbors().pairs().rolling.empty());
  EXPECT_TRUE(old.shear->energy_reference);
  EXPECT_EQ(old.shear->params.servo_filter_time, 0.0);  // its servo read tau unfiltered
  EXPECT_LT(std::abs(continues_as_saved_now("tiny-shear-v6.state", old)), 0.01);
}

TEST(StateFileVersions, BadFilesAreRefusedNamingThePath) {
  const std::string junk = temp_path("ovaldem_junk.state");
  std::ofstream(junk) << "this is not a state file";
  try {
    load_state(junk);
    FAIL() << "junk accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(junk), std::string::npos) << e.what();
  }
  std::filesystem::remove(junk);
  EXPECT_THROW(load_state(temp_path("ovaldem_does_not_exist.state")), std::runtime_error);
  Particles p;
  p.add(0.04, 0.01, 0.0, 1.5e-3, 1.5e-3, 2650.0, 1.0);
  World world(WorldParams{}, std::move(p));
  try {
    save_state("/nonexistent-dir/x.state", world);
    FAIL() << "saved into a directory that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.state: No such file or directory"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace ovaldem::solver
