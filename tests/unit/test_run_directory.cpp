// SPDX-License-Identifier: MIT
// A run's directory (run/run_directory.hpp): the wall time and density
// search it keeps, where a run in it stands (what --resume continues
// from), and claiming it for a case.

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "helpers.hpp"
#include "run/run_directory.hpp"
#include "solver/output_file.hpp"
#include "solver/shear_test.hpp"
#include "solver/state_io.hpp"
#include "temp_dir.hpp"

namespace ovaldem::run {
namespace {

namespace fs = std::filesystem;

class RunDirectory : public ::testing::Test {
 protected:
  // A small specimen, and states of it sheared by `steps` steps.
  static const solver::Specimen& specimen() {
    solver::PreparationParams p;
    p.assembly.count = 24;
    p.settling_damping = 20.0;
    return test::cached_specimen(p);
  }
  static void save_sheared(const fs::path& path, int steps) {
    solver::World w = specimen().world;
    solver::ShearTest t(w, solver::ShearParams{});
    for (int k = 0; k < steps; ++k) t.step();
    solver::save_state(path.string(), w, &t);
  }
  const test::TempDir temp_{"ovaldem_run_directory"};
  const fs::path& dir_ = temp_.path();
};

TEST_F(RunDirectory, WallTimeAndDensitySearchComeBackAsWritten) {
  EXPECT_EQ(read_wall_time(dir_).segments, 0);  // absent: zeros
  write_wall_time(dir_, {12.25, 3600.5, 2});
  const WallTime w = read_wall_time(dir_);
  EXPECT_EQ(w.prepare_s, 12.25);
  EXPECT_EQ(w.shear_s, 3600.5);
  EXPECT_EQ(w.segments, 2);

  EXPECT_FALSE(read_density_search(dir_));
  solver::DensitySearch d;
  d.e_min = 0.1234567890123456;
  d.e_max = 0.3;
  d.e_target = 0.2;
  d.trials = {{0.0, 0.1234567890123456}, {27.0, 0.3}, {13.5, 0.21}};
  write_density_search(dir_, d);
  const std::optional<solver::DensitySearch> back = read_density_search(dir_);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->e_min, d.e_min);  // bit for bit: a resumed run's summary needs them
  ASSERT_EQ(back->trials.size(), 3u);
  EXPECT_EQ(back->trials[2].friction_deg, 13.5);
  EXPECT_EQ(back->trials[0].void_ratio, d.trials[0].void_ratio);
}

TEST_F(RunDirectory, TheResumePointIsTheNewestReadableState) {
  EXPECT_EQ(resume_point(dir_).stage, RunStage::kFresh);
  solver::save_state((dir_ / "specimen.state").string(), specimen().world);
  EXPECT_EQ(resume_point(dir_).stage, RunStage::kPrepared);
  fs::create_directories(dir_ / "states");
  save_sheared(dir_ / "states" / "state_00000.bin", 10);
  save_sheared(dir_ / "states" / "state_00001.bin", 20);
  EXPECT_EQ(resume_point(dir_).state, (dir_ / "states" / "state_00001.bin").string());
  save_sheared(dir_ / "checkpoint.state", 25);  // newer than every snapshot
  EXPECT_EQ(resume_point(dir_).state, (dir_ / "checkpoint.state").string());
  solver::write_text_file((dir_ / "states" / "state_00002.bin").string(), "not a state");  // passed over, with a note
  save_sheared(dir_ / "checkpoint.state", 15);
  const ResumePoint at = resume_point(dir_);
  EXPECT_EQ(at.stage, RunStage::kShearing);
  EXPECT_EQ(at.state, (dir_ / "states" / "state_00001.bin").string());
  solver::write_text_file((dir_ / "summary.json").string(), "{}");
  save_sheared(dir_ / "final.state", 30);
  EXPECT_EQ(resume_point(dir_).stage, RunStage::kComplete);
}

TEST_F(RunDirectory, WhatADirectoryHoldsIsSaidInWords) {
  EXPECT_EQ(run_held(dir_), "");
  solver::write_text_file((dir_ / "case.toml").string(), "name = \"a\"\n");
  EXPECT_EQ(run_held(dir_), "");  // a claim alone loses nothing
  solver::write_text_file((dir_ / "series.csv.part").string(), "gamma\n");
  EXPECT_EQ(run_held(dir_), "a run's outputs (series.csv.part)");
  solver::save_state((dir_ / "specimen.state").string(), specimen().world);
  EXPECT_EQ(run_held(dir_), "a prepared specimen (specimen.state)");
  save_sheared(dir_ / "checkpoint.state", 40);
  const solver::SavedState s = solver::load_state((dir_ / "checkpoint.state").string());
  char gamma[32];
  std::snprintf(gamma, sizeof gamma, "%.4f", s.world.top().x / s.shear->height);
  EXPECT_GT(s.world.top().x, 0.0);
  EXPECT_EQ(run_held(dir_), std::string("a run interrupted at gamma ") + gamma + " (checkpoint.state)");
  solver::write_text_file((dir_ / "summary.json").string(), "{}");
  save_sheared(dir_ / "final.state", 60);
  EXPECT_EQ(run_held(dir_), "a complete run (summary.json)");
}

TEST_F(RunDirectory, AClaimRefusesARunResumesOneCaseOrOverwrites) {
  EXPECT_EQ(claim_run_directory(dir_, "name = \"a\"\n", Existing::kRefuse), "");
  EXPECT_EQ(solver::read_text_file((dir_ / "case.toml").string()), "name = \"a\"\n");
  solver::write_text_file((dir_ / "summary.json").string(), "{}");
  fs::create_directories(dir_ / "states");
  solver::write_text_file((dir_ / "states" / "state_00000.bin").string(), "a state");
  try {
    claim_run_directory(dir_, "name = \"b\"\n", Existing::kRefuse);
    FAIL() << "a fresh run took a directory that holds a run";
  } catch (const RunDirectoryTaken& e) {
    EXPECT_EQ(
        std::string(e.what()),
        dir_.string() + " holds a run's outputs (summary.json): --resume goes on from it, --overwrite replaces it");
  }
  EXPECT_EQ(solver::read_text_file((dir_ / "case.toml").string()), "name = \"a\"\n");  // refused: every byte left
  EXPECT_EQ(solver::read_text_file((dir_ / "summary.json").string()), "{}");
  EXPECT_NO_THROW(claim_run_directory(dir_, "name = \"a\"\n", Existing::kResume));
  EXPECT_TRUE(fs::exists(dir_ / "summary.json"));  // resuming keeps what is there
  try {
    claim_run_directory(dir_, "name = \"b\"\n", Existing::kResume);
    FAIL() << "another case's run was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).rfind(dir_.string() + " holds a run of another case", 0), 0u) << e.what();
  }
  EXPECT_EQ(claim_run_directory(dir_, "name = \"b\"\n", Existing::kOverwrite), "a run's outputs (summary.json)");
  EXPECT_FALSE(fs::exists(dir_ / "summary.json"));  // nothing of the earlier run is taken for this one's
  EXPECT_FALSE(fs::exists(dir_ / "states" / "state_00000.bin"));
  EXPECT_EQ(solver::read_text_file((dir_ / "case.toml").string()), "name = \"b\"\n");
  solver::write_text_file((dir_ / "file").string(), "");
  EXPECT_THROW(claim_run_directory(dir_ / "file", "", Existing::kRefuse), std::runtime_error);
}

}  // namespace
}  // namespace ovaldem::run
