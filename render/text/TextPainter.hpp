#pragma once
/// Text drawn into a picture with FreeType, from a TrueType font of Debian's (DejaVu Sans, the
/// package fonts-dejavu-core). Glyphs are rasterised once and cached.
#include <array>
#include <filesystem>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/output/Image.hpp"

namespace velos::render {

/// DejaVu Sans as Debian installs it (fonts-dejavu-core).
inline constexpr const char* kDefaultFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

class TextPainter {
 public:
  /// `pixel_height`: the font's em size in pixels. Throws std::runtime_error naming the font file
  /// if FreeType cannot open it.
  explicit TextPainter(int pixel_height, const std::filesystem::path& font = kDefaultFont);
  ~TextPainter();
  TextPainter(const TextPainter&) = delete;
  TextPainter& operator=(const TextPainter&) = delete;

  /// Width in pixels of `text` (UTF-8; characters outside Latin-1 are drawn as '?').
  [[nodiscard]] int width(const std::string& text);
  /// Distance from one baseline to the next, pixels.
  [[nodiscard]] int line_height() const { return line_height_; }
  /// Height above the baseline, pixels.
  [[nodiscard]] int ascender() const { return ascender_; }
  /// Draws `text` with its baseline's left end at (x, y), blending `colour` by the glyphs' coverage.
  void draw(Image& image, int x, int y, const std::string& text, Rgb colour);

 private:
  struct Glyph {
    int left{0}, top{0}, width{0}, rows{0}, advance{0};
    std::vector<std::uint8_t> coverage;
  };
  const Glyph& glyph(char32_t c);

  void* library_{nullptr};
  void* face_{nullptr};
  int line_height_{0}, ascender_{0};
  std::unordered_map<char32_t, Glyph> glyphs_;
};

}  // namespace velos::render
