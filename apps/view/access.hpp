// SPDX-License-Identifier: MIT
#pragma once
// Who may reach the viewer: loopback hosts and origins, and the token a
// request carries (a query on the page, an Authorization header or the
// cookie the page set), checked before any route (view_server.cpp).

#include <string>

namespace ovaldem::view {

// "localhost", "::1", "127.x.y.z" (a port or brackets may follow).
bool is_loopback_host(const std::string& host);
// 32 random bytes from /dev/urandom, as 64 hex digits.
std::string random_token();
// 16 to 256 letters, digits, '-', '.', '_' or '~' (it goes into a cookie).
bool is_valid_token(const std::string& token);

// Compares every byte of the token whatever differs first, so that the
// answer's time tells nothing of how much of a guess was right.
bool same_token(const std::string& given, const std::string& token);
// The value of cookie `name` in a Cookie header ("a=1; b=2"); "" when absent.
std::string cookie_value(const std::string& header, const std::string& name);

}  // namespace ovaldem::view
