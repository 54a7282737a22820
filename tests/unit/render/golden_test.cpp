// Golden images of the tiny scene against tests/data/render/tiny_scene.png
// (iso camera, damage colour bar, F-L inset, screen size) and
// tiny_interaction_print.png (the interaction camera, fragment legend, a
// print size of 60 x 40 mm at 200 dpi with 7 pt text), compared by
// per-pixel difference statistics (not bytes: another Mesa or
// CPU may round an edge pixel differently). Regenerate the reference with
// ICE_UPDATE_GOLDEN=1 after a deliberate change, and look at it.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "icerender/overlay.hpp"
#include "icerender/renderer.hpp"
#include "icerender/sequence.hpp"
#include "tiny_scene.hpp"

using namespace ice;
using namespace ice::render;

namespace {
// The tiny scene's frame with a made-up F-L record for the inset.
MemoryFrames tiny_frames(const test::TinyScene& t) {
  MemoryFrames src;
  src.frames = {t.frame};
  for (int i = 0; i <= 100; ++i) {
    double L = 0.01 * i;
    src.curve.pushed_length.push_back(L);
    src.curve.force.push_back(200 * L + 80 * std::sin(12 * L) * L);
  }
  return src;
}

Image render_tiny() {
  auto t = test::tiny_scene();
  MemoryFrames src = tiny_frames(t);
  RenderSpec spec;
  spec.width = 480;
  spec.height = 300;
  spec.camera = "iso";
  spec.colour = ColourField::damage;
  spec.inset = true;
  ResolvedSequence r = resolve_sequence(t.scene, src, spec, {{0, t.frame.time, -1}});
  auto renderer = make_renderer(t.scene, spec, r);
  return render_frame(*renderer, t.scene, t.frame, spec, r, 0, src.curve);
}

Image render_tiny_print() {
  auto t = test::tiny_scene();
  MemoryFrames src = tiny_frames(t);
  RenderSpec spec = parse_spec(R"({"size": "60x40mm", "dpi": 200, "font_pt": 7, "camera": "interaction",
                                   "colour": "fragment", "inset": true})", "print spec");
  ResolvedSequence r = resolve_sequence(t.scene, src, spec, {{0, t.frame.time, 0}});
  auto renderer = make_renderer(t.scene, spec, r);
  return render_frame(*renderer, t.scene, t.frame, spec, r, 0, src.curve, 0);
}

void check_golden(const Image& img, const std::string& name) {
  const std::string ref = std::string(ICE_SOURCE_DIR) + "/tests/data/render/" + name;
  if (std::getenv("ICE_UPDATE_GOLDEN")) write_png(ref, img);
  if (!std::filesystem::exists(ref)) {
    write_png(std::string(ICE_BINARY_DIR) + "/" + name, img);
    FAIL("reference " << ref << " missing; this run's image is in " << ICE_BINARY_DIR);
  }
  Image golden = read_png(ref);
  ImageDiff d = compare(img, golden, 40);
  INFO(name << ": mean |diff| " << d.mean_abs << ", fraction of pixels off by > 40: " << d.fraction_over << ", max "
            << d.max_abs);
  CHECK(d.mean_abs < 0.5);
  CHECK(d.fraction_over < 0.002);
}
}  // namespace

TEST_CASE("print size: 60 x 40 mm at 200 dpi is 472 x 315 px, the PNG records 200 dpi", "[render]") {
  Image img = render_tiny_print();
  CHECK(img.width == 472);
  CHECK(img.height == 315);
  check_golden(img, "tiny_interaction_print.png");
  const std::string path = std::string(ICE_BINARY_DIR) + "/print_dpi.png";
  write_png(path, img, 200);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = bytes.find("pHYs");
  REQUIRE(at != std::string::npos);
  auto u32 = [&](size_t i) {
    return (std::uint32_t(std::uint8_t(bytes[i])) << 24) | (std::uint32_t(std::uint8_t(bytes[i + 1])) << 16) |
           (std::uint32_t(std::uint8_t(bytes[i + 2])) << 8) | std::uint32_t(std::uint8_t(bytes[i + 3]));
  };
  CHECK(u32(at + 4) == 7874);  // pixels per metre: 200 / 0.0254
  CHECK(u32(at + 8) == 7874);
  CHECK(bytes[at + 12] == 1);  // the unit is the metre
}

TEST_CASE("tiny scene matches the golden image within difference statistics", "[render]") {
  check_golden(render_tiny(), "tiny_scene.png");
}

TEST_CASE("the golden comparison notices a changed scene", "[render]") {
  // The statistics must be able to fail: the same scene with one fragment moved.
  auto t = test::tiny_scene();
  Image a = render_tiny();
  MemoryFrames src;
  t.frame.position[10] += Vec3(0.0, 0.0, 0.15);
  src.frames = {t.frame};
  RenderSpec spec;
  spec.width = 480;
  spec.height = 300;
  spec.colour = ColourField::damage;
  spec.inset = false;
  ResolvedSequence r = resolve_sequence(t.scene, src, spec, {{0, t.frame.time, -1}});
  r.cameras = resolve_sequence(test::tiny_scene().scene, [] {
               MemoryFrames m;
               m.frames = {test::tiny_scene().frame};
               return m;
             }(), spec, {{0, 0, -1}}).cameras;
  auto renderer = make_renderer(t.scene, spec, r);
  Image b = render_frame(*renderer, t.scene, t.frame, spec, r, 0, {});
  ImageDiff d = compare(a, b, 40);
  CHECK(d.fraction_over > 0.002);
}
