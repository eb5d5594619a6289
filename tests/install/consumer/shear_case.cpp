// SPDX-License-Identifier: MIT
// Prepares and shears a case through an installed ovaldem's libraries, as
// `ovaldem run` does, and writes its final state: the test compares it with
// `ovaldem run`'s, byte for byte.
//   shear_case CASE.toml FINAL.state

#include <cstdio>
#include <exception>

#include "run/case_file.hpp"
#include "solver/shear_test.hpp"
#include "solver/specimen.hpp"
#include "solver/state_io.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: shear_case CASE.toml FINAL.state\n");
    return 2;
  }
  try {
    const ovaldem::run::Case c = ovaldem::run::load_case(argv[1]);
    ovaldem::solver::Specimen specimen = ovaldem::solver::prepare_specimen(c.world, c.preparation);
    ovaldem::solver::World world = specimen.world;
    ovaldem::solver::ShearTest test(world, c.shear);
    // Samples where `ovaldem run` takes them: the energy balance counts from the first.
    for (long k = 0; !test.done(); ++k) test.step(k % c.output.sample_every == 0);
    ovaldem::solver::save_state(argv[2], world, &test);
    std::printf("sheared %s to gamma %.4f in %ld steps\n", c.name.c_str(), test.gamma(), test.steps_done());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shear_case: %s\n", e.what());
    return 1;
  }
  return 0;
}
