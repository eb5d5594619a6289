// `ovaldem view`: watch a live run or scrub saved states in a browser.

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <pthread.h>
#include <thread>

#include <unistd.h>

#include "apps/case_file.hpp"
#include "apps/commands.hpp"
#include "apps/view/view_server.hpp"

namespace ovaldem::app {

int run_view(const ViewCommandOptions& o) {
  namespace fs = std::filesystem;
  // Ctrl-C and SIGTERM go to one thread that stops the server; every other
  // thread (solver, renderer, llvmpipe's, the HTTP pool) is made after this
  // and keeps them blocked.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  std::unique_ptr<FrameSource> source;
  LiveRun* live = nullptr;
  std::string out = o.out;
  if (fs::is_directory(o.input)) {
    source = std::make_unique<StateDirectory>(o.input);
    if (out.empty()) out = "out/view";
  } else {
    Case c = load_case(o.input);
    if (o.threads > 0) c.threads = o.threads;
    if (c.threads == 0)  // a core for the renders
      c.threads = solver_threads(0, /*movie=*/true, c.preparation.assembly.count,
                                 c.preparation.assembly.flatness < 1.0);
    if (out.empty()) out = (fs::path("out") / c.name).string();
    // Paused until the server is listening, so a port in use stops nothing half-run.
    auto run = std::make_unique<LiveRun>(std::move(c), out, /*start_paused=*/true);
    live = run.get();
    source = std::move(run);
  }
  ViewServer server(*source, live, (fs::path(out) / "movies").string());
  const int port = server.bind(o.host, o.port);
  if (live && !o.paused) live->resume();
  std::printf("ovaldem view: %s (%s) at http://%s:%d/  (Ctrl-C to stop)\n", source->title().c_str(),
              live ? "live run" : "saved states", o.host.find(':') != std::string::npos ? ("[" + o.host + "]").c_str() : o.host.c_str(), port);
  if (o.host != "127.0.0.1" && o.host != "localhost" && o.host != "::1") {
    std::printf("  note: listening beyond this machine: whoever reaches %s can watch and drive the run\n",
                o.host.c_str());
  } else {
    char name[256] = "this-machine";
    gethostname(name, sizeof name - 1);
    std::printf("  from another machine: ssh -N -L %d:localhost:%d %s, then open http://localhost:%d/\n", port,
                port, name, port);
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

}  // namespace ovaldem::app
