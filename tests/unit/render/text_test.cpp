// Text through FreeType in DejaVu Sans: a missing font is one clear error,
// sizes follow points and DPI, glyphs are anti-aliased, and the pixels are
// the same on every run (tests/data/render/text_9pt_300dpi.png, compared
// byte for byte: FreeType and the font come from Debian, no GPU involved).
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "icerender/overlay.hpp"
#include "icerender/text.hpp"

using namespace ice;
using namespace ice::render;

TEST_CASE("a missing font file is one error naming it and the package", "[render]") {
  CHECK_THROWS_WITH(Font("/nonexistent/DejaVuSans.ttf"),
                    "cannot load the font '/nonexistent/DejaVuSans.ttf' for icerender's text (apt-get install fonts-dejavu-core)");
}

TEST_CASE("text sizes are points at the output DPI and scale with it", "[render]") {
  CHECK(points_to_pixels(9.0, 300.0) == 37.5);
  CHECK(points_to_pixels(72.0, 96.0) == 96.0);
  const Font& f = default_font();
  const std::string s = "t = 12.50 s   L = 0.625 m";
  const int w96 = f.width(s, points_to_pixels(9, 96)), w300 = f.width(s, points_to_pixels(9, 300));
  // Unhinted advances: the width is linear in the size (within rounding up).
  CHECK(std::abs(w300 - w96 * 300.0 / 96.0) <= 300.0 / 96.0 + 1);
  // DejaVu Sans: ascender 1901 and descender 483 of 2048 font units, rounded up.
  CHECK(f.ascent(100.0) == 93);
  CHECK(f.descent(100.0) == 24);
  // UTF-8: the degree sign is one glyph, narrower than the two bytes drawn as two.
  CHECK(f.width("50\u00b0", 20) < f.width("50oo", 20));
}

TEST_CASE("text is anti-aliased and reproducible to the byte", "[render]") {
  OverlayStyle style;
  style.dpi = 300;
  style.font_pt = 9;
  const std::string s = "speed [m/s]  \u22120.25  t = 12.50 s";
  Image img(text_width(s, style) + 8, default_font().line_height(style.em()) + 8);
  draw_text(img, 4, 4, s, style, Rgb{0, 0, 0});
  int dark = 0, grey = 0;
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    dark += img.rgba[i] < 40;
    grey += img.rgba[i] >= 40 && img.rgba[i] < 215;
  }
  CHECK(dark > 500);
  CHECK(grey > 300);  // edge coverage, not a 1-bit font
  const std::string ref = std::string(ICE_SOURCE_DIR) + "/tests/data/render/text_9pt_300dpi.png";
  if (std::getenv("ICE_UPDATE_GOLDEN")) write_png(ref, img, style.dpi);
  REQUIRE(std::filesystem::exists(ref));
  const Image golden = read_png(ref);
  const ImageDiff d = compare(img, golden);
  CHECK(d.max_abs == 0);
}
