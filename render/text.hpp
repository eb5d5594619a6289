// SPDX-License-Identifier: MIT
#pragma once
// Text through FreeType with DejaVu Sans, blended into an Image with the
// glyphs' anti-aliased coverage.

#include <memory>
#include <string>

#include "render/image.hpp"

namespace ovaldem::render {

class TextRenderer {
 public:
  // pixel_size: the em height in pixels. Throws std::runtime_error when the
  // font cannot be loaded (package fonts-dejavu-core).
  explicit TextRenderer(int pixel_size);
  // One renderer per size and thread, made on first use: frames of a movie
  // do not reload the font.
  static TextRenderer& cached(int pixel_size);
  ~TextRenderer();
  TextRenderer(const TextRenderer&) = delete;
  TextRenderer& operator=(const TextRenderer&) = delete;

  enum class Align { kLeft, kCentre, kRight };
  // Draws UTF-8 `text` with its baseline at row y; x is the left, centre or
  // right end. Returns the advance width in pixels.
  int draw(Image& image, int x, int y, const std::string& text, Rgb colour, Align align = Align::kLeft);
  int measure(const std::string& text);
  int pixel_size() const { return size_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int size_;
};

}  // namespace ovaldem::render
