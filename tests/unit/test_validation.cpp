// SPDX-License-Identifier: MIT
// Bad parameters are refused with a message naming the value.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "helpers.hpp"

namespace ovaldem::solver {
namespace {

Particles one_disk() {
  Particles p;
  p.add(0.04, 0.01, 0.0, 1.2e-3, 1.2e-3, 2650.0, 1.0);
  return p;
}

std::string error_of(const WorldParams& w) {
  try {
    World world(w, one_disk());
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(Validation, TimeStepAboveTheCriticalStepIsRefused) {
  WorldParams w;
  w.dt = 2e-5;  // the critical step of a 2.4 mm disk at k = 6.6e7 N/m is ~1.56e-5 s
  const std::string msg = error_of(w);
  EXPECT_NE(msg.find("dt = 2e-05 s exceeds the critical step 1.55"), std::string::npos) << msg;
  EXPECT_NE(msg.find("6.6e+07 N/m"), std::string::npos) << msg;
  EXPECT_NE(msg.find("0.0119"), std::string::npos) << msg;  // smallest mass [kg]
  w.dt = 2e-6;
  EXPECT_EQ(error_of(w), "");
}

TEST(Validation, NegativeStiffnessNamesTheKey) {
  WorldParams w;
  w.contact.kn = -1.0;
  EXPECT_NE(error_of(w).find("kn = -1"), std::string::npos);
  w = WorldParams{};
  w.wall.friction_deg = 95.0;
  EXPECT_NE(error_of(w).find("friction_deg"), std::string::npos);
}

}  // namespace
}  // namespace ovaldem::solver
