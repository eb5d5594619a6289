# SPDX-License-Identifier: MIT
# The off-screen renderer: OSMesa (never libGL: linking it beside OSMesa breaks the off-screen context), libpng,
# FreeType with DejaVu Sans. Turns solver snapshots into pixels and files.
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)

ovaldem_library(ovaldem_render
  gl_context.cpp
  ellipse_renderer.cpp
  colormap.cpp
  text.cpp
  figure.cpp
  quantity.cpp
  draw.cpp
  plot.cpp
  png_io.cpp
  video_encoder.cpp
  movie_sink.cpp
  stress_panel.cpp
  side_panel.cpp
  compose_frame.cpp
  band_history.cpp
  frame_band.cpp
)
target_link_libraries(ovaldem_render PUBLIC ovaldem_analysis PRIVATE PkgConfig::OSMESA PkgConfig::FFMPEG PNG::PNG Freetype::Freetype)
target_compile_definitions(ovaldem_render PRIVATE
  OVALDEM_FONT="/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf")
