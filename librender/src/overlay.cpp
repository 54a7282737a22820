#include "icerender/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "icerender/text.hpp"

namespace ice::render {

namespace {
void blend(Image& img, int x, int y, Rgb c, float a) {
  if (x < 0 || y < 0 || x >= img.width || y >= img.height) return;
  std::uint8_t* p = img.at(x, y);
  const float v[3] = {c.r, c.g, c.b};
  for (int k = 0; k < 3; ++k) {
    float dst = p[k] / 255.0f;
    float out = a * v[k] + (1 - a) * dst;
    p[k] = static_cast<std::uint8_t>(std::lround(std::clamp(out, 0.0f, 1.0f) * 255.0f));
  }
}

// Tick and axis numbers; a true minus sign (U+2212) for negatives.
std::string number(double v) {
  char buf[32];
  if (v != 0 && (std::abs(v) < 1e-3 || std::abs(v) >= 1e5)) std::snprintf(buf, sizeof buf, "%.2e", std::abs(v));
  else if (std::abs(v) >= 1e3) std::snprintf(buf, sizeof buf, "%.0f", std::abs(v));  // (%.3g would give 2.53e+03)
  else std::snprintf(buf, sizeof buf, "%.3g", std::abs(v));
  return (v < 0 && std::string(buf) != "0" ? "\u2212" : "") + std::string(buf);
}

int round_px(double v) { return static_cast<int>(std::lround(v)); }

constexpr Rgb ink{0.08f, 0.08f, 0.10f};
constexpr Rgb paper{1.0f, 1.0f, 1.0f};
}  // namespace

int OverlayStyle::line() const { return std::max(1, round_px(px(0.75))); }

int text_width(const std::string& text, const OverlayStyle& s) { return default_font().width(text, s.em()); }

int draw_text(Image& img, int x, int y, const std::string& text, const OverlayStyle& s, Rgb colour) {
  return default_font().draw(img, x, y, text, s.em(), colour);
}

void fill_rect(Image& img, int x0, int y0, int x1, int y1, Rgb colour, float alpha) {
  for (int y = std::max(0, y0); y < std::min(img.height, y1); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x1); ++x) blend(img, x, y, colour, alpha);
}

void draw_line(Image& img, double x0, double y0, double x1, double y1, Rgb colour, int thickness) {
  double len = std::hypot(x1 - x0, y1 - y0);
  int steps = std::max(1, static_cast<int>(std::ceil(len * 2)));
  int h = thickness / 2;
  for (int s = 0; s <= steps; ++s) {
    double t = static_cast<double>(s) / steps;
    int x = static_cast<int>(std::lround(x0 + t * (x1 - x0))), y = static_cast<int>(std::lround(y0 + t * (y1 - y0)));
    for (int dy = -h; dy < thickness - h; ++dy)
      for (int dx = -h; dx < thickness - h; ++dx) blend(img, x + dx, y + dy, colour, 1.0f);
  }
}

namespace {
// The legend strip's contents, in pixels: a margin, the bar (or swatches)
// and its text; the field label above the bar.
struct LegendLayout {
  int margin, bar_w, gap, tick_len, size;  // size: the strip's width (right) or height (bottom)
  std::string label, ticks[3];
  std::string rows[2];  // fragment legend
};
LegendLayout legend_layout(const OverlayStyle& s, ColourField field, Range range) {
  LegendLayout b;
  b.margin = round_px(s.px(6));
  b.bar_w = round_px(s.px(8));
  b.gap = round_px(s.px(4));
  b.tick_len = round_px(s.px(3));
  if (field == ColourField::fragment) {
    b.rows[0] = "intact sheet";
    b.rows[1] = "broken fragments";
    b.size = 2 * b.gap + default_font().line_height(s.em());
  } else {
    b.label = field_label(field);
    b.ticks[0] = number(range.hi);
    b.ticks[1] = number(0.5 * (range.lo + range.hi));
    b.ticks[2] = number(range.lo);
    int tick_w = 0;
    for (const auto& t : b.ticks) tick_w = std::max(tick_w, text_width(t, s));
    b.size = 2 * b.margin + std::max(text_width(b.label, s), b.bar_w + b.tick_len + b.gap + tick_w);
  }
  return b;
}

void frame_rect(Image& img, int x0, int y0, int x1, int y1, int lw) {
  fill_rect(img, x0 - lw, y0 - lw, x1 + lw, y0, ink);
  fill_rect(img, x0 - lw, y1, x1 + lw, y1 + lw, ink);
  fill_rect(img, x0 - lw, y0, x0, y1, ink);
  fill_rect(img, x1, y0, x1 + lw, y1, ink);
}
}  // namespace

