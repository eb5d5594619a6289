// SPDX-License-Identifier: MIT
// The viewer over runs (apps/view): saved states, a movie of them, a
// directory being written, a live run paused, resumed and finished, and one
// that fails.

#include "view_fixture.hpp"

namespace ovaldem::view {
namespace {

TEST_F(View, SavedStatesHaveNoRunToControl) {
  Served s(*states_, nullptr);
  for (const char* path : {"/api/run", "/api/pause"}) {
    const auto r = s.client().Post(path);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 409);
    EXPECT_NE(r->body.find("no run to start or pause"), std::string::npos);
  }
}

TEST_F(View, MovieIsMadeFromEveryFrameAndOffered) {
  Served s(*states_, nullptr);
  httplib::Client c = s.client();
  const auto none = c.Get("/api/movie/file");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 404);
  for (const char* bad : {"/api/movie?width=100", "/api/movie?width=400&fps=0", "/api/movie?index=1&width=400"}) {
    const auto r = c.Post(bad);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->status, 400) << bad;
  }
  const auto started = c.Post("/api/movie?width=400&color=u&panel=1&fps=10");
  ASSERT_TRUE(started);
  ASSERT_EQ(started->status, 202) << started->body;
  std::string status;
  for (const auto t0 = Clock::now(); Clock::now() - t0 < std::chrono::seconds(60);) {
    status = c.Get("/api/movie")->body;
    if (json_field(status, "state") != "running") break;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ASSERT_EQ(json_field(status, "state"), "done") << status;
  EXPECT_EQ(json_field(status, "done"), std::to_string(states_->count()));
  const auto file = c.Get("/api/movie/file");
  ASSERT_TRUE(file);
  ASSERT_EQ(file->status, 200);
  EXPECT_EQ(file->get_header_value("Content-Type"), "video/mp4");
  const fs::path copy = scratch("movie") / "got.mp4";
  std::ofstream(copy, std::ios::binary) << file->body;
  const render::VideoInfo v = render::probe_video(copy.string());
  EXPECT_EQ(v.codec, "h264");
  EXPECT_EQ(v.frames, static_cast<long>(states_->count()));
  EXPECT_GT(v.width, 400);  // the panel beside the 400 px figure
}

TEST_F(View, ABusyPortAndBadStateDirectoriesAreNamed) {
  Served first(*states_, nullptr);
  const int port = first.port();
  ViewServer second(*states_, nullptr, scratch("movies").string());
  try {
    second.bind("127.0.0.1", port);
    ADD_FAILURE() << "a second server bound a busy port";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot listen on 127.0.0.1:" + std::to_string(port)), std::string::npos)
        << e.what();
  }
  const fs::path empty = scratch("empty");
  try {
    StateDirectory none(empty.string());
    ADD_FAILURE() << "an empty directory was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no state files"), std::string::npos) << e.what();
  }
  std::ofstream(empty / "state_00000.bin") << "not a state";
  try {
    StateDirectory corrupt(empty.string());
    ADD_FAILURE() << "a corrupt state was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("state_00000.bin"), std::string::npos) << e.what();
  }
}

TEST_F(View, ADirectoryBeingWrittenIsFollowed) {
  const fs::path dir = scratch("growing");
  const std::vector<std::string> files = solver::state_files(OVALDEM_TINY_STATES);
  ASSERT_GE(files.size(), 3u);
  fs::copy_file(files[0], dir / fs::path(files[0]).filename(), fs::copy_options::overwrite_existing);
  StateDirectory growing(dir.string());
  Served s(growing, nullptr);
  httplib::Client c = s.client();
  EXPECT_EQ(json_field(c.Get("/api/status")->body, "frames"), "1");
  // As a run writes them: a temporary name, then the final one.
  const fs::path temp = dir / (fs::path(files[1]).filename().string() + ".part");
  fs::copy_file(files[1], temp);
  std::ofstream(dir / "notes.txt") << "not a state";
  fs::rename(temp, dir / fs::path(files[1]).filename());
  std::string status = wait_for_status(
      c, [](const std::string& st) { return json_field(st, "frames") == "2"; }, 10);
  EXPECT_EQ(json_field(status, "frames"), "2");
  const auto r = c.Get("/api/frame?index=1&width=400&height=400");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(json_field(r->get_header_value("X-Frame-Info"), "title"), fs::path(files[1]).stem().string());
}

// The tiny case, sheared further so that pausing has time to show.
run::Case long_tiny_case() {
  run::Case c = run::load_case(OVALDEM_TINY_CASE);
  c.shear.final_strain = 0.1;
  c.output.state_every_strain = 0.0;
  return c;
}

