// SPDX-License-Identifier: MIT
#include "render/gl_context.hpp"

#include <stdexcept>
#include <vector>

#define GL_GLEXT_PROTOTYPES 1
#include <GL/osmesa.h>  // (brings GL/gl.h, which GL/glext.h needs before it)

#include <GL/glext.h>

namespace ovaldem::render {

struct GlContext::Impl {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> buffer = std::vector<unsigned char>(4 * 4 * 4);  // drawing goes to FBOs
};

GlContext::GlContext() : impl_(std::make_unique<Impl>()) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_STENCIL_BITS,
                         0,
                         OSMESA_ACCUM_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  impl_->context = OSMesaCreateContextAttribs(attribs, nullptr);
  if (!impl_->context) throw std::runtime_error("OSMesa: cannot create an OpenGL 3.3 core context");
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, 4, 4)) {
    OSMesaDestroyContext(impl_->context);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
  if (!glGetString(GL_VERSION)) {  // the symptom of libGL linked beside libOSMesa
    OSMesaDestroyContext(impl_->context);
    throw std::runtime_error("OSMesa: glGetString returned NULL (is libGL linked too?)");
  }
}

GlContext::~GlContext() {
  if (impl_ && impl_->context) OSMesaDestroyContext(impl_->context);
}

std::string GlContext::renderer() const { return reinterpret_cast<const char*>(glGetString(GL_RENDERER)); }

}  // namespace ovaldem::render
