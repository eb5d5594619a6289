// SPDX-License-Identifier: MIT
#pragma once
// What the case and the study readers share: a TOML text parsed, and every
// error one line naming the file, the line and the key, thrown as CaseError
// (case_file.hpp; a study's keys are a case's, and its own few).

#include <string>

#include <toml++/toml.h>

namespace ovaldem::run {

// The table of `text`, read from `path`; a syntax error is a CaseError
// "path:line: what the parser says".
toml::table parse_toml(const std::string& text, const std::string& path);

// Throws CaseError "path:line: key: what" (the line where `node` has one).
[[noreturn]] void fail_at(const std::string& path, const toml::node* node, const std::string& key,
                          const std::string& what);

}  // namespace ovaldem::run
