// SPDX-License-Identifier: MIT
// Case files: the shipped cases load; mistakes are named with file and line.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "run/case_file.hpp"

namespace ovaldem::run {
namespace {

namespace fs = std::filesystem;

const fs::path kCases = fs::path(OVALDEM_SOURCE_DIR) / "apps" / "cases";

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The error message for the monotonic-oval case with one text replacement.
// ctest runs the cases of this file in parallel processes: one file each.
fs::path scratch_case(const std::string& stem) {
  return fs::temp_directory_path() / (stem + "_" + std::to_string(::getpid()) + ".toml");
}

std::string error_for(const std::string& from, const std::string& to) {
  std::string text = read(kCases / "monotonic-oval.toml");
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
  const fs::path path = scratch_case("ovaldem_bad_case");
  std::ofstream(path) << text;
  try {
    load_case(path.string());
  } catch (const CaseError& e) {
    fs::remove(path);
    return e.what();
  }
  fs::remove(path);
  return "";
}

TEST(CaseFile, TheSixPaperCasesLoad) {
  int n = 0;
  for (const char* name : {"monotonic-circle", "monotonic-oval", "cyclic-dense-circle", "cyclic-dense-oval",
                           "cyclic-loose-circle", "cyclic-loose-oval"}) {
    const Case c = load_case((kCases / (std::string(name) + ".toml")).string());
    EXPECT_EQ(c.name, name);
    EXPECT_EQ(c.preparation.assembly.count, 1000);
    EXPECT_DOUBLE_EQ(c.world.contact.kn, 6.6e7);
    EXPECT_DOUBLE_EQ(c.world.contact.eta_t, 0.8);
    EXPECT_DOUBLE_EQ(c.world.dt, 2e-6);
    const bool loose = std::string(name).find("loose") != std::string::npos;
    EXPECT_NEAR(c.preparation.sigma_v0, (loose ? 1.0 : 0.06) * 98066.5, 1e-9);
    EXPECT_DOUBLE_EQ(c.preparation.assembly.flatness, std::string(name).find("oval") != std::string::npos ? 0.5 : 1.0);
    ++n;
  }
  EXPECT_EQ(n, 6);
}

TEST(CaseFile, UnknownKeyIsNamedWithItsLine) {
  const std::string msg = error_for("amplitude = 0.06", "amplitud = 0.06");
  EXPECT_NE(msg.find(scratch_case("ovaldem_bad_case").filename().string() + ":"), std::string::npos) << msg;
  EXPECT_NE(msg.find("shear.amplitud: unknown key"), std::string::npos) << msg;
}

TEST(CaseFile, NegativeStiffnessIsRefused) {
  const std::string msg = error_for("kn = 6.6e7", "kn = -6.6e7");
  EXPECT_NE(msg.find("material.kn"), std::string::npos) << msg;
  EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
}

TEST(CaseFile, MissingSectionIsNamed) {
  const std::string msg = error_for("[material]", "[materials]");
  EXPECT_NE(msg.find("materials: unknown key"), std::string::npos) << msg;
  std::string text = read(kCases / "monotonic-oval.toml");
  const auto start = text.find("[shear]"), end = text.find("[output]");
  text.erase(start, end - start);
  const fs::path path = scratch_case("ovaldem_no_shear");
  std::ofstream(path) << text;
  try {
    load_case(path.string());
    FAIL() << "accepted a case without [shear]";
  } catch (const CaseError& e) {
    EXPECT_NE(std::string(e.what()).find("[shear]: missing section"), std::string::npos) << e.what();
  }
  fs::remove(path);
}

TEST(CaseFile, BadValuesAreNamed) {
  EXPECT_NE(error_for("loading = \"monotonic\"", "loading = \"sideways\"").find("shear.loading"), std::string::npos);
  EXPECT_NE(error_for("\"0.06 kgf/cm2\"", "\"0.06 psi\"").find("unknown unit 'psi'"), std::string::npos);
  EXPECT_NE(error_for("count = 1000", "count = 10.5").find("elements.count: must be a whole number"),
            std::string::npos);
  EXPECT_NE(error_for("flatness = 0.5", "flatness = 1.5").find("elements.flatness"), std::string::npos);
  EXPECT_NE(error_for("seed = 1", "seed = [1").find(scratch_case("ovaldem_bad_case").filename().string() + ":"),
            std::string::npos);
  EXPECT_NE(error_for("seed = 1", "seed = 1\nthreads = -2").find("threads: = -2 is out of range [0, 256]"),
            std::string::npos);
  EXPECT_NE(error_for("max_time = 3.0", "max_time = 3.0\nsettling_damping = -1").find("preparation.settling_damping"),
            std::string::npos);
  EXPECT_NE(error_for("max_time = 3.0", "max_time = 3.0\ncloud = \"hexagonal\"")
                .find("preparation.cloud: must be \"lattice\" or \"rows\", not \"hexagonal\""),
            std::string::npos);
  EXPECT_NE(error_for("loading = \"monotonic\"", "loading = \"cyclic-stress\"\nservo_filter_time = -1")
                .find("shear.servo_filter_time"),
            std::string::npos);
}

// The keys of stress-controlled cycles and of density targets (issue 16).
TEST(CaseFile, StressControlAndDensityKeysAreNamedWithTheirLine) {
  const std::string file = scratch_case("ovaldem_bad_case").filename().string() + ":";
  auto named = [&](const std::string& error, const std::string& what) {
    EXPECT_NE(error.find(file), std::string::npos) << error;
    EXPECT_NE(error.find(what), std::string::npos) << error;
  };
  named(error_for("loading = \"monotonic\"", "loading = \"cyclic-stress\"\nwaveform = \"square\""),
        "shear.waveform: must be \"sine\" or \"triangle\", not \"square\"");
  named(error_for("loading = \"monotonic\"", "loading = \"cyclic-stress\"\ncsr = -0.1"),
        "shear.csr: = -0.1 is out of range");
  named(error_for("loading = \"monotonic\"", "frequency = 0"), "shear.frequency: = 0 is out of range");
  named(error_for("loading = \"monotonic\"", "liquefaction_sigma_ratio = 1.5"), "shear.liquefaction_sigma_ratio");
  named(error_for("deposition_friction_deg = 5.0", "target_relative_density = 1.5"),
        "preparation.target_relative_density: = 1.5 is out of range [0, 1]");
  named(error_for("deposition_friction_deg = 5.0", "target_void_ratio = 0.2\ntarget_relative_density = 0.5"),
        "preparation.target_relative_density: give target_void_ratio or target_relative_density, not both");
  named(error_for("deposition_friction_deg = 5.0", "deposition_friction_deg = 5.0\ntarget_void_ratio = 0.2"),
        "preparation.target_void_ratio: the search sets the deposition friction");
  named(error_for("deposition_friction_deg = 5.0", "target_void_ratio = 0.2\ndensity_trials = 0"),
        "preparation.density_trials: = 0 is out of range [1, 100]");
  EXPECT_EQ(error_for("deposition_friction_deg = 5.0", "target_relative_density = 0.6\nloosest_friction_deg = 40"), "");
}

// The guards' keys (docs/model.md "Energy, regime and guards"): read, and refused out of range.
TEST(CaseFile, GuardKeysAreReadAndChecked) {
  const std::string sample = "state_every_strain = 0.01   # strain between state snapshots";  // the last line
  EXPECT_NE(error_for(sample, sample + "\n[guard]\nmax_overlap_ratio = 1.5")
                .find("guard.max_overlap_ratio: = 1.5 is out of range"),
            std::string::npos);
  EXPECT_NE(
      error_for(sample, sample + "\n[guard]\nmax_energy_error = 0").find("guard.max_energy_error: = 0 is out of range"),
      std::string::npos);
  EXPECT_NE(error_for(sample, sample + "\n[guard]\nmax_overlap = 0.5").find("guard.max_overlap: unknown key"),
            std::string::npos);
  std::string text = read(kCases / "monotonic-oval.toml");
  text += "\n[guard]\nmax_overlap_ratio = 0.3\nmax_energy_error = 0.02\n";
  const Case c = parse_case(text, "guarded.toml");
  EXPECT_DOUBLE_EQ(c.world.max_overlap_ratio, 0.3);
  EXPECT_DOUBLE_EQ(c.shear.max_energy_error, 0.02);
  const Case d = load_case((kCases / "monotonic-oval.toml").string());
  EXPECT_DOUBLE_EQ(d.world.max_overlap_ratio, 0.5);
  EXPECT_DOUBLE_EQ(d.shear.max_energy_error, 0.1);
}

TEST(CaseFile, StressUnits) {
  EXPECT_DOUBLE_EQ(parse_stress("5884 Pa"), 5884.0);
  EXPECT_DOUBLE_EQ(parse_stress("5.9 kPa"), 5900.0);
  EXPECT_DOUBLE_EQ(parse_stress("1 kgf/cm2"), 98066.5);
  EXPECT_DOUBLE_EQ(parse_stress("0.06 kgf/cm^2"), 0.06 * 98066.5);
  EXPECT_THROW(parse_stress("kPa"), std::invalid_argument);
  EXPECT_THROW(parse_stress("5 kPa extra"), std::invalid_argument);
}

}  // namespace
}  // namespace ovaldem::run
