#include "icerender/image.hpp"

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "ice/types.hpp"
#include "ice/util/atomic_file.hpp"

namespace ice::render {

void write_png(const std::string& path, const Image& img, double dpi) {
  AtomicPath out(path);
  FILE* fp = std::fopen(out.temporary().c_str(), "wb");
  if (!fp) throw Error("cannot write '" + path + "'");
  std::unique_ptr<FILE, int (*)(FILE*)> file(fp, &std::fclose);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) throw Error("libpng: out of memory writing '" + path + "'");
  std::vector<std::uint8_t> row(static_cast<size_t>(img.width) * 3);
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw Error("libpng failed writing '" + path + "'");
  }
  png_init_io(png, fp);
  png_set_IHDR(png, info, img.width, img.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  if (dpi > 0) {
    const auto per_metre = static_cast<png_uint_32>(std::lround(dpi / 0.0254));
    png_set_pHYs(png, info, per_metre, per_metre, PNG_RESOLUTION_METER);
  }
  png_write_info(png, info);
  for (int y = 0; y < img.height; ++y) {
    const std::uint8_t* src = img.at(0, y);
    for (int x = 0; x < img.width; ++x)
      for (int c = 0; c < 3; ++c) row[x * 3 + c] = src[x * 4 + c];
    png_write_row(png, row.data());
  }
  png_write_end(png, info);
  png_destroy_write_struct(&png, &info);
  if (std::fflush(fp) != 0 || std::ferror(fp)) throw Error("cannot write '" + path + "' (disk full?)");
  file.reset();
  out.commit();
}

Image read_png(const std::string& path) {
  png_image im{};
  im.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&im, path.c_str())) throw Error("'" + path + "' is not a readable PNG");
  im.format = PNG_FORMAT_RGBA;
  Image img(static_cast<int>(im.width), static_cast<int>(im.height));
  if (!png_image_finish_read(&im, nullptr, img.rgba.data(), 0, nullptr)) {
    png_image_free(&im);
    throw Error("'" + path + "' is not a readable PNG");
  }
  return img;
}

ImageDiff compare(const Image& a, const Image& b, int threshold) {
  if (a.width != b.width || a.height != b.height)
    throw Error("images differ in size: " + std::to_string(a.width) + "x" + std::to_string(a.height) + " vs " +
                std::to_string(b.width) + "x" + std::to_string(b.height));
  ImageDiff d;
  double sum = 0;
  long over = 0;
  const size_t n = static_cast<size_t>(a.width) * a.height;
  for (size_t i = 0; i < n; ++i) {
    int worst = 0;
    for (int c = 0; c < 3; ++c) {
      int e = std::abs(int(a.rgba[i * 4 + c]) - int(b.rgba[i * 4 + c]));
      sum += e;
      worst = std::max(worst, e);
    }
    d.max_abs = std::max(d.max_abs, worst);
    if (worst > threshold) ++over;
  }
  d.mean_abs = n ? sum / (3.0 * n) : 0.0;
  d.fraction_over = n ? static_cast<double>(over) / n : 0.0;
  return d;
}

}  // namespace ice::render
