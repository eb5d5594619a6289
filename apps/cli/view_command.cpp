// SPDX-License-Identifier: MIT
// `ovaldem view`: watch a live run or scrub saved states in a browser.

#include <pthread.h>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include <unistd.h>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/common_options.hpp"
#include "apps/view/access.hpp"
#include "apps/view/study_view.hpp"
#include "apps/view/view_server.hpp"
#include "run/case_file.hpp"

namespace ovaldem::cli {

int run_view(const ViewCommandOptions& o) {
  namespace fs = std::filesystem;
  if (!o.token.empty() && !view::is_valid_token(o.token))
    throw std::runtime_error("--token: give 16 to 256 letters, digits, '-', '.', '_' or '~'");
  // Ctrl-C and SIGTERM go to one thread that stops the server; every other
  // thread (solver, renderer, llvmpipe's, the HTTP pool) is made after this
  // and keeps them blocked.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  std::unique_ptr<view::FrameSource> source;
  std::unique_ptr<view::StudyView> study;
  view::LiveRun* live = nullptr;
  std::string out = o.out;
  if (view::is_study(o.input)) {
    study = view::open_study(o.input, o.out);
  } else if (fs::is_directory(o.input)) {
    source = std::make_unique<view::StateDirectory>(o.input);
    if (out.empty()) out = "out/view";
  } else {
    run::Case c = run::load_case(o.input);
    if (o.threads > 0) c.threads = o.threads;
    if (c.threads == 0)  // a core for the renders
      c.threads =
          run::solver_threads(0, /*movie=*/true, c.preparation.assembly.count, c.preparation.assembly.flatness < 1.0)
              .threads;
    if (out.empty()) out = (fs::path("out") / c.name).string();
    // Refused here, not on the run's thread once the page is open.
    if (o.existing == run::Existing::kRefuse)
      if (const std::string held = run::run_held(out); !held.empty())
        throw std::runtime_error(out + " holds " + held + ": --out another folder, or --overwrite replaces it");
    // Paused until the server is listening, so a port in use stops nothing half-run.
    auto run = std::make_unique<view::LiveRun>(std::move(c), out, o.existing, /*start_paused=*/true);
    live = run.get();
    source = std::move(run);
  }
  // Beyond loopback, whoever reaches the port could drive the run: a token
  // is required there, a random one unless given. Only a generated one is
  // printed (in the address the user opens); a given one is never echoed.
  const bool loopback = view::is_loopback_host(o.host);
  const bool generated = o.token.empty() && !loopback;
  const std::string token = generated ? view::random_token() : o.token;
  std::unique_ptr<view::ViewServer> served =
      study ? std::make_unique<view::ViewServer>(*study, token)
            : std::make_unique<view::ViewServer>(*source, live, (fs::path(out) / "movies").string(), token);
  view::ViewServer& server = *served;
  const int port = server.bind(o.host, o.port);
  if (live && !o.paused) live->resume();
  char name[256] = "this-machine";
  gethostname(name, sizeof name - 1);
  // A wildcard address is no place to open: name the machine instead.
  const std::string host = o.host == "0.0.0.0" || o.host == "::"   ? name
                           : o.host.find(':') != std::string::npos ? "[" + o.host + "]"
                                                                   : o.host;
  const std::string title = study ? study->study().name : source->title();
  const std::string what =
      study  ? "study of " + std::to_string(study->study().points.size()) + " points in " + study->out().string()
      : live ? "live run"
             : "saved states";
  std::printf("ovaldem view: %s (%s) at http://%s:%d/%s  (Ctrl-C to stop)\n", title.c_str(), what.c_str(), host.c_str(),
              port, generated ? ("?token=" + token).c_str() : "");
  if (!loopback) {
    std::printf(
        "  note: listening beyond this machine (%s): whoever reaches port %d and has the %s can watch and "
        "drive the run (scripts: header 'Authorization: token T')\n",
        o.host.c_str(), port, generated ? "token in this address" : "token given with --token");
  } else {
    std::printf("  from another machine: ssh -N -L %d:localhost:%d %s, then open http://localhost:%d/%s\n", port, port,
                name, port, o.token.empty() ? "" : "?token= and the token given with --token");
  }
  std::fflush(stdout);
  std::thread stopper([&] {
    int sig = 0;
    sigwait(&stop_signals, &sig);
    server.stop();
  });
  server.serve();
  // Served to the end: wake the stopper if the server stopped by itself.
  pthread_kill(stopper.native_handle(), SIGTERM);
  stopper.join();
  std::printf("ovaldem view: stopped\n");
  return 0;
}

Command view_command() {
  return {
      "view", "Browser viewer: watch a case run live, scrub saved states, or follow a study; renders on this machine",
      [](CLI::App& cmd) {
        auto o = std::make_shared<ViewCommandOptions>();
        cmd.add_option("input", o->input,
                       "case file (TOML: run it live), directory of states (e.g. out/CASE/states), or a study: "
                       "its folder (out/STUDY) or its file (STUDY.toml)")
            ->required()
            ->check(CLI::ExistingPath);
        cmd.add_option("--port", o->port, "TCP port (0: any free one)")
            ->check(CLI::Range(0, 65535))
            ->capture_default_str();
        cmd.add_option("--host", o->host, "address to listen on (loopback by default; beyond it a token is required)")
            ->capture_default_str();
        cmd.add_option("--token", o->token,
                       "secret every request must show (cookie, 'Authorization: token T'); default beyond "
                       "loopback: a random one, printed in the address");
        cmd.add_option("-o,--out", o->out,
                       "outputs of a live run and movies (default out/<case> or out/view); a study file's folder "
                       "(default out/<study>)");
        cmd.add_flag("--paused", o->paused, "a live case waits for Run on the page");
        options::add_existing_run_options(cmd, o->existing, "");
        options::add_threads_option(cmd, o->threads);
        return [o] { return run_view(*o); };
      },
      /*catches_stop_signals=*/false};
}

}  // namespace ovaldem::cli
