// SPDX-License-Identifier: MIT
// A study's points on disk (run/sweep_points.hpp): each point's state read
// from its directory alone, the manifest, and sweep.csv with its quoting.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "run/json_file.hpp"
#include "run/point_status.hpp"
#include "run/series_csv.hpp"
#include "run/shared_specimen.hpp"
#include "run/study_file.hpp"
#include "run/sweep_table.hpp"
#include "solver/output_file.hpp"
#include "temp_dir.hpp"

namespace ovaldem::run {
namespace {

namespace fs = std::filesystem;

class SweepPoints : public ::testing::Test {
 protected:
  void SetUp() override {
    std::ofstream(dir_ / "study.toml") << "name = \"points\"\nbase = \"" << OVALDEM_SOURCE_DIR
                                       << "/tests/cases/tiny-shear.toml\"\n[axes]\nseed = [1, 2, 3, 4]\n";
    study_ = load_study((dir_ / "study.toml").string());
    out_ = dir_ / "out";
    place_points(study_, out_);
  }
  fs::path point(int k) const { return out_ / study_.points[static_cast<std::size_t>(k)].name; }
  const test::TempDir temp_{"ovaldem_sweep_points"};
  const fs::path& dir_ = temp_.path();
  fs::path out_;
  Study study_;
};

TEST_F(SweepPoints, AStateIsWhatTheDirectoryHolds) {
  using State = PointStatus::State;
  EXPECT_EQ(point_status(point(0)).state, State::kPending);
  EXPECT_FALSE(point_status(point(0)).partial);
  EXPECT_EQ(solver::read_text_file((point(0) / "case.toml").string()), study_.points[0].case_text);

  char host[256] = {};
  ::gethostname(host, sizeof host - 1);
  solver::write_text_file((point(1) / "running").string(), std::string(host) + " " + std::to_string(::getpid()) + "\n");
  EXPECT_EQ(point_status(point(1)).state, State::kRunning);  // this process is alive
  EXPECT_EQ(point_status(point(1)).where, std::string(host) + " " + std::to_string(::getpid()));
  // A local process that is gone left its run behind: pending, resumable.
  solver::write_text_file((point(1) / "running").string(), std::string(host) + " 999999999\n");
  solver::write_text_file((point(1) / "specimen.state").string(), "");
  EXPECT_EQ(point_status(point(1)).state, State::kPending);
  EXPECT_TRUE(point_status(point(1)).partial);

  solver::write_text_file((point(2) / "error.txt").string(), "free fall did not settle, at all\n");
  EXPECT_EQ(point_status(point(2)).state, State::kFailed);
  EXPECT_EQ(point_status(point(2)).error, "free fall did not settle, at all");

  write_json_file((point(3) / "summary.json").string(),
                  {{"peak_friction_deg", 21.5}, {"prepare_wall_s", 1.5}, {"shear_wall_s", 2.25}});
  solver::write_text_file((point(3) / "final.state").string(), "");
  EXPECT_EQ(point_status(point(3)).state, State::kDone);
  EXPECT_EQ(point_status(point(3)).wall_s, 3.75);
}

TEST_F(SweepPoints, TheManifestAndTheTableSayTheSame) {
  solver::write_text_file((point(2) / "error.txt").string(), "a \"quoted\", comma'd error\n");
  write_json_file(
      (point(3) / "summary.json").string(),
      {{"peak_friction_deg", 21.5}, {"void_ratio", nullptr}, {"prepare_wall_s", 1.0}, {"shear_wall_s", 2.0}});
  solver::write_text_file((point(3) / "final.state").string(), "");
  write_manifest(study_, out_);
  const Json m = read_json_file((out_ / "manifest.json").string());
  EXPECT_EQ(m["study"], "points");
  ASSERT_EQ(m["points"].size(), 4u);
  EXPECT_EQ(m["points"][0]["parameters"]["seed"], "1");
  EXPECT_EQ(m["points"][2]["state"], "failed");
  EXPECT_EQ(m["points"][2]["error"], "a \"quoted\", comma'd error");
  EXPECT_EQ(m["points"][3]["wall_s"], 3.0);

  EXPECT_EQ(collect_sweep(study_, out_), 1);
  const TextTable t = read_csv_text((out_ / "sweep.csv").string());
  const std::size_t state = t.index("state", "sweep.csv"), error = t.index("error", "sweep.csv");
  const std::size_t friction = t.index("peak_friction_deg", "sweep.csv");
  ASSERT_EQ(t.rows.size(), 4u);
  EXPECT_EQ(t.rows[2][state], "failed");
  EXPECT_EQ(t.rows[2][error], "a \"quoted\", comma'd error");  // quoted and read back whole
  EXPECT_EQ(t.rows[3][friction], "21.5");
  EXPECT_EQ(t.rows[0][friction], "");
  EXPECT_THROW(t.index("void_ratio", "sweep.csv"), std::runtime_error);  // null: no value, no column
}

// sweep.csv's cost of a preparation (issue 52): steps per rebuild and the
// share of element-steps in free flight over all its stages, weighted by
// their steps; none where a stage was prepared before they were counted.
TEST_F(SweepPoints, ThePreparationsCostIsSummedOverItsStages) {
  const Json stage_a = {{"steps", 3000}, {"rebuilds", 100}, {"free_flight_share", 0.8}};
  const Json stage_b = {{"steps", 1000}, {"rebuilds", 20}, {"free_flight_share", 0.0}};
  const Json old_stage = {{"steps", 1000}};
  for (int k : {1, 3}) {
    const Json stages =
        k == 1 ? Json{{"fall", stage_a}, {"landing", old_stage}} : Json{{"fall", stage_a}, {"landing", stage_b}};
    write_json_file((point(k) / "summary.json").string(),
                    {{"prepare_steps_by_stage", stages}, {"prepare_wall_s", 1.0}, {"shear_wall_s", 2.0}});
    solver::write_text_file((point(k) / "final.state").string(), "");
  }
  EXPECT_EQ(collect_sweep(study_, out_), 2);
  const TextTable t = read_csv_text((out_ / "sweep.csv").string());
  const std::size_t per_rebuild = t.index("prepare_steps_per_rebuild", "sweep.csv");
  const std::size_t free_flight = t.index("prepare_free_flight_share", "sweep.csv");
  EXPECT_EQ(t.rows[3][per_rebuild], "33.33");  // 4000 steps, 120 rebuilds, to 4 digits
  EXPECT_EQ(t.rows[3][free_flight], "0.6");    // (3000 x 0.8 + 1000 x 0) / 4000
  EXPECT_EQ(t.rows[1][per_rebuild], "");
  EXPECT_EQ(t.rows[1][free_flight], "");
  EXPECT_EQ(t.rows[1][t.index("prepare_landing_steps", "sweep.csv")], "1000");
}

}  // namespace
}  // namespace ovaldem::run
