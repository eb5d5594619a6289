// SPDX-License-Identifier: MIT
// The texts of a build's provenance (solver/provenance.hpp); the values
// themselves are generated at build time (solver/provenance.cmake).

#include "solver/provenance.hpp"

#include "solver/simd.hpp"

namespace ovaldem::solver {

std::string version_with_commit() {
  const Provenance& p = provenance();
  return std::string(p.version) + "+" + p.commit + (p.dirty ? "-dirty" : "");
}

std::string software_name() { return "ovaldem " + version_with_commit(); }

std::string provenance_line() {
  const Provenance& p = provenance();
  return std::string("ovaldem ") + p.version + "\ncommit " + p.commit +
         (p.dirty ? " (dirty: uncommitted changes)" : "") + "\nbuild " +
         (*p.build_type ? p.build_type : "unspecified") + "\nsimd " + simd::name(simd::level());
}

}  // namespace ovaldem::solver
