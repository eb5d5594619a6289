// SPDX-License-Identifier: MIT
#pragma once
// The off-screen OpenGL context: OSMesa (llvmpipe), core profile 3.3+.
// Kept in this one small file so that surfaceless EGL can replace it when
// OSMesa goes (Mesa 25.1 removed it upstream).

#include <memory>
#include <string>

namespace ovaldem::render {

class GlContext {
 public:
  // Creates and makes current a core-profile context. Throws
  // std::runtime_error when none can be had.
  GlContext();
  ~GlContext();
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ovaldem::render
