// SPDX-License-Identifier: MIT
// A case file through specimen preparation and constant-volume shear to a
// time series, a summary and state snapshots (run/run_case.hpp). The shear
// loop steps the solver and calls its outputs (run/shear_output.hpp).

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <thread>

#include "run/interrupt.hpp"
#include "run/progress.hpp"
#include "run/run_case.hpp"
#include "run/run_directory.hpp"
#include "run/series_csv.hpp"
#include "run/shear_output.hpp"
#include "run/summary.hpp"
#include "solver/output_file.hpp"
#include "solver/state_io.hpp"
#include "solver/thread_pool.hpp"

namespace ovaldem::run {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Before any work: an output that cannot be written is refused at once, not
// after the preparation.
void require_writable_outputs(const MovieRequest& movie) {
  if (!movie.movie.empty()) solver::require_writable_directory(fs::path(movie.movie).parent_path().string(), "movie");
  if (!movie.frames_dir.empty()) solver::require_writable_directory(movie.frames_dir, "frames");
  if (!movie.export_dir.empty()) solver::require_writable_directory(movie.export_dir, "export");
}

}  // namespace

CpuBudget usable_cpus() {
  const int mask = solver::affinity_cpus();
  CpuBudget b{mask, "the " + std::to_string(mask) + " CPU" + (mask == 1 ? "" : "s") + " this process may run on"};
  for (const char* name : {"SLURM_CPUS_PER_TASK", "OMP_NUM_THREADS"}) {
    const char* value = std::getenv(name);
    char* end = nullptr;
    const long n = value ? std::strtol(value, &end, 10) : 0;
    if (value && end != value && *end == '\0' && n >= 1 && n < b.cpus)
      b = {static_cast<int>(n), std::string(name) + "=" + value};
  }
  return b;
}

ThreadChoice solver_threads(int requested, bool movie, long elements, bool ovals) {
  if (requested > 0) return {requested, "the case's threads key or --threads"};
  if (!ovals && elements < 4000) return {1, "one below 4000 disks, whose steps are too short to share"};
  const CpuBudget b = usable_cpus();
  if (!movie || b.cpus == 1) return {b.cpus, b.source};
  return {b.cpus - 1, b.source + ", less one for the movie's renderer"};
}

ThreadChoice case_threads(const Case& c, bool movie) {
  const solver::AssemblySpec& a = c.preparation.assembly;
  return solver_threads(c.threads, movie, a.count, a.flatness < 1.0);
}

