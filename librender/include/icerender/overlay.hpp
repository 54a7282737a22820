// Overlays drawn on the read-back image: text in a built-in 5x7 bitmap font,
// the colour bar, and the F-L inset with a marker at the current L.
#pragma once
#include <string>

#include "icerender/colour.hpp"
#include "icerender/image.hpp"
#include "icerender/scene.hpp"

namespace ice::render {

// Text at (x, y) = top-left, each font pixel drawn as scale x scale; ASCII
// 32..126 (others drawn as '?'). Returns the width in pixels.
int draw_text(Image& img, int x, int y, const std::string& text, int scale, Rgb colour);
int text_width(const std::string& text, int scale);
void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb colour, float alpha = 1.0f);
void draw_line(Image& img, double x0, double y0, double x1, double y1, Rgb colour, int thickness = 1);

// Vertical colour bar at the right edge with ticks at lo, middle, hi and the
// field label, on an opaque panel; colour_bar_rect is that panel.
struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
};
Rect colour_bar_rect(const Image& img, ColourField field, Range range);
void draw_colour_bar(Image& img, ColourField field, Range range);
// Legend for the fragment view: intact sheet / broken fragments swatches.
void draw_fragment_legend(Image& img);
// F-L inset in the lower-right (or given) box: the record up to the end, the
// part up to L bold, a marker at L.
void draw_load_inset(Image& img, const LoadCurve& curve, double current_length);
// "t = 12.30 s   L = 0.615 m" at the top-left, and an optional second line.
void draw_time_label(Image& img, double time, double pushed_length, const std::string& extra = "");

}  // namespace ice::render
