// SPDX-License-Identifier: MIT
#include "run/toml_file.hpp"

#include <sstream>

#include "run/case_file.hpp"

namespace ovaldem::run {

toml::table parse_toml(const std::string& text, const std::string& path) {
  try {
    return toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream msg;
    msg << path << ":" << e.source().begin.line << ": " << e.description();
    throw CaseError(msg.str());
  }
}

void fail_at(const std::string& path, const toml::node* node, const std::string& key, const std::string& what) {
  std::ostringstream msg;
  msg << path;
  if (node && node->source().begin.line > 0) msg << ":" << node->source().begin.line;
  msg << ": " << key << ": " << what;
  throw CaseError(msg.str(), key, what);
}

}  // namespace ovaldem::run