namespace {

void print_specimen(const solver::Specimen& s, double seconds, bool quiet) {
  if (quiet) return;
  std::printf("  specimen: height %.2f mm, packing fraction %.4f, void ratio %.4f (%.1f s)\n", s.height * 1e3,
              s.packing_fraction, s.void_ratio, seconds);
  std::printf("  preparation steps:");
  for (const solver::PreparationStage& stage : s.stages)
    std::printf(" %s %ld (%.3g s, %.1f s wall)%s", stage.name.c_str(), stage.steps, stage.time, stage.wall,
                &stage == &s.stages.back() ? "\n" : ";");
  if (!s.density_search) return;
  const solver::DensitySearch& d = *s.density_search;
  std::printf(
      "  density: e_min %.4f, e_max %.4f, target %.4f, reached %.4f (relative density %.3f) in %zu "
      "preparations:",
      d.e_min, d.e_max, d.e_target, s.void_ratio, (d.e_max - s.void_ratio) / (d.e_max - d.e_min), d.trials.size());
  for (const solver::DensitySearch::Trial& t : d.trials)
    std::printf(" %.2f deg -> %.4f;", t.friction_deg, t.void_ratio);
  std::printf("\n");
}

// Where a resumed shear picks up its outputs: the series up to its state,
// and the wall time of the segments before.
struct ShearResume {
  SeriesPrefix series;
  WallTime wall;
};

// The solver's threads for the shear, with a note when they and a movie's
// renderer want more cores than there are.
ThreadChoice set_shear_threads(const Case& c, solver::World& world, const MovieRequest& movie, bool quiet) {
  const ThreadChoice choice = case_threads(c, movie.wanted());
  const int threads = choice.threads;
  world.set_threads(threads);
  if (quiet) return choice;
  std::printf("  solver threads: %d (%s)\n", threads, choice.source.c_str());
  const int cores = usable_cpus().cpus;
  if (movie.wanted() && threads + 1 > cores)
    note(
        "%d solver threads and the movie's renderer share %d CPUs; with a movie, "
        "%d solver thread%s (the default) run faster",
        threads, cores, std::max(1, cores - 1), cores - 1 > 1 ? "s" : "");
  return choice;
}

// A numerical blow-up's message with where the shear had got to after the
// guard's name ("contact geometry no longer valid: ...", "energy from
// nowhere: ...").
solver::NumericalBlowup where_it_blew_up(const solver::NumericalBlowup& e, const Case& c, const solver::ShearTest& test,
                                         const std::vector<solver::ShearSample>& samples) {
  char where[160];
  const double sv = samples.empty() ? 0.0 : samples.back().sigma_v_top;
  std::snprintf(where, sizeof where, "at gamma %.4f, sigma_v %.4g kPa (%.0f x sigma_v0): ", test.gamma(), sv / 1e3,
                sv / c.preparation.sigma_v0);
  std::string what = e.what();
  const std::size_t colon = what.find(": ");
  return solver::NumericalBlowup(colon == std::string::npos ? where + what : what.insert(colon + 2, where));
}

// Steps the shear to its end, calling the outputs around every step. A stop
// signal writes a checkpoint and throws Interrupted.
void shear_loop(const ShearRun& run, const std::vector<ShearOutput*>& outputs, const SeriesOutput& series,
                ResumableSaver& saver) {
  solver::ShearTest& test = run.test;
  const long sample_every = run.c.output.sample_every;
  const long total = test.total_steps();
  ProgressBar bar(!run.watcher.quiet, run.watcher.progress);
  long k = run.k_start;
  try {
    while (!test.done()) {
      if (const int signal = stop_signal()) {
        bar.done();
        saver.save(run.dir / "checkpoint.state");
        char what[160];
        std::snprintf(what, sizeof what, "at shear step %ld of %ld (gamma %.4f); checkpoint written", k, total,
                      test.gamma());
        throw Interrupted(signal_name(signal) + " " + what + " to " + (run.dir / "checkpoint.state").string());
      }
      const bool measure = k % sample_every == 0;
      for (ShearOutput* o : outputs) o->before_step(k);
      test.step(measure);
      ++k;
      for (ShearOutput* o : outputs) o->after_step(k, measure);
      if (measure && k % (sample_every * 20) == 1) bar.update("shear", test.progress());
    }
  } catch (const solver::NumericalBlowup& e) {
    throw where_it_blew_up(e, run.c, test, series.samples());
  }
  bar.done();
}

void print_shear_done(const ShearRun& run, long k, double seconds) {
  if (run.watcher.quiet) return;
  std::printf("  sheared in %.1f s (%.1f million particle-steps/s)\n", seconds,
              static_cast<double>(k - run.k_start) * run.world.particles().size() / seconds / 1e6);
}

void print_written(const ShearRun& run) {
  if (run.watcher.quiet) return;
  std::printf("  wrote %s/{series.csv,summary.json,final.state}\n", run.dir.string().c_str());
  if (!run.movie.movie.empty()) std::printf("  wrote %s\n", run.movie.movie.c_str());
  if (!run.movie.frames_dir.empty()) std::printf("  wrote %s/frame_*.png\n", run.movie.frames_dir.c_str());
}

// Shears `world` (a prepared specimen, or a saved one mid-shear) and writes
// series.csv, summary.json, final.state and the outputs asked for into `dir`.
CaseResult shear_and_report(const Case& c, solver::World& world, std::optional<solver::ShearState> resume,
                            const fs::path& dir, CaseResult record, const MovieRequest& movie,
                            const RunWatcher& watcher = {}, ShearResume from = {}) {
  make_directory(dir);
  record.threads = set_shear_threads(c, world, movie, watcher.quiet);
  solver::ShearTest test = resume ? solver::ShearTest(world, std::move(*resume)) : solver::ShearTest(world, c.shear);
  const ShearRun run{c, world, test, dir, movie, watcher, test.steps_done()};
  SeriesOutput rows(run, std::move(from.series));  // first: it refuses a series with a gap
  WallTime wall = from.wall;
  if (run.k_start == 0) wall.prepare_s = record.prepare_seconds;
  record.prepare_seconds = wall.prepare_s;
  ++wall.segments;
  write_wall_time(dir, wall);
  ResumableSaver saver(run, rows, wall, wall.shear_s);
  const std::unique_ptr<ShearOutput> frames = frames_output(run), exports = exports_output(run),
                                     watching = watcher_output(run), states = states_output(run, saver),
                                     checkpoints = checkpoints_output(run, saver);
  // The outputs, in the order they are called: frames and exports see the
  // state before a step; the series, states and checkpoints the one after.
  std::vector<ShearOutput*> outputs;
  for (ShearOutput* o :
       {frames.get(), exports.get(), watching.get(), static_cast<ShearOutput*>(&rows), states.get(), checkpoints.get()})
    if (o) outputs.push_back(o);

  if (!watcher.quiet) {
    std::printf("  shear: %s, %ld steps%s\n", solver::loading_name(c.shear.loading), test.total_steps(),
                run.k_start > 0 ? (", resumed at step " + std::to_string(run.k_start)).c_str() : "");
    std::fflush(stdout);
  }
  shear_loop(run, outputs, rows, saver);
  for (ShearOutput* o : outputs) o->finish();
  const double segment_seconds = saver.seconds();
  record.shear_seconds = from.wall.shear_s + segment_seconds;
  record.shear_steps = test.steps_done();
  record.segments = wall.segments;
  rows.commit();
  solver::save_state((dir / "final.state").string(), world, &test);
  solver::ShearSummary summary = solver::summarize(rows.samples(), test.params(), c.preparation.sigma_v0);
  summary.n_liquefaction_sigma = test.state().liquefied_sigma_at;
  summary.n_liquefaction_strain = test.state().liquefied_strain_at;
  const std::optional<analysis::ActiveBand> active = run_active_band(dir, c);
  write_summary(dir, c, record, summary, rows.samples(), final_band(world, test, active), active);
  std::error_code ec;
  fs::remove(dir / "checkpoint.state", ec);  // the run is complete: final.state says where it ended
  print_shear_done(run, record.shear_steps, segment_seconds);
  print_summary(c, summary, watcher.quiet);
  print_written(run);
  record.summary = summary;
  return record;
}

}  // namespace

