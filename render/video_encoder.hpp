// SPDX-License-Identifier: MIT
#pragma once
// H.264 in MP4 through libavcodec/libavformat/libswscale: yuv420p, BT.709
// tagged, constant frame rate with correct timestamps and durations.
//
// Crash safety: frames go to "<path>.part", a fragmented MP4 (a fragment at
// every keyframe, one a second), so a run killed midway leaves a playable
// file with the frames written so far. finish() remuxes it (stream copy,
// no re-encoding) into a normal MP4 at <path> with the index at the front
// (faststart: it starts playing before it is fully downloaded) and removes
// the .part file.

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "render/image.hpp"

namespace ovaldem::render {

struct VideoOptions {
  int fps = 30;
  int crf = 20;                     // x264 quality: lower is better, 18-23 typical
  std::string preset = "veryfast";  // x264 speed/size trade-off
  // Encoder threads (0: x264's choice, 1.5 per core). Beside a running
  // solver one is right: the frames come from one render thread anyway.
  int threads = 1;
  // x264's frame lookahead (macroblock tree, B-frames): a file about 30%
  // smaller, for some 230 MB more memory at 1920 x 2470 (measured: a run
  // with such a movie peaked at 652 MiB with it and 8 threads' worth of
  // frames, 276 MiB without). Worth it when nothing else runs.
  bool lookahead = false;
  // Container metadata (MP4 'mdta' keys, any names): ovaldem's movies carry
  // the calibration their PNG frames carry in tEXt (render/movie_sink.hpp).
  std::vector<std::pair<std::string, std::string>> tags;
};

class VideoEncoder {
 public:
  // width and height must be even (yuv420p). Throws std::runtime_error naming
  // the path or the option at fault.
  VideoEncoder(const std::string& path, int width, int height, const VideoOptions& options = {});
  ~VideoEncoder();  // without finish(): the .part file stays, playable
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  void add(const Image& frame);  // the frame's size must match
  void finish();
  long frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

struct VideoInfo {
  std::string codec;
  std::vector<std::pair<std::string, std::string>> tags;  // the container's metadata
  int width = 0, height = 0;
  long frames = 0;
  double duration = 0.0;  // [s]
};

// Opens a video with libavformat and counts its frames by decoding them.
// Throws std::runtime_error naming the path when it cannot be read.
VideoInfo probe_video(const std::string& path);

// The container's metadata, without decoding anything.
std::vector<std::pair<std::string, std::string>> video_tags(const std::string& path);

// Decodes the frames in order, to RGB, handing each (0-based index, image) to
// `visit` until it returns false; returns how many were handed. A cut file
// (a killed run's fragmented .part) gives its frames up to the cut.
long for_each_frame(const std::string& path, const std::function<bool(long, const Image&)>& visit);

// Decodes frame `index` (0-based) of a video to RGB.
Image decode_frame(const std::string& path, long index);

}  // namespace ovaldem::render
