// `ovaldem prepare`, `ovaldem shear` and `ovaldem run`: a case file through
// specimen preparation and constant-volume shear to a time series, a summary
// and state snapshots.

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "apps/case_file.hpp"
#include "apps/commands.hpp"
#include "apps/interrupt.hpp"
#include "apps/json.hpp"
#include "apps/progress.hpp"
#include "apps/run_directory.hpp"
#include "apps/series_csv.hpp"
#include "apps/export/export_sink.hpp"
#include "render/movie_sink.hpp"
#include "render/ticks.hpp"
#include "solver/active_band.hpp"
#include "solver/shear_zone.hpp"
#include "solver/snapshot_sink.hpp"
#include "solver/strain_window.hpp"
#include "solver/output_file.hpp"
#include "solver/state_io.hpp"

namespace ovaldem::app {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void make_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir))
    throw std::runtime_error("cannot create output directory " + dir.string() + ": " +
                             (ec ? ec.message() : std::string("a file of that name exists")));
}

// Before any work: an output that cannot be written is refused at once, not
// after the preparation.
void require_writable_outputs(const MovieRequest& movie) {
  if (!movie.movie.empty()) require_writable_directory(fs::path(movie.movie).parent_path().string(), "movie");
  if (!movie.frames_dir.empty()) require_writable_directory(movie.frames_dir, "frames");
  if (!movie.export_dir.empty()) require_writable_directory(movie.export_dir, "export");
}

std::ofstream open_output(const fs::path& path) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(write_error(path.string()));
  return out;
}

// Writes to a temporary name and renames when complete.
void commit(std::ofstream& out, const fs::path& temp, const fs::path& final_path) {
  out.close();
  if (!out) throw std::runtime_error(write_error(final_path.string()));
  fs::rename(temp, final_path);
}

using RunRecord = CaseResult;

}  // namespace

int machine_cores() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

int solver_threads(int requested, bool movie, long elements, bool ovals) {
  if (requested > 0) return requested;
  if (!ovals && elements < 4000) return 1;
  return std::max(1, machine_cores() - (movie ? 1 : 0));
}

