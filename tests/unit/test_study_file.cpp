// SPDX-License-Identifier: MIT
// Study files (run/study_file.hpp): the points a grid and a zip make, their
// names and cases, and the errors that name the file, line and key.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "run/case_file.hpp"
#include "run/study_file.hpp"
#include "temp_dir.hpp"

namespace ovaldem::run {
namespace {

namespace fs = std::filesystem;

class StudyFile : public ::testing::Test {
 protected:
  // A study of the tiny case with `body` after its name and base.
  std::string write(const std::string& body) {
    const fs::path path = dir_ / "study.toml";
    std::ofstream(path) << "name = \"unit\"\nbase = \"" << OVALDEM_SOURCE_DIR << "/tests/cases/tiny-shear.toml\"\n"
                        << body;
    return path.string();
  }
  // The message of load_study's error.
  std::string error_of(const std::string& body) {
    try {
      load_study(write(body));
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "";
  }
  const test::TempDir temp_{"ovaldem_study_file"};
  const fs::path& dir_ = temp_.path();
};

TEST_F(StudyFile, AGridVariesTheLastAxisFastestAndEachPointIsItsCase) {
  const Study s =
      load_study(write("[set]\n\"shear.final_strain\" = 0.004\n[axes]\n"
                       "\"elements.flatness\" = [1.0, 0.5]\nseed = [1, 2, 3]\n"));
  ASSERT_EQ(s.points.size(), 6u);
  EXPECT_EQ(s.axes, (std::vector<std::string>{"elements.flatness", "seed"}));
  EXPECT_EQ(s.points[0].name, "flatness-1_seed-1");
  EXPECT_EQ(s.points[1].name, "flatness-1_seed-2");
  EXPECT_EQ(s.points[5].name, "flatness-0.5_seed-3");
  for (const StudyPoint& p : s.points) {
    const Case c = parse_case(p.case_text, p.name);
    EXPECT_EQ(c.name, "unit/" + p.name);
    EXPECT_EQ(std::to_string(c.preparation.assembly.seed), p.parameters[1].second);
    EXPECT_DOUBLE_EQ(c.preparation.assembly.flatness, std::stod(p.parameters[0].second));
    EXPECT_DOUBLE_EQ(c.shear.final_strain, 0.004);  // [set] reaches every point
  }
  EXPECT_NE(s.find("flatness-0.5_seed-2"), nullptr);
  EXPECT_EQ(s.find("flatness-0.3_seed-2"), nullptr);
}

TEST_F(StudyFile, AZipTakesTheValuesTogether) {
  const Study s =
      load_study(write("combine = \"zip\"\n[axes]\n\"elements.flatness\" = [1.0, 0.8, 0.5]\n"
                       "seed = [4, 5, 6]\n"));
  ASSERT_EQ(s.points.size(), 3u);
  EXPECT_EQ(s.points[1].name, "flatness-0.8_seed-5");
}

TEST_F(StudyFile, AxesSharingALastPartAreNamedInFull) {
  const Study s = load_study(write("[axes]\n\"compression.servo_gain\" = [0.1]\n\"shear.servo_gain\" = [2.0]\n"));
  ASSERT_EQ(s.points.size(), 1u);
  EXPECT_EQ(s.points[0].name, "compression-servo_gain-0.1_shear-servo_gain-2");
}

TEST_F(StudyFile, ErrorsNameTheFileTheLineAndTheKey) {
  const std::string path = (dir_ / "study.toml").string();
  EXPECT_EQ(error_of("[axes]\nseed = [1, 1]\n"), path + ":4: seed: the value 1 is repeated");
  EXPECT_EQ(error_of("combine = \"zip\"\n[axes]\nseed = [1, 2]\n\"elements.flatness\" = [1.0]\n"),
            path + ":6: elements.flatness: has 1 values and seed 2: zipped axes need as many");
  EXPECT_EQ(
      error_of("[axes]\n\"material.friction_deg\" = [30.0, 95.0]\n").rfind(path + ":4: material.friction_deg: ", 0),
      0u);
  EXPECT_EQ(error_of("sead = 1\n[axes]\nseed = [1]\n"), path + ":3: sead: unknown key (misspelt?)");
  EXPECT_EQ(error_of(""), path + ": [axes]: missing or empty (at least one case key and its values)");
}

}  // namespace
}  // namespace ovaldem::run
