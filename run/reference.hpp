// SPDX-License-Identifier: MIT
#pragma once
// The manual's tables of what goes in and what comes out, made from the code
// that reads and writes them (`ovaldem reference`, docs/case-files.md and
// docs/outputs.md): every case-file key as the parser reads it (its type,
// default and range) with its unit and description; every series.csv
// column; every summary.json key. A key the parser reads without a
// description here is a gap a test finds (undescribed_case_keys).

#include <string>
#include <vector>

namespace ovaldem::run {

struct CaseKey {
  std::string key;  // dotted; a section as [name]
  std::string type, unit, fallback, range, what;
};
// Every key of a case file, in the parser's order.
std::vector<CaseKey> case_keys();
// Keys the parser reads that have no description, and descriptions of keys
// it does not read: both empty in a sound build.
std::vector<std::string> undescribed_case_keys();
std::vector<std::string> stale_case_key_descriptions();

// The tables as Markdown: "case-keys", "series-columns", "summary-keys".
// Throws std::invalid_argument for another name.
std::string reference_table(const std::string& name);
const std::vector<std::string>& reference_table_names();

}  // namespace ovaldem::run
