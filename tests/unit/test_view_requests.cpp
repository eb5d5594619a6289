// SPDX-License-Identifier: MIT
// The viewer refuses what it must (apps/view): malformed requests with
// their reason, other sites, and every request without the token beyond
// loopback.

#include "view_fixture.hpp"

namespace ovaldem::view {
namespace {

TEST_F(View, MalformedFrameRequestsAreRefusedWithAReason) {
  Served s(*states_, nullptr);
  const std::string ok = "/api/frame?index=0&width=600&height=500";
  const struct {
    std::string query, reason;
  } cases[] = {
      {"/api/frame?index=0&width=600&height=500&foo=1", "unknown parameter 'foo'"},
      {"/api/frame?index=0&index=1&width=600&height=500", "given more than once"},
      {"/api/frame?index=3&width=600&height=500", "index=3: expected a whole number in 0..2"},
      {"/api/frame?index=one&width=600&height=500", "index=one"},
      {"/api/frame?index=-1&width=600&height=500", "index=-1"},
      {"/api/frame?width=600&height=500", "'index' is missing"},
      {"/api/frame?index=0&width=600", "'height' is missing"},
      {"/api/frame?index=0&width=100000&height=500", "width=100000"},
      {"/api/frame?index=0&width=600&height=500&color=pressure", "color=pressure: expected one of ux, uy"},
      {"/api/frame?index=0&width=600&height=500&cmap=jet", "cmap=jet"},
      {"/api/frame?index=0&width=600&height=500&lo=1", "give both lo and hi"},
      {"/api/frame?index=0&width=600&height=500&lo=2&hi=1", "lo must be below hi"},
      {"/api/frame?index=0&width=600&height=500&lo=nan&hi=1", "lo=nan"},
      {"/api/frame?index=0&width=600&height=500&zoom=0.5", "zoom=0.5"},
      {"/api/frame?index=0&width=600&height=500&zoom=100", "zoom=100"},
      {"/api/frame?index=0&width=600&height=500&zoom=2&cx=3", "give both cx and cy"},
      {"/api/frame?index=0&width=600&height=500&outline=yes", "outline=yes: expected 0 or 1"},
      {"/api/frame?index=0&width=600&height=500&dpi=300", "unknown parameter 'dpi'"},
      {"/api/frame?index=0&width=600&height=500&cx=" + std::string(100, '1') + "&cy=1", "too long"},
  };
  httplib::Client c = s.client();
  for (const auto& k : cases) {
    const auto r = c.Get(k.query);
    ASSERT_TRUE(r) << k.query;
    EXPECT_EQ(r->status, 400) << k.query;
    EXPECT_EQ(r->get_header_value("Content-Type"), "application/json") << k.query;
    EXPECT_NE(r->body.find(k.reason), std::string::npos) << k.query << " -> " << r->body;
  }
  const auto fine = c.Get(ok);
  ASSERT_TRUE(fine);
  EXPECT_EQ(fine->status, 200);
  const auto missing = c.Get("/api/nothing");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_NE(missing->body.find("no such endpoint: GET /api/nothing"), std::string::npos);
  const auto wrong_method = c.Get("/api/run");
  ASSERT_TRUE(wrong_method);
  EXPECT_EQ(wrong_method->status, 405);
  EXPECT_NE(wrong_method->body.find("GET /api/run: use POST"), std::string::npos) << wrong_method->body;
  EXPECT_EQ(wrong_method->get_header_value("Allow"), "POST");
  EXPECT_EQ(c.Post("/api/frame?index=0&width=600&height=500")->status, 405);
  for (const char* no_options : {"/api/info?x=1", "/api/status?verbose=1", "/api/movie/file?name=/etc/passwd"}) {
    const auto r = c.Get(no_options);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << no_options;
    EXPECT_NE(r->body.find("takes no parameters"), std::string::npos) << r->body;
  }
  const auto long_uri = c.Get("/api/frame?index=0&width=600&height=500&x=" + std::string(9000, 'a'));
  ASSERT_TRUE(long_uri);
  EXPECT_EQ(long_uri->status, 414);
  const auto big_body = c.Post("/api/movie", std::string(10000, 'x'), "text/plain");
  ASSERT_TRUE(big_body);
  EXPECT_EQ(big_body->status, 413);
}

TEST_F(View, OtherSitesCannotReadOrDrive) {
  Served s(*states_, nullptr);
  httplib::Client c = s.client();
  const auto rebound = c.Get("/api/info", {{"Host", "evil.example:8080"}});
  ASSERT_TRUE(rebound);
  EXPECT_EQ(rebound->status, 403);
  EXPECT_NE(rebound->body.find("Host 'evil.example:8080' is not this viewer"), std::string::npos) << rebound->body;
  const auto cross = c.Post("/api/movie?width=400", {{"Origin", "http://evil.example"}}, "", "text/plain");
  ASSERT_TRUE(cross);
  EXPECT_EQ(cross->status, 403);
  EXPECT_NE(cross->body.find("cross-site request refused"), std::string::npos);
  for (const char* host : {"localhost:9000", "127.0.0.1", "[::1]:8080"}) {  // tunnels forward other ports
    const auto ok = c.Get("/api/status", {{"Host", host}});
    ASSERT_TRUE(ok);
    EXPECT_EQ(ok->status, 200) << host;
  }
  const auto same_site = c.Post("/api/pause", {{"Origin", "http://localhost:9000"}}, "", "text/plain");
  ASSERT_TRUE(same_site);
  EXPECT_EQ(same_site->status, 409);  // reached the handler: no run to pause
}

// A token, as beyond loopback (the CLI makes one there). This machine has no
// other interface, so the server with a token is bound to 127.0.0.1: the
// token checks are the same, the loopback Host and Origin checks come on top.
TEST_F(View, ATokenIsRequiredOfEveryRequest) {
  const std::string token = random_token();
  ASSERT_EQ(token.size(), 64u);
  EXPECT_EQ(token.find_first_not_of("0123456789abcdef"), std::string::npos) << token;
  EXPECT_NE(random_token(), token);
  // Everything the server prints while refusing and serving (a lambda, so
  // that a failed ASSERT still ends the capture and shows).
  const auto session = [&] {
    Served s(*states_, nullptr, token);
    httplib::Client c = s.client();
    const std::string cookie = "ovaldem_token_" + std::to_string(s.port());
    const std::pair<std::string, std::string> requests[] = {{"GET", "/"},
                                                            {"GET", "/api/info"},
                                                            {"GET", "/api/status"},
                                                            {"GET", "/api/events"},
                                                            {"GET", "/api/frame?index=0&width=400&height=400"},
                                                            {"GET", "/api/figure?index=0&width=400"},
                                                            {"POST", "/api/run"},
                                                            {"POST", "/api/pause"},
                                                            {"POST", "/api/movie?width=100"},
                                                            {"GET", "/api/movie"},
                                                            {"GET", "/api/movie/file"},
                                                            {"GET", "/api/nothing"}};
    // The answer (of an event stream: its head and first event).
    const auto send = [&](const std::pair<std::string, std::string>& q,
                          const httplib::Headers& h) -> std::optional<httplib::Response> {
      if (q.first == "POST") {
        const auto r = c.Post(q.second.c_str(), h, "", "text/plain");
        return r ? std::optional(*r) : std::nullopt;
      }
      httplib::Response got;
      const auto r = c.Get(
          q.second.c_str(), h,
          [&](const httplib::Response& head) {
            got = head;
            return true;
          },
          [&](const char* data, std::size_t n) {
            got.body.append(data, n);
            return q.second != "/api/events" || got.body.find("\n\n") == std::string::npos;
          });
      return r || !got.body.empty() ? std::optional(got) : std::nullopt;
    };
    std::string wrong = token;
    wrong[40] = wrong[40] == '0' ? '1' : '0';
    const httplib::Headers refused[] = {
        {},
        {{"Authorization", "token " + wrong}},
        {{"Authorization", "token " + token.substr(0, 32)}},  // other lengths
        {{"Authorization", "token " + token + "0"}},
        {{"Authorization", token}},
        {{"Cookie", cookie + "=" + wrong}},
        {{"Cookie", "ovaldem_token_1=" + token}},  // another viewer's
    };
    for (const auto& q : requests)
      for (const httplib::Headers& h : refused) {
        const auto r = send(q, h);
        ASSERT_TRUE(r) << q.second;
        EXPECT_EQ(r->status, 401) << q.first << " " << q.second;
        EXPECT_EQ(r->get_header_value("Content-Type"), "application/json");
        EXPECT_EQ(json_field(r->body, "error").rfind("this viewer needs its token", 0), 0u) << r->body;
        EXPECT_FALSE(r->has_header("Set-Cookie"));
      }
    for (const std::string& query : {"/?token=" + wrong, "/?token=" + token.substr(1), "/api/status?token=" + token}) {
      const auto r = c.Get(query.c_str());
      ASSERT_TRUE(r);
      EXPECT_EQ(r->status, 401) << query;  // in the query only on the page, and only the right one
    }

    const auto page = c.Get(("/?token=" + token).c_str());
    ASSERT_TRUE(page);
    EXPECT_EQ(page->status, 200);
    EXPECT_NE(page->body.find("<title>ovaldem view</title>"), std::string::npos);
    const std::string set = page->get_header_value("Set-Cookie");
    EXPECT_EQ(set.rfind(cookie + "=" + token + ";", 0), 0u) << set;
    EXPECT_NE(set.find("; HttpOnly"), std::string::npos) << set;
    EXPECT_NE(set.find("; SameSite=Strict"), std::string::npos) << set;
    EXPECT_NE(set.find("; Path=/"), std::string::npos) << set;

    // The cookie alone (as the browser sends it, among others), or the header.
    for (const httplib::Headers& h : {httplib::Headers{{"Cookie", "theme=dark; " + cookie + "=" + token}},
                                      httplib::Headers{{"Authorization", "token " + token}}})
      for (const auto& q : requests) {
        const auto r = send(q, h);
        ASSERT_TRUE(r) << q.second;
        EXPECT_NE(r->status, 401) << q.first << " " << q.second << ": " << r->body;
        if (q.second == "/api/status" || q.second.rfind("/api/frame", 0) == 0) {
          EXPECT_EQ(r->status, 200) << q.second;
        }
      }
    const auto other_host = c.Get("/api/info", {{"Authorization", "token " + token}, {"Host", "evil.example"}});
    ASSERT_TRUE(other_host);
    EXPECT_EQ(other_host->status, 403);  // the loopback checks still apply
  };
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  session();
  const std::string printed = testing::internal::GetCapturedStdout() + testing::internal::GetCapturedStderr();
  if (HasFailure()) std::fputs(printed.c_str(), stdout);  // gtest's own messages were captured too
  EXPECT_EQ(printed.find(token), std::string::npos) << "the server printed its token";
  EXPECT_EQ(printed.find(token.substr(0, 16)), std::string::npos) << "the server printed part of its token";

  ViewServer open(*states_, nullptr, scratch("movies").string());
  EXPECT_THROW(open.bind("0.0.0.0", 0), std::invalid_argument);  // never beyond loopback without a token
  EXPECT_THROW(ViewServer(*states_, nullptr, scratch("movies").string(), "short"), std::invalid_argument);
  EXPECT_TRUE(is_valid_token("a-given.token_of~20"));
  EXPECT_FALSE(is_valid_token("sixteen chars ok"));  // spaces cannot go into a cookie
}

}  // namespace
}  // namespace ovaldem::view