namespace {

void print_specimen(const Specimen& s, double seconds, bool quiet) {
  if (quiet) return;
  std::printf("  specimen: height %.2f mm, packing fraction %.4f, void ratio %.4f (%.1f s)\n",
              s.height * 1e3, s.packing_fraction, s.void_ratio, seconds);
  if (!s.density_search) return;
  const DensitySearch& d = *s.density_search;
  std::printf("  density: e_min %.4f, e_max %.4f, target %.4f, reached %.4f (relative density %.3f) in %zu "
              "preparations:",
              d.e_min, d.e_max, d.e_target, s.void_ratio, (d.e_max - s.void_ratio) / (d.e_max - d.e_min),
              d.trials.size());
  for (const DensitySearch::Trial& t : d.trials) std::printf(" %.2f deg -> %.4f;", t.friction_deg, t.void_ratio);
  std::printf("\n");
}

// The shear zone at the end of the run, from the particles (as `ovaldem
// band final.state`: bins of one mean diameter), in mean diameters.
struct FinalBand {
  bool measured = false;
  double fwhm_d = 0.0, w10_90_d = 0.0, erf_d = 0.0, centre_mm = 0.0;
};

FinalBand final_band(const World& world, const ShearTest& test) {
  const Snapshot s = make_snapshot(world, &test.state(), "");
  const double d = mean_diameter(s);
  try {
    const BandWidth b = measure_band(displacement_profile(s, d));
    return {true, b.fwhm / d, b.w10_90 / d, b.erf / d, 1e3 * (b.centre - world.bottom().y)};
  } catch (const std::invalid_argument&) {  // no band (a flat profile): left out of the summary
    return {};
  }
}

// The active band over the last third of a monotonic shear (where the
// large-strain friction is taken too), from the run's states: the band of
// each window of output.window strain between two of them, tracked
// (solver/active_band.hpp). None without states or a band.
std::optional<ActiveBand> run_active_band(const fs::path& dir, const Case& c) {
  if (c.shear.loading != ShearParams::Loading::Monotonic || !(c.output.state_every_strain > 0.0) ||
      !fs::is_directory(dir / "states"))
    return std::nullopt;
  const ActiveBandRange range{c.output.window, c.shear.final_strain * 2.0 / 3.0, c.shear.final_strain};
  return active_band_of_states(state_files((dir / "states").string()), range);
}

// A number, or null where it is none (not finite, or < 0 for a count or a
// strain that was never reached).
std::string json_number(double v) {
  if (!std::isfinite(v) || v < 0.0) return "null";
  std::ostringstream text;
  text.precision(8);
  text << v;
  return text.str();
}

void write_summary(const fs::path& dir, const Case& c, const RunRecord& r, const ShearSummary& s,
                   const std::vector<ShearSample>& samples, const FinalBand& band,
                   const std::optional<ActiveBand>& active) {
  const fs::path temp = dir / "summary.json.part";
  std::ofstream out = open_output(temp);
  out.precision(8);
  const ShearParams& sp = c.shear;
  const bool monotonic = sp.loading == ShearParams::Loading::Monotonic;
  out << "{\n  \"case\": " << json_quote(c.name) << ",\n"
      << "  \"elements\": " << c.preparation.assembly.count << ",\n"
      << "  \"flatness\": " << c.preparation.assembly.flatness << ",\n"
      << "  \"sigma_v0_Pa\": " << c.preparation.sigma_v0 << ",\n"
      << "  \"packing_fraction\": " << r.packing_fraction << ",\n"
      << "  \"void_ratio\": " << r.void_ratio << ",\n"
      << "  \"height_m\": " << r.height << ",\n";
  if (r.density) {
    const DensitySearch& d = *r.density;
    out << "  \"e_min\": " << d.e_min << ",\n"
        << "  \"e_max\": " << d.e_max << ",\n"
        << "  \"relative_density\": " << (d.e_max - r.void_ratio) / (d.e_max - d.e_min) << ",\n"
        << "  \"e_target\": " << d.e_target << ",\n"
        << "  \"density_method\": \"e_min: frictionless deposition; e_max: deposition at "
        << c.preparation.density.loosest_friction_deg
        << " deg; then bisection on the deposition friction; each settled and compressed to sigma_v0\",\n"
        << "  \"density_trials\": [";
    for (std::size_t k = 0; k < d.trials.size(); ++k)
      out << (k ? ", " : "") << "{\"deposition_friction_deg\": " << d.trials[k].friction_deg
          << ", \"void_ratio\": " << d.trials[k].void_ratio << "}";
    out << "],\n";
  }
  out
      << "  \"loading\": \"" << loading_name(sp.loading) << "\",\n";
  if (sp.loading == ShearParams::Loading::CyclicStress)
    out << "  \"csr\": " << sp.csr << ",\n"
        << "  \"waveform\": \"" << (sp.waveform == ShearParams::Waveform::Sine ? "sine" : "triangle") << "\",\n"
        << "  \"frequency_Hz\": " << sp.frequency << ",\n"
        << "  \"max_cycles\": " << sp.cycles << ",\n"
        // Cycles (fractional, from the start of shear) to each criterion; null: not reached.
        << "  \"n_liquefaction_sigma\": " << json_number(s.n_liquefaction_sigma) << ",\n"
        << "  \"n_liquefaction_strain\": " << json_number(s.n_liquefaction_strain) << ",\n"
        << "  \"liquefaction_definition\": \"sigma_v <= " << sp.liquefaction_sigma_ratio
        << " sigma_v0; double-amplitude shear strain in a cycle >= " << sp.liquefaction_da_strain << "\",\n";
  else
    out << "  \"strain_rate_per_s\": " << sp.strain_rate << ",\n";
  out << "  \"final_gamma\": " << (samples.empty() ? 0.0 : samples.back().gamma) << ",\n"
      // Quasi-static check, where the specimen carries at least sigma_v0
      // (I diverges where a liquefied specimen carries nothing).
      << "  \"max_inertial_number\": " << [&] {
           double m = 0.0;
           for (const ShearSample& x : samples)
             if (x.sigma_v_top >= c.preparation.sigma_v0) m = std::max(m, x.inertial_number);
           return m;
         }() << ",\n"
      << "  \"max_inertial_number_definition\": \"over samples with sigma_v >= sigma_v0\",\n";
  if (monotonic) {
    out << "  \"peak_friction_deg\": " << s.peak_friction_deg << ",\n"
        << "  \"peak_friction_definition\": \"max atan(tau/sigma_v) where sigma_v >= sigma_v0\",\n"
        << "  \"large_strain_friction_deg\": " << s.large_strain_friction_deg << ",\n"
        << "  \"peak_friction_gamma\": " << s.peak_friction_gamma << ",\n"
        << "  \"peak_tau_Pa\": " << s.peak_tau << ",\n";
  } else {
    out << "  \"cycles\": [\n";
    for (std::size_t k = 0; k < s.cycles.size(); ++k)
      out << "    {\"cycle\": " << k + 1 << ", \"peak_tau_Pa\": " << s.cycles[k].peak_tau
          << ", \"min_tau_Pa\": " << s.cycles[k].min_tau << ", \"sigma_v_end_Pa\": "
          << s.cycles[k].sigma_v_end << "}" << (k + 1 < s.cycles.size() ? "," : "") << "\n";
    out << "  ],\n";
  }
  // The regime (Roux and Combe; GDR MiDi) and the energy balance (series.csv).
  out << "  \"peak_sigma_v_Pa\": " << s.peak_sigma_v << ",\n"
      << "  \"kappa_min\": " << json_number(s.kappa_min) << ",\n"
      << "  \"kappa_max\": " << json_number(s.kappa_max) << ",\n"
      << "  \"gamma_kappa_below_1000\": " << json_number(s.gamma_kappa_below_1000) << ",\n"
      << "  \"kappa_definition\": \"kn / (t sigma_v_top) over the shear's samples; rigid grains: kappa >= 1e4; "
         "kappa_max null where sigma_v reached 0\",\n"
      << "  \"max_mean_overlap_d\": " << s.max_mean_overlap_d << ",\n"
      << "  \"max_contact_depth_ratio\": " << s.max_contact_depth_ratio << ",\n"
      << "  \"contact_depth_ratio_definition\": \"the deepest contact's overlap over the depth at which its geometry "
         "fails; the run stops beyond guard.max_overlap_ratio\",\n"
      << "  \"energy_balance_error\": " << s.energy_balance_error << ",\n"
      << "  \"max_energy_balance_error\": " << s.max_energy_balance_error << ",\n"
      << "  \"energy_balance_definition\": \"(work in by plates and gravity - change of elastic and kinetic "
         "energy - dissipated) / work in, since the first sample; max: largest magnitude after the first tenth of the "
         "samples\",\n";
  if (band.measured)
    out << "  \"band_fwhm_d\": " << band.fwhm_d << ",\n"
        << "  \"band_10_90_d\": " << band.w10_90_d << ",\n"
        << "  \"band_erf_d\": " << band.erf_d << ",\n"
        << "  \"band_centre_mm\": " << band.centre_mm << ",\n"
        << "  \"band_definition\": \"final state, particles, bins of one mean diameter; centre above the bottom plate\",\n";
  if (active) {
    auto spread = [&](const char* key, const Spread& v) {
      out << "  \"active_band_" << key << "_d\": " << (v.n ? json_number(v.mean) : "null") << ",\n"
          << "  \"active_band_" << key << "_sd_d\": " << (v.n ? json_number(v.sd) : "null") << ",\n";
    };
    spread("fwhm", active->fwhm);
    spread("10_90", active->w10_90);
    spread("erf", active->erf);
    spread("rotation", active->rotation);
    spread("centre", active->centre);
    out << "  \"active_band_windows\": " << active->windows << ",\n"
        << "  \"active_band_definition\": \"the displacement (rotation) over each window of " << active->range.window
        << " strain between two states lying in gamma " << active->range.from_gamma << "-" << active->range.to_gamma
        << ", band tracked from window to window, particles, bins of one mean diameter; mean and sample standard "
           "deviation (_sd) over the windows; rotation: the standard deviation of a Gaussian of |d theta| over its "
           "background; centre above the bottom plate\",\n";
  }
  out << "  \"prepare_wall_s\": " << r.prepare_seconds << ",\n"
      << "  \"shear_wall_s\": " << r.shear_seconds << ",\n"
      << "  \"run_segments\": " << r.segments << ",\n"
      << "  \"shear_steps\": " << r.shear_steps << "\n}\n";
  commit(out, temp, dir / "summary.json");
}

void print_summary(const Case& c, const ShearSummary& s, bool quiet) {
  if (quiet) return;
  if (c.shear.loading == ShearParams::Loading::Monotonic) {
    std::printf("  peak mobilised friction angle %.2f deg at gamma %.4f (where sigma_v >= sigma_v0); "
                "mean over the last third %.2f deg; peak tau %.4g Pa\n",
                s.peak_friction_deg, s.peak_friction_gamma, s.large_strain_friction_deg, s.peak_tau);
    return;
  }
  std::printf("  cycle  peak tau [Pa]  min tau [Pa]  sigma_v at end [Pa]\n");
  for (std::size_t k = 0; k < s.cycles.size(); ++k)
    std::printf("  %5zu  %13.5g  %12.5g  %19.5g\n", k + 1, s.cycles[k].peak_tau, s.cycles[k].min_tau,
                s.cycles[k].sigma_v_end);
  if (c.shear.loading != ShearParams::Loading::CyclicStress) return;
  auto cycles = [](double n) { return n < 0.0 ? std::string("not reached") : std::to_string(n).substr(0, 6) + " cycles"; };
  std::printf("  liquefaction: sigma_v <= %g sigma_v0 after %s; double-amplitude strain %g after %s (csr %g)\n",
              c.shear.liquefaction_sigma_ratio, cycles(s.n_liquefaction_sigma).c_str(), c.shear.liquefaction_da_strain,
              cycles(s.n_liquefaction_strain).c_str(), c.shear.csr);
}

// The movie pipeline on its own thread, with a colour range fixed for the
// whole run (the largest |u_x| the strain history can reach).
std::unique_ptr<SnapshotSink> movie_sink(const Case& c, const MovieRequest& m, const ShearTest& test) {
  if (!m.wanted()) return nullptr;
  render::MovieOptions o;
  o.movie = m.movie;
  o.frames_dir = m.frames_dir;
  o.figure.width = m.width;
  o.figure.quantity = render::parse_quantity(m.color_by);
  const bool cyclic = c.shear.loading != ShearParams::Loading::Monotonic;
  o.figure.colormap = !m.colormap.empty() ? m.colormap : cyclic ? "coolwarm" : "viridis";
  const auto [gamma_lo, gamma_hi] = gamma_extent(c.shear);
  if (o.figure.quantity == render::Quantity::Ux)
    o.figure.range = {1e3 * test.state().height * gamma_lo, 1e3 * test.state().height * gamma_hi};
  o.video.fps = m.fps;
  o.video.crf = m.crf;
  // The frames are rendered beside the solver: one llvmpipe thread, not
  // one per core, is what keeps the movie from slowing it (measured: the
  // shear with a 1920-px movie took 1.16x its time without; 1.08x so).
  // (Read when the first GL context is made, on the movie's thread; a
  // user's own setting wins.)
  setenv("LP_NUM_THREADS", "1", /*overwrite=*/0);
  o.stress_panel = m.stress_panel;
  o.figure.forces = m.forces;
  // Panel axes for the whole strain history; tau's grows with the run.
  o.panel.gamma_percent = render::nice_axis(100.0 * gamma_lo, 100.0 * gamma_hi);
  // The band's centre lies between the plates: the specimen's height in
  // mean diameters, with room above for the legend, holds every curve.
  o.band_panel = m.band_panel;
  o.band_axes.gamma_percent = o.panel.gamma_percent;
  const double d_mean = 0.5 * (c.preparation.assembly.d_min + c.preparation.assembly.d_max);
  o.band_axes.diameters = render::nice_axis(0.0, 1.45 * test.state().height / d_mean);
  std::unique_ptr<SnapshotSink> sink = std::make_unique<render::MovieSink>(o);
  // An incremental field's frames, each over the window before it (its
  // band panel then shows the active band).
  if (render::info(o.figure.quantity).window)
    sink = std::make_unique<WindowedSink>(std::move(sink), m.window > 0.0 ? m.window : c.output.window);
  return std::make_unique<AsyncSink>(std::move(sink), 4);
}

// Frames of the shear before `step` for a resumed run's movie, from the
// snapshots in states/ (the killed run's frames are in its .part movie,
// which is not continued). Returns how many.
int replay_frames(SnapshotSink& sink, const fs::path& states, long step, const std::string& name) {
  std::vector<std::string> files;
  try {
    files = state_files(states.string());
  } catch (const std::runtime_error&) {  // none saved
    return 0;
  }
  int n = 0;
  for (const std::string& f : files) {
    const SavedState s = load_state(f);
    if (!s.shear || s.world.step_count() >= step) break;
    sink.consume(make_snapshot(s.world, &*s.shear, name));
    ++n;
  }
  return n;
}

// Where a resumed shear picks up its outputs: the series up to its state,
// and the wall time of the segments before.
struct ShearResume {
  SeriesPrefix series;
  WallTime wall;
};

// Shears `world` (a prepared specimen, or a saved one mid-shear) and writes
// series.csv, summary.json and the state snapshots into `dir`. Output
// cadences count steps of shear (ShearTest::steps_done), so a resumed shear
// writes what the uninterrupted one would have from its state on.
CaseResult shear_and_report(const Case& c, World& world, std::optional<ShearState> resume,
                            const fs::path& dir, RunRecord record, const MovieRequest& movie,
                            const RunWatcher& watcher = {}, ShearResume from = {}) {
  make_dir(dir);
  const AssemblySpec& a = c.preparation.assembly;
  const int threads = solver_threads(c.threads, movie.wanted(), a.count, a.flatness < 1.0);
  world.set_threads(threads);
  const int cores = machine_cores();
  const bool quiet = watcher.quiet;
  if (!quiet && movie.wanted() && threads + 1 > cores)
    std::printf("  note: %d solver threads and the movie's renderer share %d cores; with a movie, "
                "%d solver thread%s (the default) run faster\n",
                threads, cores, std::max(1, cores - 1), cores - 1 > 1 ? "s" : "");
  ShearTest test = resume ? ShearTest(world, std::move(*resume)) : ShearTest(world, c.shear);
  const long sample_every = c.output.sample_every;
  const long k_start = test.steps_done();
  std::vector<ShearSample> samples = std::move(from.series.samples);
  if (k_start > 0) {
    const long rows = (k_start + sample_every - 1) / sample_every;
    if (static_cast<long>(samples.size()) != rows)
      throw std::runtime_error(dir.string() + "/series.csv.part holds " + std::to_string(samples.size()) +
                               " rows before the state at shear step " + std::to_string(k_start) + ", which needs " +
                               std::to_string(rows) + ": cannot resume without a gap");
  }
  WallTime wall = from.wall;
  if (k_start == 0) wall.prepare_s = record.prepare_seconds;
  record.prepare_seconds = wall.prepare_s;
  ++wall.segments;
  write_wall_time(dir, wall);
  const double shear_before = wall.shear_s;

  std::unique_ptr<SnapshotSink> frames = movie_sink(c, movie, test);
  if (frames && k_start > 0) {
    const int n = replay_frames(*frames, dir / "states", world.step_count(), c.name);
    if (!quiet)
      std::printf("  movie: %d frames before the resume point re-made from %s/states, then every %s\n", n,
                  dir.string().c_str(), movie.every_strain > 0.0 ? "--every-strain" : "--every steps");
  }
  std::unique_ptr<SnapshotSink> exports;
  long export_steps = 0;
  if (!movie.export_dir.empty()) {
    exports = std::make_unique<AsyncSink>(
        std::make_unique<exports::ExportSink>(movie.export_dir, exports::export_format(movie.export_format),
                                              k_start > 0 ? world.step_count() : -1),
        4);
    export_steps = std::max(1L, std::lround(movie.export_every_strain / (c.shear.strain_rate * c.world.dt)));
  }
  const long frame_steps = movie.every_strain > 0.0
                               ? std::max(1L, std::lround(movie.every_strain / (c.shear.strain_rate * c.world.dt)))
                               : std::max(1L, movie.every_steps);
  const fs::path csv_temp = dir / "series.csv.part";
  std::ofstream csv(csv_temp, std::ios::binary | std::ios::trunc);
  if (!csv) throw std::runtime_error(write_error(csv_temp.string()));
  csv << (k_start > 0 ? from.series.text : series_header());
  const fs::path states = dir / "states";
  const double state_every = c.output.state_every_strain;
  if (state_every > 0.0) make_dir(states);
  double next_state = 0.0;
  int state_index = 0;
  // The snapshots the uninterrupted run had written by this state.
  if (k_start > 0 && state_every > 0.0)
    while (test.state().path >= next_state) {
      ++state_index;
      next_state += state_every;
    }

  ProgressBar bar(!quiet);
  const auto start = Clock::now();
  auto last_checkpoint = start;
  const double checkpoint_s = 60.0 * c.output.checkpoint_minutes;
  // A state the run can resume from: the series it needs goes to disk first.
  auto save_resumable = [&](const fs::path& path) {
    csv.flush();
    if (!csv) throw std::runtime_error(write_error(csv_temp.string()));
    save_state(path.string(), world, &test);
    wall.shear_s = shear_before + seconds_since(start);
    write_wall_time(dir, wall);
  };
  const long total = test.total_steps();
  long k = k_start;
  if (!quiet) {
    std::printf("  shear: %s, %ld steps%s\n", loading_name(c.shear.loading), total,
                k_start > 0 ? (", resumed at step " + std::to_string(k_start)).c_str() : "");
    std::fflush(stdout);
  }
  try {
    while (!test.done()) {
      if (const int signal = stop_signal()) {
        bar.done();
        save_resumable(dir / "checkpoint.state");
        char what[160];
        std::snprintf(what, sizeof what, "at shear step %ld of %ld (gamma %.4f); checkpoint written", k, total,
                      test.gamma());
        throw Interrupted(signal_name(signal) + " " + what + " to " + (dir / "checkpoint.state").string());
      }
      const bool measure = k % sample_every == 0;
      if (frames && k % frame_steps == 0) frames->consume(make_snapshot(world, &test.state(), c.name));
      if (exports && k % export_steps == 0) exports->consume(make_snapshot(world, &test.state(), c.name));
      if (watcher.shear && k % watcher.shear_every == 0) watcher.shear(world, test);
      test.step(measure);
      ++k;
      if (measure) {
        samples.push_back(test.sample());
        csv << series_row(samples.back());
        if (k % (sample_every * 20) == 1) bar.update("shear", test.progress());
      }
      if (state_every > 0.0 && test.state().path >= next_state) {
        char name[32];
        std::snprintf(name, sizeof name, "state_%05d.bin", state_index++);
        save_resumable(states / name);
        next_state += state_every;
      }
      if (k % 256 == 0 && seconds_since(last_checkpoint) >= checkpoint_s) {
        save_resumable(dir / "checkpoint.state");
        last_checkpoint = Clock::now();
      }
    }
  } catch (const NumericalBlowup& e) {
    // Where the shear had got to, after the guard's name ("contact geometry
    // no longer valid: ...", "energy from nowhere: ...").
    char where[160];
    const double sv = samples.empty() ? 0.0 : samples.back().sigma_v_top;
    std::snprintf(where, sizeof where, "at gamma %.4f, sigma_v %.4g kPa (%.0f x sigma_v0): ", test.gamma(), sv / 1e3,
                  sv / c.preparation.sigma_v0);
    std::string what = e.what();
    const std::size_t colon = what.find(": ");
    throw NumericalBlowup(colon == std::string::npos ? where + what : what.insert(colon + 2, where));
  }
  if (frames || exports) {  // the last state
    const Snapshot last = make_snapshot(world, &test.state(), c.name);
    if (frames) frames->consume(last);
    if (exports) exports->consume(last);
  }
  if (watcher.shear) watcher.shear(world, test);
  bar.done();
  if (frames) frames->close();
  if (exports) exports->close();
  const double segment_seconds = seconds_since(start);
  record.shear_seconds = shear_before + segment_seconds;
  record.shear_steps = k;
  record.segments = wall.segments;
  commit(csv, csv_temp, dir / "series.csv");
  save_state((dir / "final.state").string(), world, &test);
  ShearSummary summary = summarize(samples, test.params(), c.preparation.sigma_v0);
  summary.n_liquefaction_sigma = test.state().liquefied_sigma_at;
  summary.n_liquefaction_strain = test.state().liquefied_strain_at;
  write_summary(dir, c, record, summary, samples, final_band(world, test), run_active_band(dir, c));
  std::error_code ec;
  fs::remove(dir / "checkpoint.state", ec);  // the run is complete: final.state says where it ended
  if (!quiet)
    std::printf("  sheared in %.1f s (%.1f million particle-steps/s)\n", segment_seconds,
                static_cast<double>(k - k_start) * world.particles().size() / segment_seconds / 1e6);
  print_summary(c, summary, quiet);
  if (!quiet) {
    std::printf("  wrote %s/{series.csv,summary.json,final.state}\n", dir.string().c_str());
    if (!movie.movie.empty()) std::printf("  wrote %s\n", movie.movie.c_str());
    if (!movie.frames_dir.empty()) std::printf("  wrote %s/frame_*.png\n", movie.frames_dir.c_str());
  }
  record.summary = summary;
  return record;
}

}  // namespace

