// SPDX-License-Identifier: MIT
#pragma once
// A test suite whose tests share one off-screen GL context and ellipse
// renderer (made once for the suite: an OSMesa context is not free).

#include <gtest/gtest.h>

#include "render/ellipse_renderer.hpp"
#include "render/gl_context.hpp"

namespace ovaldem::test {

class GlSuite : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    gl_ = new render::GlContext;
    renderer_ = new render::EllipseRenderer(*gl_);
  }
  static void TearDownTestSuite() {
    delete renderer_;
    delete gl_;
    renderer_ = nullptr;
    gl_ = nullptr;
  }
  inline static render::GlContext* gl_ = nullptr;
  inline static render::EllipseRenderer* renderer_ = nullptr;
};

}  // namespace ovaldem::test
