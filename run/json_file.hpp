// SPDX-License-Identifier: MIT
#pragma once
// JSON files through nlohmann-json: what ovaldem writes (summaries,
// manifests, wall times, density searches) and reads back. Objects keep
// their keys in the order they were written (ordered_json); a number that
// is not finite is written as null, as JSON has no NaN or infinity.

#include <nlohmann/json.hpp>

#include <string>

namespace ovaldem::run {

using Json = nlohmann::ordered_json;

// Reads and parses a file; throws std::runtime_error "PATH: what" when it
// cannot be read or is not JSON.
Json read_json_file(const std::string& path);
// Writes `j` indented by two (and a newline) under a temporary name,
// renamed when complete (solver/output_file.hpp).
void write_json_file(const std::string& path, const Json& j);

// `v` with `digits` significant digits: what the files state, so that a
// summary reads as its text says (the solver's 1e-16 noise is not a result).
// Null when it is not finite.
Json rounded(double v, int digits = 8);
// The member `key` of an object as a number, or `fallback` when absent or
// not a number.
double number_or(const Json& object, const std::string& key, double fallback);
// The build that writes a file (solver/provenance.hpp), as the members
// ovaldem_version, ovaldem_commit and ovaldem_dirty of `j`.
void add_provenance(Json& j);

}  // namespace ovaldem::run
