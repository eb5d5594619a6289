// SPDX-License-Identifier: MIT
#include "apps/view/access.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ovaldem::view {

namespace {

// "localhost:8080" -> "localhost", "[::1]:80" -> "::1", "http://127.0.0.1:9" -> "127.0.0.1".
std::string host_part(std::string h) {
  if (const auto scheme = h.find("://"); scheme != std::string::npos) h = h.substr(scheme + 3);
  if (!h.empty() && h[0] == '[') return h.substr(1, h.find(']') - 1);
  if (std::count(h.begin(), h.end(), ':') == 1) h = h.substr(0, h.find(':'));
  return h;
}

bool is_loopback(const std::string& host) { return host == "localhost" || host == "::1" || host.rfind("127.", 0) == 0; }

}  // namespace

bool is_loopback_host(const std::string& host) { return is_loopback(host_part(host)); }

std::string random_token() {
  unsigned char bytes[32];
  std::ifstream urandom("/dev/urandom", std::ios::binary);
  if (!urandom.read(reinterpret_cast<char*>(bytes), sizeof bytes))
    throw std::runtime_error("cannot read /dev/urandom for the viewer's token (give one with --token)");
  std::string hex;
  for (const unsigned char b : bytes) {
    char digits[3];
    std::snprintf(digits, sizeof digits, "%02x", b);
    hex += digits;
  }
  return hex;
}

bool is_valid_token(const std::string& token) {
  return token.size() >= 16 && token.size() <= 256 && std::all_of(token.begin(), token.end(), [](char ch) {
           return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '.' || ch == '_' || ch == '~';
         });
}

bool same_token(const std::string& given, const std::string& token) {
  unsigned diff = given.size() != token.size();
  for (std::size_t i = 0; i < token.size(); ++i)
    diff |= static_cast<unsigned char>(token[i]) ^ static_cast<unsigned char>(i < given.size() ? given[i] : 0);
  return diff == 0;
}

std::string cookie_value(const std::string& header, const std::string& name) {
  std::istringstream in(header);
  for (std::string item; std::getline(in, item, ';');) {
    item.erase(0, item.find_first_not_of(' '));
    if (item.size() > name.size() && item.compare(0, name.size(), name) == 0 && item[name.size()] == '=')
      return item.substr(name.size() + 1);
  }
  return "";
}

}  // namespace ovaldem::view
