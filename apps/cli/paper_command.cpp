// SPDX-License-Identifier: MIT
// `ovaldem paper`: the paper's six cases, its figures (5, 6, 8-11), a movie
// of each monotonic case, and a table of our numbers beside the paper's.
// The cases run side by side, one solver thread each, and cases that
// prepare alike shear one specimen: the files are those of `ovaldem run`.
// With --seeds N each case runs on N specimens (its own seed and the N - 1
// after it): one specimen is one sample of a chaotic system, so the table
// gives each number's mean and 95% interval over them (run/interval.hpp).

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "apps/cli/command.hpp"
#include "apps/cli/commands.hpp"
#include "apps/options/common_options.hpp"
#include "run/case_file.hpp"
#include "run/interval.hpp"
#include "run/json_file.hpp"
#include "run/paper_cases.hpp"  // generated
#include "solver/output_file.hpp"
#include "solver/provenance.hpp"

namespace ovaldem::cli {

namespace {

namespace fs = std::filesystem;

// A reduced variant that runs in about two minutes: fewer elements in a
// narrower cell, 2% monotonic strain, two cycles of 1%.
void make_quick(run::Case& c) {
  c.preparation.assembly.count = 150;
  c.world.width = 0.03;
  c.shear.final_strain = 0.02;
  c.shear.amplitude = 0.01;
  c.shear.cycles = 2;
  c.output.state_every_strain = 0.0;
  c.output.sample_every = 200;
}

struct Row {
  std::string name;    // the case
  std::uint64_t seed;  // its specimen's
  bool own_seed;       // the case's own seed: the figures' and movies' run
  fs::path folder;     // its run: <out>/<case> for the case's own seed, else <out>/seed<S>/<case>
  bool cyclic;
  run::CaseResult result;
  run::BandResult particles, frame;
};

// "monotonic-oval", or "monotonic-oval seed 3" for a seed not the case's own.
std::string label(const Row& r) { return r.own_seed ? r.name : r.name + " seed " + std::to_string(r.seed); }

std::string number(double v, const char* fmt = "%.4g") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// One case's entry of summary.json (six significant digits).
run::Json case_json(const Row& r) {
  const run::CaseResult& c = r.result;
  run::Json j = {{"case", r.name},
                 {"seed", r.seed},
                 {"packing_fraction", run::rounded(c.packing_fraction, 6)},
                 {"void_ratio", run::rounded(c.void_ratio, 6)},
                 {"prepare_wall_s", run::rounded(c.prepare_seconds, 6)},
                 {"shear_wall_s", run::rounded(c.shear_seconds, 6)}};
  if (!r.cyclic) {
    const double d = r.particles.mean_diameter;
    auto widths = [d](const analysis::BandWidth& w) {
      return run::Json{{"fwhm", run::rounded(w.fwhm / d, 6)},
                       {"w10_90", run::rounded(w.w10_90 / d, 6)},
                       {"erf", run::rounded(w.erf / d, 6)}};
    };
    j["peak_friction_deg"] = run::rounded(c.summary.peak_friction_deg, 6);
    j["large_strain_friction_deg"] = run::rounded(c.summary.large_strain_friction_deg, 6);
    j["width_d"] = {{"particles", widths(r.particles.width)}, {"frame", widths(r.frame.width)}};
    return j;
  }
  run::Json cycles = run::Json::array();
  for (const auto& cy : c.summary.cycles)
    cycles.push_back(
        {{"peak_tau_Pa", run::rounded(cy.peak_tau, 6)}, {"sigma_v_end_Pa", run::rounded(cy.sigma_v_end, 6)}});
  j["cycles"] = cycles;
  return j;
}

// What the paper says of a case.
std::string paper_of(const Row& r) {
  if (!r.cyclic)
    return r.name.find("oval") != std::string::npos ? "about 30 deg; width 4.5 d" : "about 20 deg; width 7.5 d";
  return r.name.find("dense") != std::string::npos ? "peaks fall cycle by cycle" : "sigma_v falls cycle by cycle";
}

// One case's row of summary.md: its result beside the paper's.
std::string case_row(const Row& r) {
  const run::CaseResult& c = r.result;
  std::string result;
  if (!r.cyclic) {
    const double d = r.particles.mean_diameter;
    result = "peak friction " + number(c.summary.peak_friction_deg, "%.1f") + " deg; width/d fwhm " +
             number(r.particles.width.fwhm / d, "%.1f") + " (frame " + number(r.frame.width.fwhm / d, "%.1f") +
             "), 10-90 " + number(r.particles.width.w10_90 / d, "%.1f") + " (" +
             number(r.frame.width.w10_90 / d, "%.1f") + "), erf " + number(r.particles.width.erf / d, "%.1f") + " (" +
             number(r.frame.width.erf / d, "%.1f") + ")";
  } else {
    result = "peak tau / sigma_v at end per cycle [kPa]:";
    for (const auto& cy : c.summary.cycles) {
      char cell[64];
      std::snprintf(cell, sizeof cell, " %.3g/%.3g", cy.peak_tau / 1e3, cy.sigma_v_end / 1e3);
      result += cell;
    }
  }
  return "| " + r.name + " | " + std::to_string(r.seed) + " | " + number(c.packing_fraction) + " | " +
         number(c.void_ratio) + " | " + result + " | " + paper_of(r) + " | " + number(c.prepare_seconds, "%.0f") +
         " + " + number(c.shear_seconds, "%.0f") + " s |\n";
}

// A number over the seeds' specimens: its mean, the half-width of its 95%
// interval (Student's t, n - 1 degrees of freedom), the sample's standard
// deviation and the values, seed by seed.
run::Json spread_json(const std::vector<double>& xs) {
  const run::SampleMean m = run::sample_mean(xs);
  run::Json values = run::Json::array();
  for (double x : xs) values.push_back(run::rounded(x, 6));
  return {{"mean", run::rounded(m.mean, 6)},
          {"half_width_95", run::rounded(m.half_width, 6)},
          {"sd", run::rounded(m.sd, 6)},
          {"values", values}};
}

std::string spread_text(const std::vector<double>& xs, const char* fmt) {
  const run::SampleMean m = run::sample_mean(xs);
  return number(m.mean, fmt) + " ± " + number(m.half_width, fmt);
}

// What one case gives over its seeds: each number of case_json as a spread.
// Cycles count up to the fewest any seed ran (a run that stops early has fewer).
struct Spread {
  run::Json json;
  std::string result;
};
Spread over_seeds(const std::vector<const Row*>& runs) {
  const Row& first = *runs.front();
  auto values = [&](auto get) {
    std::vector<double> xs;
    for (const Row* r : runs) xs.push_back(get(*r));
    return xs;
  };
  run::Json seeds = run::Json::array();
  for (const Row* r : runs) seeds.push_back(r->seed);
  Spread out;
  out.json = {{"case", first.name},
              {"seeds", seeds},
              {"packing_fraction", spread_json(values([](const Row& r) { return r.result.packing_fraction; }))},
              {"void_ratio", spread_json(values([](const Row& r) { return r.result.void_ratio; }))}};
  if (!first.cyclic) {
    const auto peak = values([](const Row& r) { return r.result.summary.peak_friction_deg; });
    const auto large = values([](const Row& r) { return r.result.summary.large_strain_friction_deg; });
    out.json["peak_friction_deg"] = spread_json(peak);
    out.json["large_strain_friction_deg"] = spread_json(large);
    out.result = "peak friction " + spread_text(peak, "%.1f") + " deg, " + spread_text(large, "%.1f") +
                 " deg over the last third; width/d";
    run::Json widths = run::Json::object();
    for (const char* from : {"particles", "frame"}) {
      const bool frame = std::string(from) == "frame";
      const auto width = [&](double analysis::BandWidth::*w) {
        return values([&](const Row& r) {
          const run::BandResult& b = frame ? r.frame : r.particles;
          return b.width.*w / r.particles.mean_diameter;
        });
      };
      const auto fwhm = width(&analysis::BandWidth::fwhm), w10_90 = width(&analysis::BandWidth::w10_90),
                 erf = width(&analysis::BandWidth::erf);
      widths[from] = {{"fwhm", spread_json(fwhm)}, {"w10_90", spread_json(w10_90)}, {"erf", spread_json(erf)}};
      out.result += std::string(frame ? " (frame" : "") + " fwhm " + spread_text(fwhm, "%.1f") + ", 10-90 " +
                    spread_text(w10_90, "%.1f") + ", erf " + spread_text(erf, "%.1f") + (frame ? ")" : "");
    }
    out.json["width_d"] = widths;
    return out;
  }
  std::size_t cycles = first.result.summary.cycles.size();
  for (const Row* r : runs) cycles = std::min(cycles, r->result.summary.cycles.size());
  run::Json per_cycle = run::Json::array();
  std::string peaks = "peak tau per cycle [kPa]", ends = "sigma_v at cycle ends [kPa]";
  for (std::size_t k = 0; k < cycles; ++k) {
    const auto tau = values([k](const Row& r) { return r.result.summary.cycles[k].peak_tau / 1e3; });
    const auto end = values([k](const Row& r) { return r.result.summary.cycles[k].sigma_v_end / 1e3; });
    per_cycle.push_back({{"peak_tau_kPa", spread_json(tau)}, {"sigma_v_end_kPa", spread_json(end)}});
    peaks += std::string(k ? ", " : ": ") + spread_text(tau, "%.3g");
    ends += std::string(k ? ", " : ": ") + spread_text(end, "%.3g");
  }
  out.json["cycles"] = per_cycle;
  out.result = peaks + "; " + ends;
  return out;
}

// summary.md and summary.json. With one seed, a row per case; with more, a
// row per case of means and intervals first, then the row of every run.
void write_table(const fs::path& dir, const std::vector<Row>& rows, const std::string& command, int seeds,
                 double total_seconds) {
  std::string md =
      "# " + command +
      (command.find("--quick") != std::string::npos ? " (reduced: 150 elements, 3 cm cell, 2% strain, 2 cycles of 1%)"
                                                    : "") +
      "\n\nWritten by `" + command + "` with ovaldem " + solver::version_with_commit() + ". Total wall time " +
      number(total_seconds, "%.0f") + " s.\n\n";
  run::Json spreads = run::Json::array();
  if (seeds > 1) {
    md += "Each number is the mean over " + std::to_string(seeds) +
          " specimens (each case's own seed and the ones after it) ± the half-width of its 95% interval "
          "(Student's t, " +
          std::to_string(seeds - 1) + (seeds == 2 ? " degree" : " degrees") +
          " of freedom).\n\n"
          "| case | seeds | packing fraction | void ratio | result | paper |\n|---|---|---|---|---|---|\n";
    const std::size_t cases = rows.size() / static_cast<std::size_t>(seeds);
    for (std::size_t k = 0; k < cases; ++k) {
      std::vector<const Row*> runs;
      for (std::size_t i = k; i < rows.size(); i += cases) runs.push_back(&rows[i]);
      const Spread s = over_seeds(runs);
      const auto text = [&](const char* key, const char* fmt) {
        return number(s.json[key]["mean"].get<double>(), fmt) + " ± " +
               number(s.json[key]["half_width_95"].get<double>(), "%.2g");
      };
      md += "| " + runs.front()->name + " | " + std::to_string(runs.front()->seed) + "-" +
            std::to_string(runs.back()->seed) + " | " + text("packing_fraction", "%.4f") + " | " +
            text("void_ratio", "%.4f") + " | " + s.result + " | " + paper_of(*runs.front()) + " |\n";
      spreads.push_back(s.json);
    }
    md += "\nEach run:\n\n";
  }
  md +=
      "| case | seed | packing fraction | void ratio | result | paper | wall time (prepare + shear) |\n"
      "|---|---|---|---|---|---|---|\n";
  run::Json cases = run::Json::array();
  for (const Row& r : rows) {
    md += case_row(r);
    if (r.own_seed) cases.push_back(case_json(r));
  }
  run::Json j = {{"command", command},
                 {"quick", command.find("--quick") != std::string::npos},
                 {"seeds", seeds},
                 {"total_wall_s", run::rounded(total_seconds, 6)},
                 {"cases", cases}};
  if (seeds > 1) {
    run::Json runs = run::Json::array();
    for (const Row& r : rows)
      if (!r.own_seed) runs.push_back(case_json(r));
    j["other_seeds"] = runs;
    j["over_seeds"] = spreads;
  }
  run::add_provenance(j);
  solver::write_text_file((dir / "summary.md").string(), md);
  run::write_json_file((dir / "summary.json").string(), j);
}

// The work of a shear, for the order of the queue: steps times elements,
// ovals counted twice.
double shear_work(const run::Case& c) {
  const solver::ShearParams& s = c.shear;
  const double path =
      s.loading == solver::ShearParams::Loading::kCyclic ? 4.0 * s.amplitude * s.cycles : s.final_strain;
  return path / (s.strain_rate * c.world.dt) * c.preparation.assembly.count *
         (c.preparation.assembly.flatness < 1.0 ? 2.0 : 1.0);
}

// Prepares each distinct specimen once and shears every case, `jobs` tasks
// at a time, one solver thread each: the preparations first (they unlock
// the shears), then the longest shears. Each case's files are what
// `ovaldem run` writes; a line reports each task as it ends.
void run_side_by_side(std::vector<run::Case>& cases, const std::vector<run::MovieRequest>& movies, int jobs,
                      std::vector<Row>& rows) {
  struct Specimens {
    std::string key;
    std::vector<std::size_t> cases;
    std::optional<solver::Specimen> specimen;
    double seconds = 0.0;
    bool started = false;
  };
  std::vector<Specimens> groups;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    if (jobs > 1) cases[i].threads = 1;
    const std::string key = run::preparation_key(cases[i]);
    auto g = std::find_if(groups.begin(), groups.end(), [&](const Specimens& s) { return s.key == key; });
    if (g == groups.end()) g = groups.insert(groups.end(), Specimens{key, {}, std::nullopt, 0.0, false});
    g->cases.push_back(i);
  }
  std::vector<std::size_t> shears(cases.size());  // longest first
  for (std::size_t i = 0; i < shears.size(); ++i) shears[i] = i;
  std::stable_sort(shears.begin(), shears.end(),
                   [&](std::size_t a, std::size_t b) { return shear_work(cases[a]) > shear_work(cases[b]); });
  std::vector<bool> sheared(cases.size(), false);
  const std::size_t tasks = groups.size() + cases.size();
  std::size_t done = 0;
  std::mutex lock;
  std::condition_variable changed;
  std::exception_ptr failure;
  const auto t0 = std::chrono::steady_clock::now();
  auto report = [&](const std::string& what) {  // under `lock`
    ++done;
    std::printf("  [%zu/%zu] %s (%.0f s in)\n", done, tasks, what.c_str(),
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::fflush(stdout);
  };
  run::RunWatcher quiet;
  quiet.quiet = true;
  auto worker = [&] {
    std::unique_lock<std::mutex> held(lock);
    for (;;) {
      if (failure || done == tasks) return;
      Specimens* prepare = nullptr;
      for (Specimens& g : groups)
        if (!g.started) {
          prepare = &g;
          break;
        }
      std::size_t shear = cases.size();
      if (!prepare)
        for (std::size_t i : shears) {
          const auto g = std::find_if(groups.begin(), groups.end(), [&](const Specimens& s) {
            return std::find(s.cases.begin(), s.cases.end(), i) != s.cases.end();
          });
          if (!sheared[i] && g->specimen) {
            shear = i;
            break;
          }
        }
      if (!prepare && shear == cases.size()) {
        changed.wait(held);  // what is left waits for a preparation under way
        continue;
      }
      try {
        if (prepare) {
          prepare->started = true;
          const run::Case c = cases[prepare->cases.front()];
          held.unlock();
          double seconds = 0.0;
          solver::Specimen s = run::prepare_case(c, seconds, quiet);
          held.lock();
          prepare->seconds = seconds;
          report("prepared the specimen of " + label(rows[prepare->cases.front()]) + ": packing fraction " +
                 number(s.packing_fraction) + ", " + number(seconds, "%.0f") + " s");
          prepare->specimen = std::move(s);
        } else {
          sheared[shear] = true;
          const auto g = std::find_if(groups.begin(), groups.end(), [&](const Specimens& s) {
            return std::find(s.cases.begin(), s.cases.end(), shear) != s.cases.end();
          });
          held.unlock();
          run::CaseResult r = run::shear_case(cases[shear], *g->specimen, g->seconds, rows[shear].folder.string(),
                                              movies[shear], quiet);
          held.lock();
          rows[shear].result = r;
          report("sheared " + label(rows[shear]) + " in " + number(r.shear_seconds, "%.0f") + " s");
        }
      } catch (...) {
        if (!held.owns_lock()) held.lock();
        if (!failure) failure = std::current_exception();
      }
      changed.notify_all();
    }
  };
  std::vector<std::thread> workers;
  for (int j = 1; j < jobs; ++j) workers.emplace_back(worker);
  worker();
  for (std::thread& w : workers) w.join();
  if (failure) std::rethrow_exception(failure);
}

// Each case's folder claimed before any work: one that holds a run is
// refused (nothing of an earlier paper is lost), or emptied with --overwrite.
void claim_case_folders(const std::vector<run::Case>& cases, const std::vector<Row>& rows, bool overwrite) {
  const run::Existing existing = overwrite ? run::Existing::kOverwrite : run::Existing::kRefuse;
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const fs::path& case_dir = rows[k].folder;
    std::string held;
    try {
      held = run::claim_run_directory(case_dir, cases[k].text, existing);
    } catch (const run::RunDirectoryTaken& e) {  // the paper has no --resume
      throw std::runtime_error(case_dir.string() + " holds " + e.held +
                               ": --overwrite replaces the paper's runs, or -o names another folder");
    }
    if (!held.empty()) std::printf("  replacing %s in %s\n", held.c_str(), case_dir.string().c_str());
  }
}

}  // namespace