solver::Specimen prepare_case(const Case& c, double& seconds, const RunWatcher& watcher) {
  ProgressBar bar(!watcher.quiet, watcher.progress);
  const auto start = Clock::now();
  solver::Specimen s = solver::prepare_specimen(
      c.world, c.preparation,
      [&](const solver::World& w, const char* stage, double f) {
        if (const int signal = stop_signal())
          throw Interrupted(signal_name(signal) + " during " + stage +
                            ": the preparation is not kept (--resume starts it again)");
        bar.update(stage, f);
        if (watcher.prepare) watcher.prepare(w, stage, f);
      },
      case_threads(c, false).threads);
  bar.done();
  seconds = seconds_since(start);
  print_specimen(s, seconds, watcher.quiet);
  return s;
}

Case load_case_with(const std::string& path, int threads) {
  Case c = load_case(path);
  if (threads > 0) c.threads = threads;
  return c;
}

fs::path run_directory(const Case& c, const std::string& out) {
  return out.empty() ? fs::path("out") / c.name : fs::path(out);
}

CaseResult shear_saved(const Case& c, const std::string& from_state, const std::string& out, const MovieRequest& movie,
                       Existing existing) {
  require_writable_outputs(movie);
  solver::SavedState saved = solver::load_state(from_state);  // before the directory is claimed: it may lie there
  const fs::path dir = run_directory(c, out);
  const fs::path specimen = dir / "specimen.state";
  std::error_code ec;
  // Its own prepared specimen is no run to refuse or remove.
  const bool from_its_specimen = fs::equivalent(from_state, specimen, ec) && run_held(dir).rfind("a prepared", 0) == 0;
  claim_run_directory(dir, c.text, from_its_specimen ? Existing::kResume : existing);
  CaseResult record;
  record.height = saved.world.top().y - saved.world.bottom().y;
  record.packing_fraction = solver::specimen_packing_fraction(saved.world);
  record.void_ratio = (1.0 - record.packing_fraction) / record.packing_fraction;
  return shear_and_report(c, saved.world, std::move(saved.shear), dir, record, movie);
}

