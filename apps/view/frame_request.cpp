// SPDX-License-Identifier: MIT
#include "apps/view/frame_request.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <set>
#include <vector>

namespace ovaldem::view {

namespace {

class Reader {
 public:
  Reader(const QueryParams& params, std::set<std::string> allowed) : params_(params) {
    for (const auto& [key, value] : params) {
      if (!allowed.count(key)) throw BadRequest("unknown parameter '" + printable(key) + "'");
      if (params.count(key) > 1) throw BadRequest("parameter '" + key + "' given more than once");
      if (value.size() > 64) throw BadRequest("parameter '" + key + "' is too long");
    }
  }

  bool has(const std::string& key) const { return params_.count(key) == 1; }

  long integer(const std::string& key, long lo, long hi) const {
    const std::string& text = value(key);
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || errno == ERANGE || v < lo || v > hi)
      throw BadRequest(key + "=" + printable(text) + ": expected a whole number in " + std::to_string(lo) + ".." +
                       std::to_string(hi));
    return v;
  }
  long integer(const std::string& key, long lo, long hi, long fallback) const {
    return has(key) ? integer(key, lo, hi) : fallback;
  }

  double real(const std::string& key, double lo, double hi) const {
    const std::string& text = value(key);
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi)
      throw BadRequest(key + "=" + printable(text) + ": expected a number in " + format(lo) + ".." + format(hi));
    return v;
  }

  bool flag(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    const std::string& text = value(key);
    if (text == "1") return true;
    if (text == "0") return false;
    throw BadRequest(key + "=" + printable(text) + ": expected 0 or 1");
  }

  std::string choice(const std::string& key, const std::vector<std::string>& options,
                     const std::string& fallback) const {
    if (!has(key)) return fallback;
    const std::string& text = value(key);
    for (const std::string& o : options)
      if (text == o) return text;
    std::string list;
    for (const std::string& o : options) list += (list.empty() ? "" : ", ") + o;
    throw BadRequest(key + "=" + printable(text) + ": expected one of " + list);
  }

  // A client's name for itself: letters, digits, '-' and '_' (at most 64, as every value).
  const std::string& name(const std::string& key) const {
    const std::string& text = value(key);
    const bool fine = !text.empty() && std::all_of(text.begin(), text.end(), [](char ch) {
      return std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_';
    });
    if (!fine) throw BadRequest(key + "=" + printable(text) + ": expected letters, digits, '-' or '_'");
    return text;
  }

  const std::string& value(const std::string& key) const {
    const auto it = params_.find(key);
    if (it == params_.end()) throw BadRequest("parameter '" + key + "' is missing");
    return it->second;
  }

 private:
  // Echo client text only as printable ASCII (it goes into a reply).
  static std::string printable(const std::string& text) {
    std::string out;
    for (char ch : text.substr(0, 64)) out += (ch >= 32 && ch < 127) ? ch : '?';
    return out;
  }
  static std::string format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  const QueryParams& params_;
};

ViewOptions view_options(const Reader& r) {
  ViewOptions v;
  render::FigureOptions& f = v.figure;
  f.quantity = render::parse_quantity(r.choice("color", render::quantity_keys(), "ux"));
  f.colormap = r.choice("cmap", {"viridis", "coolwarm", "grey"}, "viridis");
  if (r.has("lo") != r.has("hi")) throw BadRequest("give both lo and hi for a fixed colour range, or neither");
  if (r.has("lo")) {
    const double lo = r.real("lo", -1e9, 1e9), hi = r.real("hi", -1e9, 1e9);
    if (!(hi > lo)) throw BadRequest("colour range: lo must be below hi");
    f.range = std::pair{lo, hi};
  }
  if (r.has("window")) v.window = r.real("window", 1e-4, 1.0);
  f.outline = r.flag("outline", true);
  f.arrows = r.flag("arrows", false);
  f.forces = r.flag("forces", false);
  v.panel = r.flag("panel", false);
  v.band = r.flag("band", false);
  f.zoom = r.has("zoom") ? r.real("zoom", 1.0, render::kMaxZoom) : 1.0;
  if (r.has("cx") != r.has("cy")) throw BadRequest("give both cx and cy for the zoom centre, or neither");
  if (r.has("cx")) f.centre = std::pair{1e-3 * r.real("cx", -1e6, 1e6), 1e-3 * r.real("cy", -1e6, 1e6)};
  return v;
}

}  // namespace

FrameRequest parse_frame_request(FrameRequest::Kind kind, const QueryParams& params, std::size_t frames) {
  std::set<std::string> keys{"color",  "cmap",  "window", "lo",   "hi", "outline", "arrows",
                             "forces", "panel", "band",   "zoom", "cx", "cy",      "width"};
  switch (kind) {
    case FrameRequest::Kind::kFrame:
      keys.insert({"index", "height", "client"});
      break;
    case FrameRequest::Kind::kFigure:
      keys.insert({"index", "dpi"});
      break;
    case FrameRequest::Kind::kMovie:
      keys.insert("fps");
      break;
  }
  const Reader r(params, keys);
  FrameRequest q;
  q.kind = kind;
  q.view = view_options(r);
  if (kind != FrameRequest::Kind::kMovie) {
    if (frames == 0) throw BadRequest("there are no frames yet");
    q.index = static_cast<std::size_t>(r.integer("index", 0, static_cast<long>(frames) - 1));
  }
  switch (kind) {
    case FrameRequest::Kind::kFrame:
      q.box_width = static_cast<int>(r.integer("width", 200, kMaxFrameSide));
      q.box_height = static_cast<int>(r.integer("height", 100, kMaxFrameSide));
      if (r.has("client")) q.client = r.name("client");
      break;
    case FrameRequest::Kind::kFigure:
      q.view.figure.width = static_cast<int>(r.integer("width", 200, kMaxFrameSide));
      q.view.figure.dpi = static_cast<int>(r.integer("dpi", 1, 10000, 300));
      break;
    case FrameRequest::Kind::kMovie:
      q.view.figure.width = static_cast<int>(r.integer("width", 200, kMaxMovieWidth));
      q.fps = static_cast<int>(r.integer("fps", 1, 60, 30));
      break;
  }
  return q;
}

}  // namespace ovaldem::view
