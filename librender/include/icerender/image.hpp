// RGBA8 images, PNG files (written atomically) and difference statistics.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ice::render {

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;  // rows top to bottom, 4 bytes a pixel
  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<size_t>(w) * h * 4, 255) {}
  std::uint8_t* at(int x, int y) { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
  const std::uint8_t* at(int x, int y) const { return &rgba[(static_cast<size_t>(y) * width + x) * 4]; }
};

// Writes RGB (alpha dropped) PNG through ice::AtomicPath: the target is either
// complete or untouched. dpi > 0 is recorded (pHYs chunk), so documents
// place the image at its print size.
void write_png(const std::string& path, const Image& image, double dpi = 0.0);
Image read_png(const std::string& path);  // ice::Error naming the file if not a PNG

// Per-pixel difference statistics over the RGB channels (0..255 scale).
struct ImageDiff {
  double mean_abs = 0.0;       // mean |a - b| over all channels
  double fraction_over = 0.0;  // fraction of pixels whose largest channel difference exceeds the threshold
  int max_abs = 0;
};
ImageDiff compare(const Image& a, const Image& b, int threshold = 32);  // ice::Error if sizes differ

}  // namespace ice::render
