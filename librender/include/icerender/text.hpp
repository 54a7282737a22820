// Anti-aliased text through FreeType in DejaVu Sans (Debian's
// fonts-dejavu-core), sized in points for an output resolution: a size of
// `pt` points is pt * dpi / 72 pixels to the em. Strings are UTF-8 (so
// "°", "−" and "μ" work); a character the font lacks draws as its
// missing-glyph box.
#pragma once
#include <memory>
#include <string>

#include "icerender/colour.hpp"
#include "icerender/image.hpp"

namespace ice::render {

inline constexpr const char* default_font_path = "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf";

// Pixels for a length in points (1/72 inch) at `dpi` dots per inch.
inline double points_to_pixels(double points, double dpi) { return points * dpi / 72.0; }

class Font {
 public:
  // ice::Error naming the file (and the package) if it cannot be loaded.
  explicit Font(const std::string& path = default_font_path);
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // Advance width of `text` at an em size of `em_px` pixels, rounded up.
  int width(const std::string& text, double em_px) const;
  // Distances above and below the baseline of one line [px].
  int ascent(double em_px) const;
  int descent(double em_px) const;
  int line_height(double em_px) const { return ascent(em_px) + descent(em_px); }
  // Draws `text` with the top of its line at y (the baseline at y +
  // ascent); returns the width drawn.
  int draw(Image& img, int x, int y, const std::string& text, double em_px, Rgb colour) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// DejaVu Sans from default_font_path, loaded on first use.
const Font& default_font();

}  // namespace ice::render
