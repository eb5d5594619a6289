// SPDX-License-Identifier: MIT
// The viewer of a study over HTTP: /api/study says what the study's folder
// says (as `ovaldem sweep --status` reads it), the figure is the table's, a
// point's frames are served under /point/NAME/ as a run's are, actions that
// do not apply are refused, and with a token every study route needs it.
// The folder is made here: one point done (the tiny case's run copied in),
// one failed, one running (this process, mid-shear), one pending.

#include "view_fixture.hpp"

#include "apps/view/access.hpp"
#include "apps/view/study_view.hpp"
#include "run/point_status.hpp"
#include "run/series_csv.hpp"
#include "run/shared_specimen.hpp"
#include "run/sweep_table.hpp"

namespace ovaldem::view {
namespace {

const fs::path kTinyRun = fs::path(OVALDEM_TINY_STATES).parent_path();

class ViewStudy : public View {
 protected:
  static void SetUpTestSuite() {
    View::SetUpTestSuite();
    study_ = new run::Study(run::load_study(OVALDEM_TINY_STUDY));
    out_ = scratch("study");
    run::place_points(*study_, out_);
    const fs::path done = out_ / study_->points[0].name;
    for (const char* f : {"summary.json", "final.state"}) fs::copy_file(kTinyRun / f, done / f);
    fs::copy(kTinyRun / "states", done / "states");
    std::ofstream(out_ / study_->points[1].name / "error.txt") << "cannot create output directory x: Not a directory\n";
    // Running here, ten rows into its shear.
    const fs::path running = out_ / study_->points[2].name;
    char host[256] = "";
    gethostname(host, sizeof host - 1);
    std::ofstream(running / "running") << host << " " << getpid() << "\n";
    std::ifstream series(kTinyRun / "series.csv");
    std::ofstream part(running / "series.csv.part");
    std::string line;
    for (int k = 0; k <= 10 && std::getline(series, line); ++k) part << line << "\n";
    part << "0.1,12";  // a row being written: not yet whole
    view_ = new StudyView(*study_, out_);
  }
  static void TearDownTestSuite() {
    delete view_;
    delete study_;
    View::TearDownTestSuite();
  }
  static std::string name(int k) { return study_->points[static_cast<std::size_t>(k)].name; }
  static inline run::Study* study_ = nullptr;
  static inline fs::path out_;
  static inline StudyView* view_ = nullptr;
};

TEST_F(ViewStudy, ApiStudyIsWhatTheFolderSays) {
  Served s(*view_);
  auto c = s.client();
  const auto r = c.Get("/api/study");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200);
  const nlohmann::json j = nlohmann::json::parse(r->body);
  EXPECT_EQ(j["study"], "tiny");
  EXPECT_EQ(j["counts"], (nlohmann::json{{"done", 1}, {"failed", 1}, {"pending", 1}, {"running", 1}}));
  ASSERT_EQ(j["points"].size(), 4u);
  const auto& done = j["points"][0];
  const auto& failed = j["points"][1];
  const auto& running = j["points"][2];
  const auto& pending = j["points"][3];
  EXPECT_EQ(done["state"], "done");
  EXPECT_EQ(failed["state"], "failed");
  EXPECT_EQ(running["state"], "running");
  EXPECT_EQ(pending["state"], "pending");
  EXPECT_EQ(failed["error"], "cannot create output directory x: Not a directory");
  EXPECT_NE(running["where"].get<std::string>().find(std::to_string(getpid())), std::string::npos);
  // The strain reached: the tenth row's (the row being written does not count).
  const run::SeriesTable rows = run::read_series_csv((kTinyRun / "series.csv").string());
  EXPECT_EQ(running["gamma"].get<double>(), rows.column("gamma").at(9));
  EXPECT_TRUE(done["gamma"].is_null());
  // The values are sweep.csv's: the summary's, to the digits sweep.csv keeps.
  const nlohmann::json summary = nlohmann::json::parse(std::ifstream(kTinyRun / "summary.json"));
  EXPECT_NEAR(done["values"]["peak_friction_deg"].get<double>(), summary["peak_friction_deg"].get<double>(),
              1e-9 * std::abs(summary["peak_friction_deg"].get<double>()));
  EXPECT_TRUE(failed["values"].empty());
  EXPECT_TRUE(done["frames"]);
  EXPECT_FALSE(pending["frames"]);
  EXPECT_EQ(done["parameters"]["elements.flatness"], "1");
  const auto columns = j["columns"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(columns.begin(), columns.end(), "band_10_90_d"), columns.end());
  EXPECT_EQ(c.Get("/api/study?x=1")->status, 400);  // takes no parameters
}

TEST_F(ViewStudy, TheFigureIsTheTablesAndKnowsItsDots) {
  Served s(*view_);
  auto c = s.client();
  const auto r = c.Get("/api/study/plot?x=seed&y=peak_friction_deg&width=700&height=500");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const render::PngFile png = decode(r->body, "study-plot.png");
  EXPECT_EQ(png.image.width, 700);
  EXPECT_EQ(png.image.height, 500);
  const nlohmann::json dots = nlohmann::json::parse(r->get_header_value("X-Plot-Dots"));
  ASSERT_EQ(dots.size(), 1u);  // the one point done
  EXPECT_EQ(dots[0][0], name(0));
  EXPECT_GT(dots[0][1].get<int>(), 0);
  EXPECT_LT(dots[0][1].get<int>(), 700);
  // The same figure as `ovaldem plot` draws from the table.
  const run::SweepPlot direct =
      run::draw_sweep_plot(run::parse_csv_text(run::sweep_csv_text(*study_, out_), "sweep.csv"), "sweep.csv",
                           {"seed", {"peak_friction_deg"}, "", "ci95", false, false, "", "", 700, 500, "", "", ""});
  EXPECT_EQ(png.image.rgb, direct.plot.image.rgb);

  const auto unknown = c.Get("/api/study/plot?x=seed&y=no_such_column");
  EXPECT_EQ(unknown->status, 400);
  EXPECT_NE(unknown->body.find("no_such_column"), std::string::npos) << unknown->body;
  EXPECT_EQ(c.Get("/api/study/plot?y=peak_friction_deg")->status, 400);
  EXPECT_EQ(c.Get("/api/study/plot?x=seed&y=peak_friction_deg&swap=2")->status, 400);
  EXPECT_EQ(c.Get("/api/study/plot?x=seed&y=peak_friction_deg&colour=red")->status, 400);
}

TEST_F(ViewStudy, APointIsServedAsARunIs) {
  Served study(*view_);
  Served run(*states_, nullptr);
  auto c = study.client();
  auto r = run.client();
  const std::string point = "/point/" + name(0);
  const auto info = c.Get(point + "/api/info");
  ASSERT_EQ(info->status, 200) << info->body;
  EXPECT_EQ(json_field(info->body, "frames"), std::to_string(states_->count()));
  EXPECT_EQ(c.Get(point + "/")->status, 200);
  EXPECT_EQ(c.Get(point)->status, 302);  // to point + "/"
  const std::string figure = "/api/figure?index=2&width=640&color=rotation";
  const auto a = c.Get(point + figure), b = r.Get(figure);
  ASSERT_EQ(a->status, 200);
  EXPECT_EQ(decode(a->body, "point.png").image.rgb, decode(b->body, "run.png").image.rgb);
  // The frame nearest a strain: the one the run's frames say.
  const auto seek = c.Get(point + "/api/seek?gamma=0.031");
  ASSERT_EQ(seek->status, 200);
  const std::size_t index = std::stoul(json_field(seek->body, "index"));
  for (std::size_t k = 0; k < states_->count(); ++k) {
    if (states_->frame(k)->has_reference) {
      EXPECT_LE(std::abs(states_->frame(index)->gamma - 0.031), std::abs(states_->frame(k)->gamma - 0.031) + 1e-15);
    }
  }
  EXPECT_EQ(c.Get(point + "/api/seek?gamma=lots")->status, 400);

  const auto no_states = c.Get("/point/" + name(3) + "/api/info");
  EXPECT_EQ(no_states->status, 404);
  EXPECT_NE(no_states->body.find("no states yet"), std::string::npos);
  EXPECT_EQ(c.Get("/point/nope/api/info")->status, 404);
  EXPECT_EQ(c.Get("/api/frame?index=0")->status, 404);  // a study has no frames of its own
  EXPECT_EQ(c.Get(point + "/movies/x.mp4")->status, 404);
  EXPECT_EQ(r.Get("/api/study")->status, 404);  // a run's viewer has no study
  EXPECT_EQ(r.Get(point + "/api/info")->status, 404);
}

TEST_F(ViewStudy, ActionsThatDoNotApplyAreRefused) {
  Served s(*view_);
  auto c = s.client();
  const auto done = c.Post("/api/study/retry?point=" + name(0), "", "text/plain");
  EXPECT_EQ(done->status, 409);
  EXPECT_NE(done->body.find("not failed"), std::string::npos) << done->body;
  EXPECT_EQ(c.Post("/api/study/retry?point=" + name(2), "", "text/plain")->status, 409);  // running
  EXPECT_EQ(c.Post("/api/study/retry", "", "text/plain")->status, 400);
  EXPECT_EQ(c.Post("/api/study/retry?point=nope", "", "text/plain")->status, 404);
  EXPECT_EQ(c.Get("/api/study/retry?point=" + name(1))->status, 405);
  EXPECT_EQ(c.Get("/api/study/run")->status, 405);
}

TEST_F(ViewStudy, WithATokenEveryStudyRouteNeedsIt) {
  const std::string token = random_token();
  Served s(*view_, token);
  auto c = s.client();
  const std::string point = "/point/" + name(0);
  const std::vector<std::string> gets = {"/",
                                         "/page.css",
                                         "/api/study",
                                         "/api/study/plot?x=seed&y=peak_friction_deg",
                                         point + "/",
                                         point + "/api/info",
                                         point + "/api/status",
                                         point + "/api/frame?index=0&width=400&height=300",
                                         point + "/api/figure?index=0&width=400",
                                         point + "/api/seek?gamma=0",
                                         point + "/movies/x.mp4",
                                         point + "/api/movie"};
  for (const std::string& path : gets) EXPECT_EQ(c.Get(path)->status, 401) << path;
  for (const std::string& path :
       {"/api/study/retry?point=" + name(1), std::string("/api/study/run"), point + "/api/movie", point + "/api/run"})
    EXPECT_EQ(c.Post(path, "", "text/plain")->status, 401) << path;
  const httplib::Headers auth = {{"Authorization", "token " + token}};
  for (const std::string& path : gets) {
    if (path.find("movies") == std::string::npos) {
      EXPECT_EQ(c.Get(path, auth)->status, 200) << path;
    }
  }
  EXPECT_EQ(c.Get("/?token=" + token)->get_header_value("Set-Cookie").rfind("ovaldem_token_", 0), 0u);
  ViewServer open(*view_);
  EXPECT_THROW(open.bind("0.0.0.0", 0), std::invalid_argument);  // never beyond loopback without a token
}

}  // namespace
}  // namespace ovaldem::view
