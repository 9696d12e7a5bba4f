#pragma once
/// The one place that chooses the GL context: OSMesa (llvmpipe), rendering into memory with no
/// display and no GPU. Everything else draws with plain GL 3.3 core and reads `pixels()`.
#include <cstdint>
#include <string>
#include <vector>

struct osmesa_context;

namespace velos::render {

class OffscreenContext {
 public:
  /// A GL 3.3 core context drawing into a `width` x `height` RGBA buffer with a 24-bit depth
  /// buffer, made current on this thread. Throws std::runtime_error if OSMesa cannot make one.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  /// Waits for every GL command, so that pixels() holds the finished frame.
  void finish();
  /// The colour buffer, RGBA, rows bottom-up (GL's order).
  [[nodiscard]] const std::uint8_t* pixels() const { return buffer_.data(); }
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  /// GL_RENDERER and GL_VERSION, for logs and docs/performance.md.
  [[nodiscard]] std::string renderer() const;
  [[nodiscard]] std::string version() const;

 private:
  osmesa_context* context_{nullptr};
  std::vector<std::uint8_t> buffer_;
  int width_, height_;
};

}  // namespace velos::render
