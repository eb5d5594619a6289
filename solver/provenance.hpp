// SPDX-License-Identifier: MIT
#pragma once
// Which build made a result: the version, the git commit it was built from
// (and whether the tree had uncommitted changes), the build type, and the
// SIMD level the kernels run at. Written into summary.json, manifest.json,
// PNG metadata and movie tags, and printed by `ovaldem --version`, so that
// a table in a paper can say which build made it. The commit is read at
// build time (solver/provenance.cmake), not at configure time.

#include <string>

namespace ovaldem::solver {

struct Provenance {
  const char* version;     // the project's version (CMakeLists.txt)
  const char* commit;      // 12 hex digits, or "unknown" outside a git checkout
  bool dirty;              // tracked files differed from the commit
  const char* build_type;  // Release, Debug, ...
};
const Provenance& provenance();

// "0.1.0+14bb3dc1a2b3" ("...-dirty" with changes): what "Software" names.
std::string version_with_commit();
// "ovaldem 0.1.0+14bb3dc1a2b3": the PNG and movie "Software" tag.
std::string software_name();
// The --version text: version, commit, build type and SIMD level.
std::string provenance_line();

}  // namespace ovaldem::solver
