#include "icerender/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "font.hpp"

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

std::string number(double v) {
  char buf[32];
  if (v != 0 && (std::abs(v) < 1e-3 || std::abs(v) >= 1e5)) std::snprintf(buf, sizeof buf, "%.2e", v);
  else std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

constexpr Rgb ink{0.08f, 0.08f, 0.10f};
constexpr Rgb paper{1.0f, 1.0f, 1.0f};
}  // namespace

int text_width(const std::string& text, int scale) { return static_cast<int>(text.size()) * 6 * scale - scale; }

int draw_text(Image& img, int x, int y, const std::string& text, int scale, Rgb colour) {
  int cx = x;
  for (unsigned char ch : text) {
    int g = (ch >= 32 && ch <= 126) ? ch - 32 : '?' - 32;
    for (int col = 0; col < 5; ++col)
      for (int row = 0; row < 7; ++row)
        if (font5x7[g][col] & (1 << row))
          for (int dy = 0; dy < scale; ++dy)
            for (int dx = 0; dx < scale; ++dx) blend(img, cx + col * scale + dx, y + row * scale + dy, colour, 1.0f);
    cx += 6 * scale;
  }
  return cx - x - scale;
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
int ui_scale(const Image& img) { return img.height >= 600 ? 2 : 1; }
}  // namespace

namespace {
struct BarLayout {
  int s, bar_h, margin, x0, x1, y0, y1;
  std::string label, ticks[3];
  Rect panel;
};
BarLayout bar_layout(const Image& img, ColourField field, Range range) {
  BarLayout b;
  b.s = ui_scale(img);
  const int s = b.s, bar_w = 10 * s;
  b.bar_h = std::max(40, img.height * 2 / 5);
  b.margin = 12 * s;
  b.x1 = img.width - b.margin;
  b.x0 = b.x1 - bar_w;
  b.y0 = b.margin + 14 * s;
  b.y1 = b.y0 + b.bar_h;
  b.label = field_label(field);
  b.ticks[0] = number(range.hi);
  b.ticks[1] = number(0.5 * (range.lo + range.hi));
  b.ticks[2] = number(range.lo);
  int tick_w = std::max({text_width(b.ticks[0], s), text_width(b.ticks[1], s), text_width(b.ticks[2], s)});
  b.panel = {std::min(b.x0 - tick_w - 8 * s, b.x1 - text_width(b.label, s)) - 6 * s, b.margin - 4 * s,
             img.width - b.margin / 2, b.y1 + 6 * s};
  return b;
}
}  // namespace

Rect colour_bar_rect(const Image& img, ColourField field, Range range) { return bar_layout(img, field, range).panel; }

void draw_colour_bar(Image& img, ColourField field, Range range) {
  const BarLayout b = bar_layout(img, field, range);
  const int s = b.s, x0 = b.x0, x1 = b.x1, y0 = b.y0, y1 = b.y1;
  fill_rect(img, b.panel.x0, b.panel.y0, b.panel.x1, b.panel.y1, paper);
  draw_text(img, x1 - text_width(b.label, s), b.margin, b.label, s, ink);
  for (int y = y0; y < y1; ++y) {
    double t = 1.0 - static_cast<double>(y - y0) / (b.bar_h - 1);
    fill_rect(img, x0, y, x1, y + 1, field_map(field, t));
  }
  // Frame and ticks.
  draw_line(img, x0 - 1, y0 - 1, x1, y0 - 1, ink);
  draw_line(img, x0 - 1, y1, x1, y1, ink);
  draw_line(img, x0 - 1, y0 - 1, x0 - 1, y1, ink);
  draw_line(img, x1, y0 - 1, x1, y1, ink);
  for (int k = 0; k < 3; ++k) {
    int y = y0 + k * (b.bar_h - 1) / 2;
    draw_line(img, x0 - 4 * s, y, x0 - 1, y, ink);
    draw_text(img, x0 - 6 * s - text_width(b.ticks[k], s), y - 3 * s, b.ticks[k], s, ink);
  }
}

