// SPDX-License-Identifier: MIT
#include "render/png_io.hpp"

#include "solver/output_file.hpp"

#include <png.h>

#include <cmath>
#include <csetjmp>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace ovaldem::render {

namespace {

// libpng reports errors by longjmp; keep the message for the exception we
// throw once back on our side of setjmp.
struct ErrorSink {
  char message[256] = "unknown libpng error";
};

void on_error(png_structp png, png_const_charp msg) {
  auto* sink = static_cast<ErrorSink*>(png_get_error_ptr(png));
  std::snprintf(sink->message, sizeof sink->message, "%s", msg);
  png_longjmp(png, 1);
}
void on_warning(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

std::string metadata_value(const Metadata& text, const std::string& key) {
  for (const auto& [k, v] : text)
    if (k == key) return v;
  return "";
}

namespace {

// libpng's output goes to a string.
void append(png_structp png, png_bytep data, png_size_t n) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), n);
}
void no_flush(png_structp) {}

// The libpng calls, with setjmp, in a function that owns no C++ objects (so
// nothing with a destructor lives across the longjmp). False on error.
bool encode(std::string* out, const Image& image, png_text* chunks, int n_chunks, png_bytep* rows, int dpi,
            int compression, ErrorSink& sink) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) {
    png_destroy_write_struct(&png, nullptr);
    std::snprintf(sink.message, sizeof sink.message, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, out, append, no_flush);
  png_set_compression_level(png, compression);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width), static_cast<png_uint_32>(image.height), 8,
               PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  const auto ppm = static_cast<png_uint_32>(std::lround(dpi / 0.0254));
  png_set_pHYs(png, info, ppm, ppm, PNG_RESOLUTION_METER);
  if (n_chunks > 0) png_set_text(png, info, chunks, n_chunks);
  png_set_rows(png, info, rows);
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::string encode_png(const Image& image, const Metadata& text, int dpi, int compression) {
  if (image.width < 1 || image.height < 1) throw std::runtime_error("cannot encode an empty image");
  std::vector<png_text> chunks(text.size());
  for (std::size_t k = 0; k < text.size(); ++k) {
    chunks[k].compression = PNG_TEXT_COMPRESSION_NONE;
    chunks[k].key = const_cast<char*>(text[k].first.c_str());
    chunks[k].text = const_cast<char*>(text[k].second.c_str());
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) rows[static_cast<std::size_t>(y)] = const_cast<png_bytep>(image.at(0, y));
  std::string out;
  ErrorSink sink;
  if (!encode(&out, image, chunks.data(), static_cast<int>(chunks.size()), rows.data(), dpi, compression, sink))
    throw std::runtime_error(std::string("cannot encode a PNG: ") + sink.message);
  return out;
}

void write_png(const std::string& path, const Image& image, const Metadata& text, int dpi) {
  if (image.width < 1 || image.height < 1) throw std::runtime_error("cannot write an empty image to " + path);
  const std::string bytes = encode_png(image, text, dpi);
  solver::write_file_atomically(path, bytes);
}

namespace {

struct Decoded {
  png_uint_32 width = 0, height = 0, ppm = 0;
  bool metres = false;
  bool implausible = false;  // no image, or larger than kMaxSide a side
};

// The largest side read, as the renderer's (render/ellipse_renderer.hpp).
constexpr png_uint_32 kMaxSide = 16384;

// Reads header, pixels and text in one pass. The rows go into `pixels` as
// they decode, so that a damaged file whose header claims a huge image holds
// memory only for the rows it really has. (`pixels` is the caller's: libpng
// leaves by longjmp, past this frame's destructors.)
bool decode(std::FILE* file, std::vector<std::uint8_t>& pixels, Metadata& text, Decoded& d, ErrorSink& sink) {
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &sink, on_error, on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  png_infop end = png ? png_create_info_struct(png) : nullptr;
  if (!end) {
    png_destroy_read_struct(&png, &info, nullptr);
    std::snprintf(sink.message, sizeof sink.message, "out of memory");
    return false;
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, &end);
    return false;
  }
  png_init_io(png, file);
  png_set_sig_bytes(png, 8);
  // Bounds on what a damaged or hostile file makes libpng allocate: our
  // metadata is a few dozen short tEXt chunks (Debian's libpng sets no limit:
  // the fuzzer's tEXt chunks declaring gigabytes were allocated as declared).
  png_set_user_limits(png, kMaxSide, kMaxSide);
  png_set_chunk_cache_max(png, 256);
  png_set_chunk_malloc_max(png, 1 << 20);
  // Missing image data is an error, not rows of zeros as libpng's "benign"
  // default has it: a cut file is refused, not read as a picture.
  png_set_benign_errors(png, 0);
  png_read_info(png, info);
  png_set_expand(png);
  png_set_strip_16(png);
  png_set_strip_alpha(png);
  png_set_gray_to_rgb(png);
  png_read_update_info(png, info);
  d.width = png_get_image_width(png, info);
  d.height = png_get_image_height(png, info);
  if (d.width == 0 || d.height == 0 || d.width > kMaxSide || d.height > kMaxSide) {
    d.implausible = true;
    png_destroy_read_struct(&png, &info, &end);
    return false;
  }
  const std::size_t row = static_cast<std::size_t>(d.width) * 3;
  for (png_uint_32 y = 0; y < d.height; ++y) {
    pixels.resize(pixels.size() + row);
    png_read_row(png, pixels.data() + pixels.size() - row, nullptr);
  }
  png_read_end(png, end);
  for (png_infop i : {info, end}) {
    png_textp chunks = nullptr;
    const int n = png_get_text(png, i, &chunks, nullptr);
    for (int k = 0; k < n; ++k) text.emplace_back(chunks[k].key, chunks[k].text);
  }
  png_uint_32 ry = 0;
  int unit = 0;
  if (png_get_pHYs(png, info, &d.ppm, &ry, &unit)) d.metres = unit == PNG_RESOLUTION_METER;
  png_destroy_read_struct(&png, &info, &end);
  return true;
}

}  // namespace

PngFile read_png(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error("cannot open " + path);
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw std::runtime_error(path + ": not a PNG file");
  ErrorSink sink;
  Decoded d;
  PngFile out;
  std::vector<std::uint8_t> pixels;
  if (!decode(file.get(), pixels, out.text, d, sink)) {
    if (d.implausible)
      throw std::runtime_error(path + ": implausible PNG size (" + std::to_string(d.width) + " x " +
                               std::to_string(d.height) + " px; at most " + std::to_string(kMaxSide) + " a side)");
    throw std::runtime_error(path + ": corrupt PNG (" + sink.message + ")");
  }
  out.image.width = static_cast<int>(d.width);
  out.image.height = static_cast<int>(d.height);
  out.image.rgb = std::move(pixels);
  if (d.metres) out.dpi = static_cast<int>(std::lround(d.ppm * 0.0254));
  return out;
}

}  // namespace ovaldem::render