Rect legend_rect(int width, int height, const OverlayStyle& s, ColourField field, Range range) {
  const int size = legend_layout(s, field, range).size;
  if (field == ColourField::fragment) return {0, height - size, width, height};
  return {width - size, 0, width, height};
}

Rect scene_rect(int width, int height, const OverlayStyle& s, ColourField field, Range range) {
  const Rect l = legend_rect(width, height, s, field, range);
  if (field == ColourField::fragment) return {0, 0, width, l.y0};
  return {0, 0, l.x0, height};
}

void draw_legend(Image& img, const OverlayStyle& s, ColourField field, Range range) {
  const LegendLayout b = legend_layout(s, field, range);
  const Rect strip = legend_rect(img.width, img.height, s, field, range);
  const Font& font = default_font();
  const int lh = font.line_height(s.em()), asc = font.ascent(s.em()), lw = s.line();
  fill_rect(img, strip.x0, strip.y0, strip.x1, strip.y1, paper);
  if (field == ColourField::fragment) {
    // One line: swatch, text, swatch, text; swatches as tall as a capital, framed.
    const int cap = round_px(0.73 * s.em()), y = strip.y0 + b.gap;
    const int sy0 = y + asc - cap, sy1 = y + asc;
    int x = b.margin;
    for (int row = 0; row < 2; ++row) {
      if (row == 0) fill_rect(img, x, sy0, x + b.bar_w, sy1, ice_sheet_colour);
      else
        for (int k = 0; k < 3; ++k)
          fill_rect(img, x + k * b.bar_w / 3, sy0, x + (k + 1) * b.bar_w / 3, sy1, fragment_colour(k * 7 + 1));
      frame_rect(img, x, sy0, x + b.bar_w, sy1, lw);
      x += b.bar_w + b.gap;
      x += draw_text(img, x, y, b.rows[row], s, ink) + 3 * b.gap;
    }
    return;
  }
  const int x0 = strip.x0 + b.margin, top = b.margin;
  draw_text(img, x0, top, b.label, s, ink);
  const int y0 = top + lh + round_px(s.px(6));
  const int bar_h = std::max(16, std::min(img.height / 2, img.height - y0 - b.margin - lh / 2));
  const int y1 = y0 + bar_h, x1 = x0 + b.bar_w;
  for (int y = y0; y < y1; ++y) {
    double t = 1.0 - static_cast<double>(y - y0) / (bar_h - 1);
    fill_rect(img, x0, y, x1, y + 1, field_map(field, t));
  }
  // Frame, outside the bar, and ticks to its right.
  frame_rect(img, x0, y0, x1, y1, lw);
  for (int k = 0; k < 3; ++k) {
    const int y = y0 + k * (bar_h - 1) / 2;
    fill_rect(img, x1, y - lw / 2, x1 + b.tick_len, y - lw / 2 + lw, ink);
    draw_text(img, x1 + b.tick_len + b.gap, y - lh / 2, b.ticks[k], s, ink);
  }
}

