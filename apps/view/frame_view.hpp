// SPDX-License-Identifier: MIT
#pragma once
// One sequence of frames the viewer serves: its source (saved states or a
// live run), the renderer of its frames and its movie job. A viewer of one
// run serves one; a study's viewer one per point that has been looked at
// (apps/view/study_view.hpp).

#include <memory>
#include <string>

#include "apps/view/frame_source.hpp"
#include "apps/view/movie_job.hpp"
#include "apps/view/render_worker.hpp"

namespace ovaldem::view {

struct FrameView {
  // `live`: the source when it is a live run (else null); movies go to `movie_dir`.
  FrameView(FrameSource& source, LiveRun* live, std::string movie_dir)
      : source(source), live(live), renderer(source), movie(source, std::move(movie_dir)) {}
  // A view that owns its source (a study's point).
  FrameView(std::unique_ptr<FrameSource> owned_source, std::string movie_dir)
      : owned(std::move(owned_source)),
        source(*owned),
        live(nullptr),
        renderer(source),
        movie(source, std::move(movie_dir)) {}

  std::unique_ptr<FrameSource> owned;  // first: outlives the renderer and the movie job
  FrameSource& source;
  LiveRun* live;
  RenderWorker renderer;
  MovieJob movie;
};

}  // namespace ovaldem::view
