#include "render/gl/OffscreenContext.hpp"

#include <malloc.h>
#include <stdexcept>

#include "render/gl/Gl.hpp"

namespace velos::render {

namespace {

/// llvmpipe allocates and frees its vertex and bin buffers of a crowd's size every frame, and so
/// does a renderer its frame's picture: glibc serves blocks that large with mmap and returns them
/// at free, so every frame paid for its pages again (a fifth of a 10,000-body frame was page
/// faults; how much depended on which sizes had been freed before, as glibc's threshold adapts).
/// Keep them on the heap instead. Process-wide, set once; it only changes where memory comes from.
void keep_frame_buffers_on_the_heap() {
  static const bool done = [] {
    mallopt(M_MMAP_THRESHOLD, 32 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 256 * 1024 * 1024);
    return true;
  }();
  (void)done;
}

}  // namespace

OffscreenContext::OffscreenContext(int width, int height) : width_(width), height_(height) {
  if (width < 16 || height < 16 || width > 8192 || height > 8192)
    throw std::invalid_argument("frame size " + std::to_string(width) + "x" + std::to_string(height) + " is outside 16..8192");
  keep_frame_buffers_on_the_heap();
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_) throw std::runtime_error("OSMesa could not create a GL 3.3 core context (is libosmesa6 installed?)");
  buffer_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(context_);
    throw std::runtime_error("OSMesa could not make its context current");
  }
  // OSMesa's default is y-up rows, GL's order; pixels() documents it.
  OSMesaPixelStore(OSMESA_Y_UP, 1);
}

OffscreenContext::~OffscreenContext() {
  if (context_) OSMesaDestroyContext(context_);
}

void OffscreenContext::finish() { glFinish(); }

std::string OffscreenContext::renderer() const {
  const auto* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

std::string OffscreenContext::version() const {
  const auto* s = glGetString(GL_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

}  // namespace velos::render