namespace {

// The record of a run whose specimen is saved in `dir`.
CaseResult record_of_specimen(const fs::path& dir) {
  const std::string path = (dir / "specimen.state").string();
  const solver::SavedState specimen = solver::load_state(path);
  CaseResult record;
  record.density = read_density_search(dir);
  record.stages = read_preparation_stages(dir);
  record.height = specimen.world.top().y - specimen.world.bottom().y;
  record.packing_fraction = solver::specimen_packing_fraction(specimen.world);
  record.void_ratio = (1.0 - record.packing_fraction) / record.packing_fraction;
  return record;
}

}  // namespace

CaseResult run_case_result(const Case& c, const std::string& out, const MovieRequest& movie, const RunWatcher& watcher,
                           Existing existing) {
  const fs::path dir = run_directory(c, out);
  require_writable_outputs(movie);
  const std::string held = claim_run_directory(dir, c.text, existing);
  const bool resume = existing == Existing::kResume;
  const ResumePoint at = resume ? resume_point(dir) : ResumePoint{};
  const bool quiet = watcher.quiet;
  if (!quiet) {
    std::printf("ovaldem run %s (%d elements, flatness %.2f, sigma_v0 %.4g Pa)\n", c.name.c_str(),
                c.preparation.assembly.count, c.preparation.assembly.flatness, c.preparation.sigma_v0);
    if (existing == Existing::kOverwrite && !held.empty())
      std::printf("  replacing %s in %s\n", held.c_str(), dir.string().c_str());
  }
  switch (at.stage) {
    case RunStage::kComplete:
      if (!quiet) std::printf("  already complete: %s/summary.json\n", dir.string().c_str());
      return {};
    case RunStage::kShearing: {
      solver::SavedState state = solver::load_state(at.state);
      if (!quiet) std::printf("  resuming from %s\n", at.state.c_str());
      // A killed run's series is its .part; a finished run whose summary was
      // removed (to be measured again by a newer ovaldem) has the whole
      // series, and its newest state is the last: it is summarised again.
      const fs::path series = fs::exists(dir / "series.csv.part") || !fs::exists(dir / "series.csv")
                                  ? dir / "series.csv.part"
                                  : dir / "series.csv";
      ShearResume from{read_series_prefix(series.string(), state.world.step_count(), state.world.resists_rolling()),
                       read_wall_time(dir)};
      return shear_and_report(c, state.world, std::move(state.shear), dir, record_of_specimen(dir), movie, watcher,
                              std::move(from));
    }
    case RunStage::kPrepared: {
      if (!quiet) std::printf("  resuming from %s\n", at.state.c_str());
      solver::SavedState specimen = solver::load_state(at.state);
      const WallTime wall = read_wall_time(dir);
      CaseResult record = record_of_specimen(dir);
      record.prepare_seconds = wall.prepare_s;  // 0 for a specimen shared from another point
      return shear_and_report(c, specimen.world, std::nullopt, dir, record, movie, watcher, {{}, wall});
    }
    case RunStage::kFresh:
      break;
  }
  double prepare_seconds = 0.0;
  const solver::Specimen s = prepare_case(c, prepare_seconds, watcher);
  return shear_case(c, s, prepare_seconds, dir.string(), movie, watcher);
}

CaseResult shear_case(const Case& c, const solver::Specimen& specimen, double prepare_seconds,
                      const std::string& out_dir, const MovieRequest& movie, const RunWatcher& watcher) {
  const fs::path dir = out_dir;
  make_directory(dir);
  save_specimen(dir, specimen);
  CaseResult record;
  record.density = specimen.density_search;
  record.stages = specimen.stages;
  record.prepare_seconds = prepare_seconds;
  record.packing_fraction = specimen.packing_fraction;
  record.void_ratio = specimen.void_ratio;
  record.height = specimen.height;
  solver::World world = specimen.world;
  return shear_and_report(c, world, std::nullopt, dir, record, movie, watcher);
}

}  // namespace ovaldem::run