Specimen prepare_case(const Case& c, double& seconds, const RunWatcher& watcher) {
  ProgressBar bar(!watcher.quiet);
  const auto start = Clock::now();
  Specimen s = prepare_specimen(
      c.world, c.preparation,
      [&](const World& w, const char* stage, double f) {
        if (const int signal = stop_signal())
          throw Interrupted(signal_name(signal) + " during " + stage +
                            ": the preparation is not kept (--resume starts it again)");
        bar.update(stage, f);
        if (watcher.prepare) watcher.prepare(w, stage, f);
      },
      solver_threads(c.threads, false, c.preparation.assembly.count, c.preparation.assembly.flatness < 1.0));
  bar.done();
  seconds = seconds_since(start);
  print_specimen(s, seconds, watcher.quiet);
  return s;
}

namespace {

// The case file, its threads overridden by a --threads given.
Case load_case_with(const std::string& path, int threads) {
  Case c = load_case(path);
  if (threads > 0) c.threads = threads;
  return c;
}

fs::path default_out(const Case& c, const std::string& out) {
  return out.empty() ? fs::path("out") / c.name : fs::path(out);
}

}  // namespace

int run_prepare(const std::string& case_path, const std::string& out_state, int threads) {
  const Case c = load_case_with(case_path, threads);
  std::printf("ovaldem prepare %s (%d elements, flatness %.2f, sigma_v0 %.4g Pa)\n", c.name.c_str(),
              c.preparation.assembly.count, c.preparation.assembly.flatness, c.preparation.sigma_v0);
  double seconds = 0.0;
  const Specimen s = prepare_case(c, seconds);
  save_state(out_state, s.world);
  std::printf("  wrote %s\n", out_state.c_str());
  return 0;
}

