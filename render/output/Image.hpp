#pragma once
/// An RGB picture, 8 bits a channel, rows top-down (the order of PNG and video).
#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

namespace velos::render {

using Rgb = std::array<std::uint8_t, 3>;

struct Image {
  int width{0}, height{0};
  std::vector<std::uint8_t> rgb;  ///< width * height * 3

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3, 0) {}

  [[nodiscard]] Rgb at(int x, int y) const {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
  /// Blends `c` over the pixel with opacity `alpha` (0..1); outside the picture does nothing.
  void blend(int x, int y, Rgb c, double alpha) {
    if (x < 0 || y < 0 || x >= width || y >= height) return;
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
    for (int k = 0; k < 3; ++k)
      rgb[i + k] = static_cast<std::uint8_t>(rgb[i + k] + alpha * (c[k] - rgb[i + k]) + 0.5);
  }
  /// A rectangle [x0, x1) x [y0, y1) blended with `c` at `alpha`, clipped to the picture.
  void fill(int x0, int y0, int x1, int y1, Rgb c, double alpha);
};

/// The picture of an RGBA buffer whose rows are bottom-up (GL's order).
Image from_gl_rgba(const std::uint8_t* rgba, int width, int height);

/// Writes `image` as an 8-bit RGB PNG (libpng). Throws std::runtime_error naming the file.
void write_png(const Image& image, const std::filesystem::path& file);
/// Reads an 8-bit RGB or RGBA PNG (alpha dropped). Throws std::runtime_error naming the file.
Image read_png(const std::filesystem::path& file);

}  // namespace velos::render