TEST(ViewLive, RunPausesResumesAndFinishes) {
  LiveRun run(long_tiny_case(), scratch("live").string(), run::Existing::kOverwrite, /*start_paused=*/true);
  Served s(run, &run);
  httplib::Client c = s.client();
  EXPECT_EQ(json_field(c.Get("/api/info")->body, "live"), "true");
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  std::string status = c.Get("/api/status")->body;
  EXPECT_EQ(json_field(status, "state"), "paused");
  EXPECT_EQ(json_field(status, "frames"), "0");  // nothing ran while paused
  const auto early = c.Get("/api/frame?index=0&width=400&height=400");
  ASSERT_TRUE(early);
  EXPECT_EQ(early->status, 400);
  EXPECT_NE(early->body.find("no frames yet"), std::string::npos);

  ASSERT_EQ(c.Post("/api/run")->status, 200);
  // A movie of the preparation so far: falling grains and a descending
  // plate, in frames of one size.
  status = wait_for_status(
      c, [](const std::string& st) { return std::stoi(json_field(st, "frames")) >= 3; }, 120);
  ASSERT_EQ(json_field(c.Post("/api/pause")->body, "state"), "paused");
  ASSERT_NE(json_field(c.Get("/api/status")->body, "stage"), "shear") << "the preparation was over too soon";
  const std::string prep_frames = json_field(c.Get("/api/status")->body, "frames");
  ASSERT_EQ(c.Post("/api/movie?width=300&color=speed")->status, 202);
  status = wait_for_status(
      c, [](const std::string& st) { return nlohmann::json::parse(st)["movie"]["state"] != "running"; }, 60);
  const auto movie = c.Get("/api/movie/file");
  ASSERT_TRUE(movie);
  ASSERT_EQ(movie->status, 200) << status;
  const fs::path copy = scratch("live-movie") / "prep.mp4";
  std::ofstream(copy, std::ios::binary) << movie->body;
  EXPECT_EQ(render::probe_video(copy.string()).frames, std::stol(prep_frames));
  ASSERT_EQ(c.Post("/api/run")->status, 200);
  status = wait_for_status(
      c, [](const std::string& st) { return json_field(st, "stage") == "shear"; }, 120);
  ASSERT_EQ(json_field(status, "stage"), "shear") << status;
  const auto paused = c.Post("/api/pause");
  ASSERT_EQ(paused->status, 200);
  EXPECT_EQ(json_field(paused->body, "state"), "paused");
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::string frames = json_field(c.Get("/api/status")->body, "frames");
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_EQ(json_field(c.Get("/api/status")->body, "frames"), frames) << "frames came while paused";
  const int n = std::stoi(frames);
  const auto latest = c.Get("/api/frame?index=" + std::to_string(n - 1) + "&width=400&height=400&panel=1&band=1");
  ASSERT_TRUE(latest);
  ASSERT_EQ(latest->status, 200) << latest->body;
  EXPECT_EQ(json_field(latest->get_header_value("X-Frame-Info"), "sheared"), "true");
  const auto first = c.Get("/api/frame?index=0&width=400&height=400");
  EXPECT_EQ(json_field(first->get_header_value("X-Frame-Info"), "sheared"), "false");  // the free fall
  EXPECT_EQ(json_field(first->get_header_value("X-Frame-Info"), "band"), "null");      // no shear zone

  ASSERT_EQ(c.Post("/api/run")->status, 200);
  status = wait_for_status(
      c, [](const std::string& st) { return json_field(st, "state") == "done"; }, 120);
  ASSERT_EQ(json_field(status, "state"), "done") << status;
  EXPECT_GT(std::stoi(json_field(status, "frames")), n);
  EXPECT_TRUE(fs::exists(scratch("live") / "summary.json"));  // the run's own outputs
}

TEST(ViewLive, AFailedRunSaysWhy) {
  run::Case c = long_tiny_case();
  c.preparation.max_time = 0.05;  // the free fall cannot settle in this
  LiveRun run(c, scratch("failing").string(), run::Existing::kOverwrite, false);
  Served s(run, &run);
  httplib::Client client = s.client();
  const std::string status = wait_for_status(
      client, [](const std::string& st) { return json_field(st, "state") == "failed"; }, 60);
  EXPECT_EQ(json_field(status, "state"), "failed");
  EXPECT_NE(json_field(status, "message").find("did not settle"), std::string::npos) << status;
}

}  // namespace
}  // namespace ovaldem::view
