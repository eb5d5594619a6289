// SPDX-License-Identifier: MIT
#include "run/json_file.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "solver/output_file.hpp"
#include "solver/provenance.hpp"

namespace ovaldem::run {

Json read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return Json::parse(text.str());
  } catch (const Json::parse_error& e) {
    // "[json.exception.parse_error.101] parse error at line 3, column 1: ..."
    std::string what = e.what();
    const std::size_t at = what.find("] ");
    throw std::runtime_error(path + ": " + (at == std::string::npos ? what : what.substr(at + 2)));
  }
}

void write_json_file(const std::string& path, const Json& j) { solver::write_text_file(path, j.dump(2) + "\n"); }

Json rounded(double v, int digits) {
  if (!std::isfinite(v)) return nullptr;
  char text[40];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return std::strtod(text, nullptr);
}

double number_or(const Json& object, const std::string& key, double fallback) {
  if (!object.is_object()) return fallback;
  const auto it = object.find(key);
  return it != object.end() && it->is_number() ? it->get<double>() : fallback;
}

void add_provenance(Json& j) {
  const solver::Provenance& p = solver::provenance();
  j["ovaldem_version"] = p.version;
  j["ovaldem_commit"] = p.commit;
  j["ovaldem_dirty"] = p.dirty;
}

}  // namespace ovaldem::run