void draw_load_inset(Image& img, const OverlayStyle& s, const Rect& scene, const LoadCurve& c, double L) {
  if (c.empty()) return;
  const Font& font = default_font();
  const int lh = font.line_height(s.em()), lw = s.line();
  const int sw = scene.x1 - scene.x0, sh = scene.y1 - scene.y0, margin = round_px(s.px(6));
  const int w = std::min(std::max(sw * 32 / 100, round_px(s.px(130))), sw * 60 / 100);
  const int h = std::min(std::max(sh * 30 / 100, round_px(s.px(75))), sh * 50 / 100);
  const int bx1 = scene.x1 - margin, by1 = scene.y1 - margin, bx0 = bx1 - w, by0 = by1 - h;
  fill_rect(img, bx0, by0, bx1, by1, paper, 0.88f);
  double lmin = *std::min_element(c.pushed_length.begin(), c.pushed_length.end());
  double lmax = *std::max_element(c.pushed_length.begin(), c.pushed_length.end());
  double fmax = std::max(1e-12, *std::max_element(c.force.begin(), c.force.end()));
  double fmin = std::min(0.0, *std::min_element(c.force.begin(), c.force.end()));
  if (!(lmax > lmin)) lmax = lmin + 1e-3;
  const std::string top = number(fmax), left = number(lmin), right = number(lmax);
  // Plot area inside the panel: room for the F label above, the L numbers below.
  const int pad = round_px(s.px(4));
  const int px0 = bx0 + pad + text_width(top, s) + pad, px1 = bx1 - pad;
  const int py0 = by0 + pad + lh, py1 = by1 - pad - lh;
  if (px1 - px0 < 8 || py1 - py0 < 8) return;  // no room at this text size
  auto X = [&](double l) { return px0 + (l - lmin) / (lmax - lmin) * (px1 - px0); };
  auto Y = [&](double f) { return py1 - (f - fmin) / (fmax - fmin) * (py1 - py0); };
  draw_line(img, px0, py0, px0, py1, ink, lw);
  draw_line(img, px0, py1, px1, py1, ink, lw);
  const Rgb past{0.10f, 0.25f, 0.60f}, future{0.70f, 0.72f, 0.76f}, marker{0.85f, 0.12f, 0.10f};
  // Thin the record to about two points per pixel column.
  const size_t n = c.pushed_length.size();
  const size_t stride = std::max<size_t>(1, n / std::max(1, 2 * (px1 - px0)));
  double fl = 0;
  bool have = false;
  for (size_t i = stride; i < n; i += stride) {
    size_t j = i - stride;
    bool done = c.pushed_length[i] <= L;
    draw_line(img, X(c.pushed_length[j]), Y(c.force[j]), X(c.pushed_length[i]), Y(c.force[i]), done ? past : future,
              done ? 2 * lw : lw);
  }
  // F at the current L: the last sample with L_i <= L.
  for (size_t i = 0; i < n; ++i)
    if (c.pushed_length[i] <= L) { fl = c.force[i]; have = true; }
  if (have) {
    double mx = X(std::clamp(L, lmin, lmax)), my = Y(fl);
    const int r = round_px(s.px(2.5));
    draw_line(img, mx, py0, mx, py1, marker, lw);
    fill_rect(img, int(mx) - r, int(my) - r, int(mx) + r + 1, int(my) + r + 1, marker);
  }
  // The L unit after the L numbers when all three fit under the plot, else
  // in the title (a narrow inset at print size).
  const std::string unit = "L [m]";
  const bool unit_below =
      text_width(left, s) + text_width(right, s) + text_width(unit, s) + 4 * pad <= px1 - px0;
  draw_text(img, px0 + pad, by0 + pad / 2, unit_below ? "F [N]" : "F [N], " + unit, s, ink);
  draw_text(img, px0 - pad / 2 - text_width(top, s), py0 - lh / 2, top, s, ink);
  draw_text(img, px0, py1 + pad / 2, left, s, ink);
  const int rx = unit_below ? px1 - text_width(unit, s) - pad * 2 : px1;
  if (unit_below) draw_text(img, px1 - text_width(unit, s), py1 + pad / 2, unit, s, ink);
  draw_text(img, rx - text_width(right, s), py1 + pad / 2, right, s, ink);
}

int header_height(const OverlayStyle& s) { return round_px(s.px(4)) * 2 + default_font().line_height(s.em()); }

void draw_time_label(Image& img, const OverlayStyle& s, double time, double L, const std::string& extra) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "t = %.2f s   L = %.3f m", time, L);
  const std::string text = extra.empty() ? std::string(buf) : std::string(buf) + "   " + extra;
  draw_text(img, round_px(s.px(6)), round_px(s.px(4)), text, s, ink);
}

}  // namespace ice::render
