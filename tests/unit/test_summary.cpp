// SPDX-License-Identifier: MIT
// summary.json (run/summary.hpp) is JSON that other tools read: a value
// that is not finite is written as null, every string is escaped, and
// Python's own json module reads the file back.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>

#include "run/case_file.hpp"
#include "run/json_file.hpp"
#include "run/summary.hpp"
#include "solver/output_file.hpp"
#include "temp_dir.hpp"

namespace ovaldem::run {
namespace {

namespace fs = std::filesystem;

class Summary : public ::testing::Test {
 protected:
  const test::TempDir temp_{"ovaldem_summary"};
  const fs::path& dir_ = temp_.path();
};

TEST_F(Summary, NonFiniteValuesAreNullAndPythonReadsTheFile) {
  Case c = load_case(OVALDEM_SOURCE_DIR "/tests/cases/tiny-shear.toml");
  c.name = "quote \" backslash \\ tab \t newline \n end";  // every kind of character a name could hold
  CaseResult r;
  r.packing_fraction = std::numeric_limits<double>::quiet_NaN();
  r.void_ratio = 0.25;
  r.shear_steps = 1234;
  solver::ShearSummary s;
  s.peak_friction_deg = std::numeric_limits<double>::infinity();
  s.energy_balance_error = -std::numeric_limits<double>::infinity();
  s.large_strain_friction_deg = 21.123456789;  // written to 8 significant digits
  s.kappa_min = -1.0;                          // never reached
  write_summary(dir_, c, r, s, {}, FinalBand{}, std::nullopt);
  const std::string path = (dir_ / "summary.json").string();
  ASSERT_TRUE(fs::exists(path));

  const Json j = read_json_file(path);
  EXPECT_EQ(j["case"], c.name);
  EXPECT_TRUE(j["packing_fraction"].is_null());
  EXPECT_TRUE(j["peak_friction_deg"].is_null());
  EXPECT_TRUE(j["energy_balance_error"].is_null());
  EXPECT_TRUE(j["kappa_min"].is_null());
  EXPECT_EQ(j["void_ratio"], 0.25);
  EXPECT_EQ(j["shear_steps"], 1234);
  EXPECT_EQ(j["large_strain_friction_deg"], 21.123457);
  EXPECT_EQ(j.begin().key(), "case");  // in the order written

  // Python's json module, strict about what is JSON (NaN and Infinity refused).
  const std::string check =
      "python3 -c \"import json, math, sys\n"
      "refuse = lambda name: sys.exit('not JSON: ' + name)\n"
      "j = json.load(open(sys.argv[1]), parse_constant=refuse)\n"
      "assert j['packing_fraction'] is None and j['peak_friction_deg'] is None, j\n"
      "assert j['energy_balance_error'] is None and j['kappa_min'] is None, j\n"
      "assert j['case'] == 'quote \\\" backslash \\\\\\\\ tab \\t newline \\n end', repr(j['case'])\n"
      "assert j['void_ratio'] == 0.25 and j['shear_steps'] == 1234, j\n"
      "\" " +
      path;
  EXPECT_EQ(std::system(check.c_str()), 0) << check;
}

TEST_F(Summary, AReadErrorNamesTheFileAndTheLine) {
  const std::string path = (dir_ / "broken.json").string();
  solver::write_text_file(path, "{\n  \"a\": 1,\n  \"b\": nan\n}\n");
  try {
    read_json_file(path);
    FAIL() << "parsed";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
    EXPECT_NE(what.find("line 3"), std::string::npos) << what;
  }
  EXPECT_THROW(read_json_file((dir_ / "absent.json").string()), std::runtime_error);
}

}  // namespace
}  // namespace ovaldem::run