int run_paper(const PaperOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path dir = o.out;
  fs::create_directories(dir / "figures");
  std::vector<run::Case> cases;
  std::vector<Row> rows;
  std::vector<run::MovieRequest> movies;
  for (int k = 0; k < o.seeds; ++k)  // seed by seed, so rows[i % 6] is case i
    for (const run::PaperCase& pc : run::kPaperCases) {
      run::Case c = run::parse_case(pc.toml, std::string("built-in case ") + pc.name);
      if (o.quick) make_quick(c);
      c.preparation.assembly.seed += static_cast<std::uint64_t>(k);
      Row r;
      r.name = pc.name;
      r.seed = c.preparation.assembly.seed;
      r.own_seed = k == 0;
      r.folder = k == 0 ? dir / r.name : dir / ("seed" + std::to_string(r.seed)) / r.name;
      r.cyclic = c.shear.loading == solver::ShearParams::Loading::kCyclic;
      run::MovieRequest movie;  // the figures' runs, the cases' own seeds, have the movies
      if (!r.cyclic && k == 0) {
        movie.movie = (dir / (r.name + ".mp4")).string();
        movie.width = 960;
        movie.stress_panel = true;
      }
      cases.push_back(c);
      rows.push_back(r);
      movies.push_back(movie);
    }
  claim_case_folders(cases, rows, o.overwrite);
  const int jobs = o.jobs > 0 ? o.jobs : run::usable_cpus().cpus;
  std::string command = "ovaldem paper";
  if (o.quick) command += " --quick";
  if (o.seeds > 1) command += " --seeds " + std::to_string(o.seeds);
  std::printf("ovaldem paper: %zu cases%s, %d seed%s, %d side by side\n", std::size(run::kPaperCases),
              o.quick ? " (quick)" : "", o.seeds, o.seeds > 1 ? "s" : "", jobs);
  std::fflush(stdout);
  run_side_by_side(cases, movies, jobs, rows);
  // Figures: paper Figs. 5 (monotonic), 6 (movements at the end), 8-11 (cyclic).
  const auto csv = [&](const std::string& name) { return (dir / name / "series.csv").string(); };
  const auto plot = [&](std::vector<std::string> inputs, const char* kind, const std::string& out,
                        const std::string& title) {
    run::PlotCommandOptions p;
    p.inputs = std::move(inputs);
    p.kind = kind;
    p.out = (dir / "figures" / out).string();
    p.title = title;
    p.width = 1000;
    p.height = 750;
    run_plot(p);
  };
  plot({csv("monotonic-circle"), csv("monotonic-oval")}, "stress-strain", "fig5a.png",
       "Fig. 5(a) monotonic, stress-strain");
  plot({csv("monotonic-circle"), csv("monotonic-oval")}, "stress-path", "fig5b.png",
       "Fig. 5(b) monotonic, stress path");
  const char* cyclic[][2] = {{"cyclic-dense-circle", "8"},
                             {"cyclic-dense-oval", "9"},
                             {"cyclic-loose-circle", "10"},
                             {"cyclic-loose-oval", "11"}};
  for (const auto& cy : cyclic) {
    plot({csv(cy[0])}, "stress-strain", std::string("fig") + cy[1] + "a.png",
         std::string("Fig. ") + cy[1] + "(a) " + cy[0]);
    plot({csv(cy[0])}, "stress-path", std::string("fig") + cy[1] + "b.png",
         std::string("Fig. ") + cy[1] + "(b) " + cy[0]);
  }
  for (Row& r : rows) {
    if (r.cyclic) continue;
    const std::string state = (r.folder / "final.state").string();
    run::RenderOptions ro;
    ro.state = state;
    ro.out = (dir / "figures" / ("fig6-" + r.name + ".png")).string();
    ro.arrows = true;
    ro.title = r.name;
    ro.width = 1000;
    if (r.own_seed) run_render(ro);
    run::RenderOptions plain = ro;  // the frame the width is measured on: no arrows
    plain.arrows = false;
    plain.out = (r.folder / "final-ux.png").string();
    run_render(plain);
    run::BandOptions b;
    b.input = state;
    r.particles = run::measure_band_of(b);
    b.input = plain.out;
    r.frame = run::measure_band_of(b);
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_table(dir, rows, command, o.seeds, total);
  std::printf("\novaldem paper: %zu runs in %.0f s -> %s/{summary.md,summary.json,figures/,*.mp4}\n", rows.size(),
              total, dir.string().c_str());
  return 0;
}

Command paper_command() {
  return {"paper", "All six cases of the paper -> figures, movies, comparison table", [](CLI::App& cmd) {
            auto o = std::make_shared<PaperOptions>();
            cmd.add_option("-o,--out", o->out, "output directory")->capture_default_str();
            cmd.add_flag("--quick", o->quick, "a reduced variant (150 elements, 2% strain, 2 cycles): a few minutes");
            cmd.add_flag("--overwrite", o->overwrite,
                         "replace the cases' runs the output directory holds (without it such a directory is "
                         "refused)");
            cmd.add_option("--seeds", o->seeds,
                           "run each case on N specimens (its seed and the N - 1 after it): the table gives "
                           "means and 95% intervals")
                ->capture_default_str()
                ->check(CLI::Range(1, 100));
            cmd.add_option("--jobs", o->jobs, "cases run side by side, one solver thread each (default: the cores)")
                ->check(CLI::Range(1, 64));
            return [o] { return run_paper(*o); };
          }};
}

}  // namespace ovaldem::cli
