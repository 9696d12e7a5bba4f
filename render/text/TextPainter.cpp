#include "render/text/TextPainter.hpp"

#include <stdexcept>

#include <ft2build.h>
#include FT_FREETYPE_H

namespace velos::render {

namespace {

/// The code points of a UTF-8 string; anything malformed or beyond Latin-1 becomes '?', which the
/// font always has.
std::vector<char32_t> decode(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c < 0x80) {
      out.push_back(c);
      ++i;
    } else if ((c & 0xE0) == 0xC0 && i + 1 < s.size()) {
      const char32_t cp = ((c & 0x1Fu) << 6) | (static_cast<unsigned char>(s[i + 1]) & 0x3Fu);
      out.push_back(cp < 0x100 ? cp : U'?');
      i += 2;
    } else {
      out.push_back(U'?');
      ++i;
      while (i < s.size() && (static_cast<unsigned char>(s[i]) & 0xC0) == 0x80) ++i;
    }
  }
  return out;
}

}  // namespace

TextPainter::TextPainter(int pixel_height, const std::filesystem::path& font) {
  FT_Library lib = nullptr;
  if (FT_Init_FreeType(&lib)) throw std::runtime_error("FreeType could not start");
  library_ = lib;
  FT_Face face = nullptr;
  if (FT_New_Face(lib, font.c_str(), 0, &face)) {
    FT_Done_FreeType(lib);
    throw std::runtime_error("cannot open the font " + font.string() + " (Debian package fonts-dejavu-core)");
  }
  face_ = face;
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixel_height));
  line_height_ = static_cast<int>(face->size->metrics.height >> 6);
  ascender_ = static_cast<int>(face->size->metrics.ascender >> 6);
}

TextPainter::~TextPainter() {
  if (face_) FT_Done_Face(static_cast<FT_Face>(face_));
  if (library_) FT_Done_FreeType(static_cast<FT_Library>(library_));
}

const TextPainter::Glyph& TextPainter::glyph(char32_t c) {
  auto it = glyphs_.find(c);
  if (it != glyphs_.end()) return it->second;
  auto face = static_cast<FT_Face>(face_);
  Glyph g;
  if (FT_Load_Char(face, c, FT_LOAD_RENDER) == 0) {
    const FT_Bitmap& bm = face->glyph->bitmap;
    g.left = face->glyph->bitmap_left;
    g.top = face->glyph->bitmap_top;
    g.width = static_cast<int>(bm.width);
    g.rows = static_cast<int>(bm.rows);
    g.advance = static_cast<int>(face->glyph->advance.x >> 6);
    g.coverage.resize(static_cast<std::size_t>(g.width) * static_cast<std::size_t>(g.rows));
    for (int y = 0; y < g.rows; ++y)
      for (int x = 0; x < g.width; ++x)
        g.coverage[static_cast<std::size_t>(y * g.width + x)] = bm.buffer[y * bm.pitch + x];
  }
  return glyphs_.emplace(c, std::move(g)).first->second;
}

int TextPainter::width(const std::string& text) {
  int w = 0;
  for (char32_t c : decode(text)) w += glyph(c).advance;
  return w;
}

void TextPainter::draw(Image& image, int x, int y, const std::string& text, Rgb colour) {
  for (char32_t c : decode(text)) {
    const Glyph& g = glyph(c);
    for (int r = 0; r < g.rows; ++r)
      for (int k = 0; k < g.width; ++k) {
        const std::uint8_t a = g.coverage[static_cast<std::size_t>(r * g.width + k)];
        if (a) image.blend(x + g.left + k, y - g.top + r, colour, a / 255.0);
      }
    x += g.advance;
  }
}

}  // namespace velos::render