int run_shear(const std::string& case_path, const std::string& from_state, const std::string& out,
              const MovieRequest& movie, int threads) {
  const Case c = load_case_with(case_path, threads);
  require_writable_outputs(movie);
  SavedState saved = load_state(from_state);
  std::printf("ovaldem shear %s from %s\n", c.name.c_str(), from_state.c_str());
  RunRecord record;
  record.height = saved.world.top().y - saved.world.bottom().y;
  record.packing_fraction = specimen_packing_fraction(saved.world);
  record.void_ratio = (1.0 - record.packing_fraction) / record.packing_fraction;
  shear_and_report(c, saved.world, std::move(saved.shear), default_out(c, out), record, movie);
  return 0;
}

int run_case(const std::string& case_path, const std::string& out, const MovieRequest& movie,
             int threads, bool resume) {
  return run_case(load_case_with(case_path, threads), out, movie, resume);
}

int run_case(const Case& c, const std::string& out, const MovieRequest& movie, bool resume) {
  run_case_result(c, out, movie, {}, resume);
  return 0;
}

namespace {

// The record of a run whose specimen is saved in `dir`.
RunRecord record_of_specimen(const fs::path& dir) {
  const std::string path = (dir / "specimen.state").string();
  const SavedState specimen = load_state(path);
  RunRecord record;
  record.density = read_density_search(dir);
  record.height = specimen.world.top().y - specimen.world.bottom().y;
  record.packing_fraction = specimen_packing_fraction(specimen.world);
  record.void_ratio = (1.0 - record.packing_fraction) / record.packing_fraction;
  return record;
}

}  // namespace

