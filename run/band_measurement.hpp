// SPDX-License-Identifier: MIT
#pragma once
// The band of a file, as `ovaldem band` and Python's band() measure it: a
// state (from its particles, over a strain window with its start among the
// states beside it), a PNG frame (its pixels, calibrated by its metadata or
// the request's overrides), a movie's frames, and the active band over a
// run's states. The command prints; this measures
// (analysis/shear_zone.hpp, analysis/active_band.hpp).

#include <optional>
#include <string>
#include <vector>

#include "analysis/active_band.hpp"
#include "analysis/shear_zone.hpp"
#include "render/frame_band.hpp"
#include "render/png_io.hpp"
#include "run/json_file.hpp"
#include "solver/snapshot.hpp"

namespace ovaldem::run {

// The request: the command's options past its input.
struct BandOptions {
  std::string input, definition = "all", colormap, range, plot;
  // The active band (states): over a strain window (0: the accumulated
  // displacement); the windows in [from, to] averaged (from < 0: each one).
  double window = 0.0, from_gamma = -1.0, to_gamma = -1.0;
  double bin_diameters = 1.0, metres_per_pixel = 0.0, origin_y = 0.0, mean_diameter_mm = 0.0;
  bool origin_y_set = false, json = false;
  // A movie: one frame (0-based), or the one nearest a strain; default all.
  long frame = -1;
  double gamma = -1.0;  // < 0: none
};
// A band measured once: of a state (the particles) or of a frame.
struct BandResult {
  analysis::BandWidth width;  // with `displacement`
  double mean_diameter = 0.0;
  std::string source;  // "particles" or "frame"
  analysis::Profile profile;
  bool displacement = false;       // false: a frame of drotation, the rotation width alone
  bool windowed = false;           // an incremental field (--window, a frame of dux or drotation)
  std::optional<double> rotation;  // the rotation width [m] (incremental fields)
};
// The band of a state file or of a PNG frame (options.input).
BandResult measure_band_of(const BandOptions& options);
// The band of a state in memory (options.input its file, where a window's
// start is found, or "").
BandResult measure_band_of(const BandOptions& options, solver::Snapshot snap);
// What `ovaldem band --json` prints: of a state file or a frame, or the
// active band over a directory of states (options.window and from_gamma given).
std::string band_json(const BandOptions& options);
// The same of a state in memory (measure_band_of's).
std::string band_json(const BandOptions& options, const solver::Snapshot& snap);

// An H.264 MP4 (its 'ftyp' box): a movie's band is a table of its frames.
bool is_movie_file(const std::string& path);
// The calibration a frame's metadata lacks, from the request.
render::CalibrationOverrides calibration_overrides(const BandOptions& options);
// The calibration options not given, as the message for a frame without
// metadata names them ("" when all are there).
std::string missing_calibration_flags(const render::CalibrationOverrides& over);

// What a movie says of its frames: the frame table its tags name
// (render/movie_sink.hpp: every frame's PNG metadata), and its own tags (the
// first frame's, less step, time and strain). A movie whose table is not
// beside it is measured with its tags, the frames' strains unknown; one
// without ovaldem's tags has neither.
struct MovieMetadata {
  std::vector<render::Metadata> table;
  render::Metadata tags;
  bool has_table = false;
  bool calibrated() const { return has_table || !render::metadata_value(tags, "Quantity").empty(); }
};
MovieMetadata movie_metadata(const std::string& movie);

// The band of one frame: of the displacement (ux, dux; tracked from the
// previous frame's) or the rotation width (drotation). None before the shear,
// where the frame is one colour and what varies is the codec's noise (a jump
// under 2% of the colour range).
analysis::WindowBand measure_frame(const render::PngFile& png, const render::FrameCalibration& cal, double bin,
                                   const analysis::BandWidth* previous);

// The active band over the windows of a strain range as `--json` prints it;
// throws naming the input when no window with a band lies in the range.
Json active_band_json(const std::optional<analysis::ActiveBand>& band, const BandOptions& options, const char* source);
// A band as `--json` prints it.
Json band_result_json(const BandResult& result);

}  // namespace ovaldem::run