void draw_fragment_legend(Image& img) {
  const int s = ui_scale(img);
  const int margin = 12 * s, sw = 10 * s;
  const std::string a = "intact sheet", b = "broken fragments";
  int w = std::max(text_width(a, s), text_width(b, s)) + sw + 6 * s;
  int x0 = img.width - margin - w, y0 = margin;
  fill_rect(img, x0 - 6 * s, y0 - 4 * s, img.width - margin / 2, y0 + 26 * s, paper);
  fill_rect(img, x0, y0, x0 + sw, y0 + 7 * s, ice_sheet_colour);
  draw_text(img, x0 + sw + 6 * s, y0, a, s, ink);
  for (int k = 0; k < 3; ++k) fill_rect(img, x0 + k * sw / 3, y0 + 13 * s, x0 + (k + 1) * sw / 3, y0 + 20 * s, fragment_colour(k * 7 + 1));
  draw_text(img, x0 + sw + 6 * s, y0 + 13 * s, b, s, ink);
}

void draw_load_inset(Image& img, const LoadCurve& c, double L) {
  if (c.empty()) return;
  const int s = ui_scale(img);
  const int w = img.width * 32 / 100, h = img.height * 30 / 100, margin = 12 * s;
  const int bx1 = img.width - margin, by1 = img.height - margin, bx0 = bx1 - w, by0 = by1 - h;
  fill_rect(img, bx0, by0, bx1, by1, paper, 0.88f);
  // Plot area inside the panel, room for labels.
  const int px0 = bx0 + 8 * s + text_width("0000", s), px1 = bx1 - 8 * s, py0 = by0 + 14 * s, py1 = by1 - 14 * s;
  double lmin = *std::min_element(c.pushed_length.begin(), c.pushed_length.end());
  double lmax = *std::max_element(c.pushed_length.begin(), c.pushed_length.end());
  double fmax = std::max(1e-12, *std::max_element(c.force.begin(), c.force.end()));
  double fmin = std::min(0.0, *std::min_element(c.force.begin(), c.force.end()));
  if (!(lmax > lmin)) lmax = lmin + 1e-3;
  auto X = [&](double l) { return px0 + (l - lmin) / (lmax - lmin) * (px1 - px0); };
  auto Y = [&](double f) { return py1 - (f - fmin) / (fmax - fmin) * (py1 - py0); };
  draw_line(img, px0, py0, px0, py1, ink);
  draw_line(img, px0, py1, px1, py1, ink);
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
              done ? 2 : 1);
  }
  // F at the current L: the last sample with L_i <= L.
  for (size_t i = 0; i < n; ++i)
    if (c.pushed_length[i] <= L) { fl = c.force[i]; have = true; }
  if (have) {
    double mx = X(std::clamp(L, lmin, lmax)), my = Y(fl);
    draw_line(img, mx, py0, mx, py1, marker);
    fill_rect(img, int(mx) - 3 * s, int(my) - 3 * s, int(mx) + 3 * s + 1, int(my) + 3 * s + 1, marker);
  }
  draw_text(img, bx0 + 4 * s, by0 + 4 * s, "F [N]", s, ink);
  draw_text(img, px1 - text_width("L [m]", s), by1 - 10 * s, "L [m]", s, ink);
  std::string top = number(fmax), left = number(lmin), right = number(lmax);
  draw_text(img, px0 - 3 * s - text_width(top, s), py0, top, s, ink);
  draw_text(img, px0, py1 + 3 * s, left, s, ink);
  draw_text(img, px1 - text_width(right, s) - text_width("L [m]", s) - 12 * s, py1 + 3 * s, right, s, ink);
}

void draw_time_label(Image& img, double time, double L, const std::string& extra) {
  const int s = ui_scale(img);
  char buf[96];
  std::snprintf(buf, sizeof buf, "t = %.2f s   L = %.3f m", time, L);
  const int margin = 12 * s;
  int w = text_width(buf, s);
  if (!extra.empty()) w = std::max(w, text_width(extra, s));
  fill_rect(img, margin - 6 * s, margin - 4 * s, margin + w + 6 * s, margin + (extra.empty() ? 11 : 22) * s, paper, 0.8f);
  draw_text(img, margin, margin, buf, s, ink);
  if (!extra.empty()) draw_text(img, margin, margin + 11 * s, extra, s, ink);
}

}  // namespace ice::render
