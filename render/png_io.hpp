// SPDX-License-Identifier: MIT
#pragma once
// Figure-quality PNG through libpng: 8-bit RGB, pHYs (dots per inch) and
// tEXt chunks that make a frame self-describing.

#include <string>
#include <utility>
#include <vector>

#include "render/image.hpp"

namespace ovaldem::render {

using Metadata = std::vector<std::pair<std::string, std::string>>;

// Writes to "<path>.part" and renames: never a half-written PNG under the
// name. Throws std::runtime_error naming the path when it cannot.
void write_png(const std::string& path, const Image& image, const Metadata& text, int dpi = 300);

// The PNG file's bytes (zlib level `compression`: 1 is fast, 9 small).
std::string encode_png(const Image& image, const Metadata& text, int dpi = 300, int compression = 6);

struct PngFile {
  Image image;
  Metadata text;
  int dpi = 0;  // 0 when the file has no pHYs in metres
};

// Throws std::runtime_error naming the path for missing, corrupt or
// truncated files. Palette, grey and alpha images are converted to RGB.
PngFile read_png(const std::string& path);

// The value of a key, or "" when absent.
std::string metadata_value(const Metadata& text, const std::string& key);

}  // namespace ovaldem::render
