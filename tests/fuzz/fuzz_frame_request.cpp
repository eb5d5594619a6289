// SPDX-License-Identifier: MIT
// The viewer's request parser (apps/view/frame_request) on arbitrary query
// strings, split as cpp-httplib splits them; the first byte picks the
// endpoint and the number of frames the viewer has.
#include <httplib.h>

#include <stdexcept>

#include "apps/view/frame_request.hpp"
#include "tests/fuzz/fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  using ovaldem::view::FrameRequest;
  const FrameRequest::Kind kinds[] = {FrameRequest::Kind::kFrame, FrameRequest::Kind::kFigure,
                                      FrameRequest::Kind::kMovie};
  const FrameRequest::Kind kind = kinds[data[0] % 3];
  const std::size_t frames = data[0] / 3;
  httplib::Params params;
  httplib::detail::parse_query_text(std::string(ovaldem::fuzz::bytes(data + 1, size - 1)), params);
  try {
    ovaldem::view::parse_frame_request(kind, params, frames);
  } catch (const ovaldem::view::BadRequest&) {
  }
  return 0;
}