CaseResult run_case_result(const Case& c, const std::string& out, const MovieRequest& movie,
                           const RunWatcher& watcher, bool resume) {
  const fs::path dir = default_out(c, out);
  require_writable_outputs(movie);
  claim_run_directory(dir, c.text, resume);
  const ResumePoint at = resume ? resume_point(dir) : ResumePoint{};
  const bool quiet = watcher.quiet;
  if (!quiet)
    std::printf("ovaldem run %s (%d elements, flatness %.2f, sigma_v0 %.4g Pa)\n", c.name.c_str(),
                c.preparation.assembly.count, c.preparation.assembly.flatness, c.preparation.sigma_v0);
  using Stage = ResumePoint::Stage;
  switch (at.stage) {
    case Stage::Complete:
      if (!quiet) std::printf("  already complete: %s/summary.json\n", dir.string().c_str());
      return {};
    case Stage::Shearing: {
      SavedState state = load_state(at.state);
      if (!quiet) std::printf("  resuming from %s\n", at.state.c_str());
      // A killed run's series is its .part; a finished run whose summary was
      // removed (to be measured again by a newer ovaldem) has the whole
      // series, and its newest state is the last: it is summarised again.
      const fs::path series = fs::exists(dir / "series.csv.part") || !fs::exists(dir / "series.csv")
                                  ? dir / "series.csv.part" : dir / "series.csv";
      ShearResume from{read_series_prefix(series.string(), state.world.step_count()), read_wall_time(dir)};
      return shear_and_report(c, state.world, std::move(state.shear), dir, record_of_specimen(dir), movie,
                              watcher, std::move(from));
    }
    case Stage::Prepared: {
      if (!quiet) std::printf("  resuming from %s\n", at.state.c_str());
      SavedState specimen = load_state(at.state);
      const WallTime wall = read_wall_time(dir);
      RunRecord record = record_of_specimen(dir);
      record.prepare_seconds = wall.prepare_s;  // 0 for a specimen shared from another point
      return shear_and_report(c, specimen.world, std::nullopt, dir, record, movie, watcher, {{}, wall});
    }
    case Stage::Fresh:
      break;
  }
  double prepare_seconds = 0.0;
  const Specimen s = prepare_case(c, prepare_seconds, watcher);
  return shear_case(c, s, prepare_seconds, dir.string(), movie, watcher);
}

CaseResult shear_case(const Case& c, const Specimen& specimen, double prepare_seconds,
                      const std::string& out_dir, const MovieRequest& movie, const RunWatcher& watcher) {
  const fs::path dir = out_dir;
  make_dir(dir);
  if (specimen.density_search) write_density_search(dir, *specimen.density_search);
  save_state((dir / "specimen.state").string(), specimen.world);
  RunRecord record;
  record.density = specimen.density_search;
  record.prepare_seconds = prepare_seconds;
  record.packing_fraction = specimen.packing_fraction;
  record.void_ratio = specimen.void_ratio;
  record.height = specimen.height;
  World world = specimen.world;
  return shear_and_report(c, world, std::nullopt, dir, record, movie, watcher);
}

}  // namespace ovaldem::app
