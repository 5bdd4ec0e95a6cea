#include "flock2/render/offscreen_context.hpp"

#include <GL/osmesa.h>

#include "flock2/render/image.hpp"

namespace flock2 {

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  checkImageSize(width, height);
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_) {
    throw RenderError(
        "OSMesa could not create a GL 3.3 core context (is libosmesa6 installed? "
        "run tools/setup.sh)");
  }
  buffer_.resize(std::size_t(width) * height * 4);
  makeCurrent();
}

OffscreenContext::~OffscreenContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OffscreenContext::makeCurrent() {
  if (!OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), buffer_.data(), GL_UNSIGNED_BYTE,
                         width_, height_)) {
    throw RenderError("OSMesa could not make its context current");
  }
}

}  // namespace flock2
