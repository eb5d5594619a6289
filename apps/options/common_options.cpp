// SPDX-License-Identifier: MIT
#include "apps/options/common_options.hpp"

#include "export/formats.hpp"
#include "render/figure.hpp"

namespace ovaldem::options {

void add_existing_run_options(CLI::App& cmd, run::Existing& existing, const std::string& resume) {
  CLI::Option* overwrite = cmd.add_flag_callback(
      "--overwrite", [&existing] { existing = run::Existing::kOverwrite; },
      "replace a run the output directory holds (its outputs are removed once this run has started; without "
      "this flag such a directory is refused)");
  if (!resume.empty())
    cmd.add_flag_callback(
           "--resume", [&existing] { existing = run::Existing::kResume; }, resume)
        ->excludes(overwrite);
}

void add_threads_option(CLI::App& cmd, int& n) {
  cmd.add_option("--threads", n,
                 "threads stepping the solver (default: the case's key, else the cores, less one for a movie; 1 below "
                 "4000 disks)")
      ->check(CLI::Range(1, 256));
}

void add_color_by_option(CLI::App& cmd, std::string& quantity) {
  const std::vector<std::string> quantities = render::quantity_keys();
  std::string help = "colour by: ";
  for (const std::string& q : quantities) help += (q == quantities.front() ? "" : ", ") + q;
  cmd.add_option("--color-by", quantity, help)->check(CLI::IsMember(quantities))->capture_default_str();
}

CLI::Option* add_window_option(CLI::App& cmd, double& window, const std::string& start) {
  return cmd
      .add_option("--window", window,
                  "the strain window of dux and drotation (their displacement and rotation over the last WINDOW of "
                  "shear strain)" +
                      start)
      ->check(CLI::Range(1e-6, 10.0));
}

void add_colormap_option(CLI::App& cmd, std::string& colormap, const std::string& help) {
  cmd.add_option("--colormap", colormap, help)->check(CLI::IsMember({"viridis", "coolwarm", "grey"}));
}

std::vector<std::string> export_format_keys() {
  std::vector<std::string> keys;
  for (const auto& f : exports::export_formats()) keys.emplace_back(f.key);
  return keys;
}

void add_movie_request_options(CLI::App& cmd, run::MovieRequest& movie) {
  cmd.add_option("--movie", movie.movie, "write a movie of the shear (H.264 MP4)");
  cmd.add_option("--frames", movie.frames_dir, "write the frames as self-describing PNGs into DIR");
  auto* strain = cmd.add_option("--every-strain", movie.every_strain, "strain between frames")
                     ->check(CLI::PositiveNumber)
                     ->capture_default_str();
  cmd.add_option("--every", movie.every_steps, "steps between frames (instead of --every-strain)")
      ->check(CLI::PositiveNumber)
      ->excludes(strain)
      ->each([&movie](const std::string&) { movie.every_strain = 0.0; });
  add_color_by_option(cmd, movie.color_by);
  add_window_option(cmd, movie.window, " (default: the case's output.window, 0.02)");
  add_colormap_option(cmd, movie.colormap, "viridis, coolwarm or grey (default: viridis; coolwarm for cyclic)");
  cmd.add_option("--width,--movie-width", movie.width,
                 "the movie's and frames' width [px] (--movie-width: its old name)")
      ->check(CLI::Range(200, 7680))
      ->capture_default_str();
  cmd.add_option("--fps", movie.fps, "movie frame rate")->check(CLI::Range(1, 240))->capture_default_str();
  cmd.add_option("--crf", movie.crf, "H.264 quality (lower is better)")
      ->check(CLI::Range(0, 51))
      ->capture_default_str();
  cmd.add_flag("--stress-panel", movie.stress_panel, "the tau-gamma curve beside the particles in each frame");
  cmd.add_flag("--band-panel", movie.band_panel, "the shear band's widths and centre against gamma beside them");
  cmd.add_flag("--forces", movie.forces, "force chains over the elements in each frame");
  cmd.add_option("--export", movie.export_dir, "export states into DIR as the shear goes (see `ovaldem export`)");
  cmd.add_option("--export-format", movie.export_format, "vtk, dump or csv")
      ->check(CLI::IsMember(export_format_keys()))
      ->capture_default_str();
  cmd.add_option("--export-every-strain", movie.export_every_strain, "strain between exported states")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

}  // namespace ovaldem::options
