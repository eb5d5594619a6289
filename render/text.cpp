// SPDX-License-Identifier: MIT
#include "render/text.hpp"

#include <map>
#include <stdexcept>
#include <vector>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace ovaldem::render {

namespace {

// UTF-8 to code points (enough for the Greek letters and symbols we print).
std::vector<char32_t> decode(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = c < 0x80 ? 0 : (c >> 5) == 6 ? 1 : (c >> 4) == 14 ? 2 : 3;
    char32_t cp = extra == 0 ? c : extra == 1 ? (c & 0x1f) : extra == 2 ? (c & 0x0f) : (c & 0x07);
    for (int k = 1; k <= extra && i + static_cast<std::size_t>(k) < s.size(); ++k)
      cp = (cp << 6) | (static_cast<unsigned char>(s[i + static_cast<std::size_t>(k)]) & 0x3f);
    out.push_back(cp);
    i += static_cast<std::size_t>(extra) + 1;
  }
  return out;
}

}  // namespace

struct TextRenderer::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Impl() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

TextRenderer::TextRenderer(int pixel_size) : impl_(std::make_unique<Impl>()), size_(pixel_size) {
  if (FT_Init_FreeType(&impl_->library) != 0) throw std::runtime_error("FreeType: cannot initialise");
  if (FT_New_Face(impl_->library, OVALDEM_FONT, 0, &impl_->face) != 0)
    throw std::runtime_error(std::string("cannot load the font ") + OVALDEM_FONT +
                             " (Debian package fonts-dejavu-core)");
  FT_Set_Pixel_Sizes(impl_->face, 0, static_cast<FT_UInt>(pixel_size));
}

TextRenderer::~TextRenderer() = default;

TextRenderer& TextRenderer::cached(int pixel_size) {
  thread_local std::map<int, std::unique_ptr<TextRenderer>> renderers;
  std::unique_ptr<TextRenderer>& r = renderers[pixel_size];
  if (!r) r = std::make_unique<TextRenderer>(pixel_size);
  return *r;
}

int TextRenderer::measure(const std::string& text) {
  long advance = 0;
  for (char32_t cp : decode(text)) {
    if (FT_Load_Char(impl_->face, cp, FT_LOAD_DEFAULT) != 0) continue;
    advance += impl_->face->glyph->advance.x;
  }
  return static_cast<int>(advance >> 6);
}

int TextRenderer::draw(Image& image, int x, int y, const std::string& text, Rgb colour, Align align) {
  const int width = measure(text);
  int pen = align == Align::kLeft ? x : align == Align::kCentre ? x - width / 2 : x - width;
  for (char32_t cp : decode(text)) {
    if (FT_Load_Char(impl_->face, cp, FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot g = impl_->face->glyph;
    const FT_Bitmap& bm = g->bitmap;
    for (unsigned r = 0; r < bm.rows; ++r)
      for (unsigned c = 0; c < bm.width; ++c) {
        const double cover = bm.buffer[r * static_cast<unsigned>(bm.pitch) + c] / 255.0;
        image.blend(pen + g->bitmap_left + static_cast<int>(c), y - g->bitmap_top + static_cast<int>(r), colour, cover);
      }
    pen += static_cast<int>(g->advance.x >> 6);
  }
  return width;
}

}  // namespace ovaldem::render
