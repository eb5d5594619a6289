// SPDX-License-Identifier: MIT
// The manual's generated tables (run/reference.hpp) against the code they
// describe: every key the case parser reads has a description and none is
// described that it does not read; the table gives the parser's own default
// and range; every series.csv column is described, in the header's order;
// and every key that summary.json holds, written for each kind of run
// (monotonic with a density target and an active band, cyclic, cyclic
// stress), is described, and every description is of a key some run writes.

#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>

#include "run/case_file.hpp"
#include "run/json_file.hpp"
#include "run/reference.hpp"
#include "run/series_csv.hpp"
#include "run/summary.hpp"
#include "temp_dir.hpp"

namespace ovaldem::run {
namespace {

namespace fs = std::filesystem;

TEST(Reference, EveryKeyTheParserReadsIsDescribedAndNoOther) {
  EXPECT_EQ(undescribed_case_keys(), std::vector<std::string>{});
  EXPECT_EQ(stale_case_key_descriptions(), std::vector<std::string>{});
}

const CaseKey& key_of(const std::vector<CaseKey>& keys, const std::string& name) {
  for (const CaseKey& k : keys)
    if (k.key == name) return k;
  throw std::runtime_error("no key " + name);
}

// Values the parser holds (run/case_file.cpp and the structs' defaults),
// as the table states them.
TEST(Reference, TheCaseKeyTableGivesTheParsersDefaultsAndRanges) {
  const std::vector<CaseKey> keys = case_keys();
  EXPECT_EQ(keys.size(), 65u);  // 4 top-level keys, 8 sections, 53 keys in them
  // The rolling spring's default is Ai et al.'s, stated as a formula.
  const CaseKey& roll = key_of(keys, "material.rolling_stiffness");
  EXPECT_EQ(roll.unit, "N/m");
  EXPECT_EQ(roll.fallback, "2.25 kn rolling_friction^2 (Ai et al. 2011)");
  const CaseKey& rate = key_of(keys, "shear.servo_max_rate");
  EXPECT_EQ(rate.type, "number");
  EXPECT_EQ(rate.unit, "1/s");
  EXPECT_EQ(rate.fallback, "1");
  EXPECT_EQ(rate.range, "(0, 1000]");
  const CaseKey& count = key_of(keys, "elements.count");
  EXPECT_EQ(count.type, "whole number");
  EXPECT_EQ(count.fallback, "1000");
  EXPECT_EQ(count.range, "[2, 1000000]");
  EXPECT_EQ(key_of(keys, "shear.gravity").fallback, "true");
  EXPECT_EQ(key_of(keys, "shear.loading").fallback, "\"monotonic\"");
  EXPECT_EQ(key_of(keys, "compression.sigma_v0").type, "stress");
  EXPECT_EQ(key_of(keys, "[guard]").type, "section");
  EXPECT_EQ(key_of(keys, "output.window").fallback, "0.02");
  const std::string md = reference_table("case-keys");
  EXPECT_NE(md.find("| `guard.max_energy_error` | number |  | `0.1` | (0, 1e+06] | "), std::string::npos) << md;
  EXPECT_THROW(reference_table("keys"), std::invalid_argument);
}

TEST(Reference, EverySeriesColumnIsDescribedInTheHeadersOrder) {
  std::string header;
  for (const SeriesColumn& c : series_columns()) {
    EXPECT_FALSE(c.what.empty()) << c.name;
    header += (header.empty() ? "" : ",") + c.name;
  }
  EXPECT_EQ(header + "\n", series_header(true));
  // Without rolling resistance: the same less the two rolling columns, last.
  const std::string rolling = ",rolling_energy_J,dissipated_rolling_J\n";
  const std::string full = header + "\n";
  ASSERT_TRUE(full.ends_with(rolling)) << full;
  std::string without = full.substr(0, full.size() - rolling.size());
  without.append("\n");
  EXPECT_EQ(without, series_header(false));
}

class SummaryKeys : public ::testing::Test {
 protected:
  // The keys of the summary of a run of `loading`: every optional part present.
  std::set<std::string> keys_written(solver::ShearParams::Loading loading) {
    Case c = load_case(OVALDEM_SOURCE_DIR "/tests/cases/tiny-shear.toml");
    c.shear.loading = loading;
    c.world.contact.rolling.friction = 0.1;  // (the rolling resistance's key)
    CaseResult r;
    r.density = solver::DensitySearch{0.2, 0.3, 0.25, {{0.0, 0.2}, {45.0, 0.3}}};
    r.stages = {{"fall", 1000, 2e-3, 0.1, "its end"}};
    solver::ShearSummary s;
    s.cycles.resize(2);
    FinalBand band;
    band.measured = true;
    band.voids = true;
    analysis::ActiveBand active;
    active.windows = 3;
    write_summary(dir_, c, r, s, {}, band, active);
    std::set<std::string> keys;
    const Json j = read_json_file((dir_ / "summary.json").string());
    for (auto k = j.begin(); k != j.end(); ++k) keys.insert(k.key());
    return keys;
  }
  const test::TempDir temp_{"ovaldem_reference"};
  const fs::path& dir_ = temp_.path();
};

TEST_F(SummaryKeys, EveryKeyWrittenIsDescribedAndEveryDescribedKeyIsWritten) {
  std::set<std::string> described, written;
  for (const SummaryKey& k : summary_keys()) {
    EXPECT_FALSE(k.what.empty()) << k.key;
    EXPECT_TRUE(described.insert(k.key).second) << k.key << " twice";
  }
  for (const auto loading : {solver::ShearParams::Loading::kMonotonic, solver::ShearParams::Loading::kCyclic,
                             solver::ShearParams::Loading::kCyclicStress})
    for (const std::string& k : keys_written(loading)) {
      EXPECT_TRUE(described.count(k)) << "summary.json key " << k << " (" << solver::loading_name(loading)
                                      << ") has no description in run/summary.cpp's summary_keys()";
      written.insert(k);
    }
  for (const std::string& k : described) EXPECT_TRUE(written.count(k)) << k << " is described but never written";
}

}  // namespace
}  // namespace ovaldem::run
