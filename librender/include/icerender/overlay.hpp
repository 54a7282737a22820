// Overlays drawn on the read-back image: anti-aliased text (icerender/text.hpp),
// the colour bar in a strip of its own at the right of the image or the
// fragment legend in one along the bottom, the time header in one along the
// top (outside the scene, so they hide no ice), the F-L inset with a
// marker at the current L, and the time / L header. Every size is in points
// at the output resolution, so a figure keeps its proportions at any DPI.
#pragma once
#include <string>

#include "icerender/colour.hpp"
#include "icerender/image.hpp"
#include "icerender/scene.hpp"

namespace ice::render {

struct OverlayStyle {
  double dpi = 96.0;     // output resolution [dots per inch]
  double font_pt = 9.0;  // text size [pt]
  double px(double points) const { return points * dpi / 72.0; }
  double em() const { return px(font_pt); }  // text em size [px]
  int line() const;                          // line width [px], about 0.75 pt and at least 1
};

struct Rect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // [x0, x1) x [y0, y1)
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb colour, float alpha = 1.0f);
void draw_line(Image& img, double x0, double y0, double x1, double y1, Rgb colour, int thickness = 1);
// Text through default_font() at the style's size, top of the line at y.
int draw_text(Image& img, int x, int y, const std::string& text, const OverlayStyle& style, Rgb colour);
int text_width(const std::string& text, const OverlayStyle& style);

// The legend strip of a width x height image: at the right, the colour bar
// with its label and ticks (lo, middle, hi); along the bottom for the
// fragment field, the intact sheet / broken fragments legend.
Rect legend_rect(int width, int height, const OverlayStyle& style, ColourField field, Range range);
// The rest of the image, where the scene is drawn (origin at the top left).
Rect scene_rect(int width, int height, const OverlayStyle& style, ColourField field, Range range);
// Draws the colour bar or the fragment legend into its strip (on white).
void draw_legend(Image& img, const OverlayStyle& style, ColourField field, Range range);
// F-L inset in the lower right of `scene` (the part of the image the scene
// is drawn in), at least 130 x 75 pt (at most 60 % x 50 % of the scene):
// the record up to the end, the part up to L bold, a marker at L.
void draw_load_inset(Image& img, const OverlayStyle& style, const Rect& scene, const LoadCurve& curve,
                     double current_length);
// The header: "t = 12.30 s   L = 0.615 m" and optional extra text (e.g.
// "peak event 2") on one line in a strip along the top of the image, above
// the scene; header_height is that strip's height [px].
int header_height(const OverlayStyle& style);
void draw_time_label(Image& img, const OverlayStyle& style, double time, double pushed_length,
                     const std::string& extra = "");

}  // namespace ice::render
