#include "icerender/text.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H
#include FT_OUTLINE_H

#include <algorithm>
#include <cmath>
#include <mutex>
#include <vector>

#include "ice/types.hpp"

namespace ice::render {

namespace {
// UTF-8 to code points; a malformed byte becomes U+FFFD.
std::vector<char32_t> code_points(const std::string& s) {
  std::vector<char32_t> out;
  for (size_t i = 0; i < s.size();) {
    const unsigned char c = static_cast<unsigned char>(s[i]);
    int n = c < 0x80 ? 0 : (c >> 5) == 0x6 ? 1 : (c >> 4) == 0xE ? 2 : (c >> 3) == 0x1E ? 3 : -1;
    if (n < 0 || i + n >= s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = n == 0 ? c : c & (0x3F >> n);
    bool ok = true;
    for (int k = 1; k <= n; ++k) {
      const unsigned char d = static_cast<unsigned char>(s[i + k]);
      ok &= (d >> 6) == 0x2;
      cp = (cp << 6) | (d & 0x3F);
    }
    out.push_back(ok ? cp : 0xFFFD);
    i += ok ? n + 1 : 1;
  }
  return out;
}

// 26.6 fixed point.
long to_26_6(double px) { return std::lround(px * 64.0); }
}  // namespace

// Unhinted outlines placed at fractional pen positions: glyph shapes and
// spacing scale exactly with the size, and the result depends only on
// FreeType and the font file (both from Debian).
struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  std::mutex mutex;  // FreeType faces are not thread-safe
  long size_26_6 = -1;

  void set_size(double em_px) {
    long s = to_26_6(std::max(em_px, 1.0));
    if (s == size_26_6) return;
    if (FT_Set_Char_Size(face, s, 0, 72, 72)) throw Error("FreeType cannot set a text size of " + std::to_string(em_px) + " px");
    size_26_6 = s;
  }
  // Loads a glyph's outline; returns its advance in 26.6.
  long load(char32_t cp) {
    if (FT_Load_Char(face, cp, FT_LOAD_NO_HINTING | FT_LOAD_NO_BITMAP)) FT_Load_Glyph(face, 0, FT_LOAD_NO_HINTING);
    return face->glyph->advance.x;
  }
};

Font::Font(const std::string& path) : impl_(new Impl) {
  if (FT_Init_FreeType(&impl_->library)) throw Error("FreeType cannot start");
  if (FT_New_Face(impl_->library, path.c_str(), 0, &impl_->face)) {
    FT_Done_FreeType(impl_->library);
    throw Error("cannot load the font '" + path + "' for icerender's text (apt-get install fonts-dejavu-core)");
  }
}

Font::~Font() {
  FT_Done_Face(impl_->face);
  FT_Done_FreeType(impl_->library);
}

int Font::width(const std::string& text, double em_px) const {
  std::lock_guard lock(impl_->mutex);
  impl_->set_size(em_px);
  long pen = 0;
  for (char32_t cp : code_points(text)) pen += impl_->load(cp);
  return static_cast<int>((pen + 63) / 64);
}

int Font::ascent(double em_px) const {
  std::lock_guard lock(impl_->mutex);
  return static_cast<int>(std::ceil(em_px * impl_->face->ascender / impl_->face->units_per_EM));
}

int Font::descent(double em_px) const {
  std::lock_guard lock(impl_->mutex);
  return static_cast<int>(std::ceil(-em_px * impl_->face->descender / impl_->face->units_per_EM));
}

int Font::draw(Image& img, int x, int y, const std::string& text, double em_px, Rgb colour) const {
  const int baseline = y + ascent(em_px);
  std::lock_guard lock(impl_->mutex);
  impl_->set_size(em_px);
  const float ink[3] = {colour.r * 255.0f, colour.g * 255.0f, colour.b * 255.0f};
  long pen = 0;  // 26.6, from x
  for (char32_t cp : code_points(text)) {
    const long advance = impl_->load(cp);
    FT_GlyphSlot g = impl_->face->glyph;
    FT_Outline_Translate(&g->outline, pen & 63, 0);
    if (FT_Render_Glyph(g, FT_RENDER_MODE_NORMAL) == 0) {
      const FT_Bitmap& b = g->bitmap;
      const int x0 = x + static_cast<int>(pen >> 6) + g->bitmap_left, y0 = baseline - g->bitmap_top;
      for (unsigned row = 0; row < b.rows; ++row)
        for (unsigned col = 0; col < b.width; ++col) {
          const int px = x0 + static_cast<int>(col), py = y0 + static_cast<int>(row);
          const int cover = b.buffer[row * b.pitch + col];
          if (cover == 0 || px < 0 || py < 0 || px >= img.width || py >= img.height) continue;
          std::uint8_t* p = img.at(px, py);
          const float a = cover / 255.0f;
          for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(a * ink[k] + (1 - a) * p[k]));
        }
    }
    pen += advance;
  }
  return static_cast<int>((pen + 63) / 64);
}

const Font& default_font() {
  static const Font font;
  return font;
}

}  // namespace ice::render
