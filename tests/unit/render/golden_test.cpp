// Golden image of the tiny scene against tests/data/render/tiny_scene.png,
// compared by per-pixel difference statistics (not bytes: another Mesa or
// CPU may round an edge pixel differently). Regenerate the reference with
// ICE_UPDATE_GOLDEN=1 after a deliberate change, and look at it.
#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>

#include "icerender/overlay.hpp"
#include "icerender/renderer.hpp"
#include "icerender/sequence.hpp"
#include "tiny_scene.hpp"

using namespace ice;
using namespace ice::render;

namespace {
Image render_tiny() {
  auto t = test::tiny_scene();
  MemoryFrames src;
  src.frames = {t.frame};
  for (int i = 0; i <= 100; ++i) {
    double L = 0.01 * i;
    src.curve.pushed_length.push_back(L);
    src.curve.force.push_back(200 * L + 80 * std::sin(12 * L) * L);
  }
  RenderSpec spec;
  spec.width = 480;
  spec.height = 300;
  spec.camera = "iso";
  spec.colour = ColourField::damage;
  spec.inset = true;
  ResolvedSequence r = resolve_sequence(t.scene, src, spec, {{0, t.frame.time, -1}});
  Renderer renderer(t.scene, spec.width, spec.height, resolved_samples(spec, t.scene.body_count()));
  return render_frame(renderer, t.scene, t.frame, spec, r, src.curve);
}
}  // namespace

TEST_CASE("tiny scene matches the golden image within difference statistics", "[render]") {
  Image img = render_tiny();
  const std::string ref = std::string(ICE_SOURCE_DIR) + "/tests/data/render/tiny_scene.png";
  if (std::getenv("ICE_UPDATE_GOLDEN")) write_png(ref, img);
  if (!std::filesystem::exists(ref)) {
    write_png(std::string(ICE_BINARY_DIR) + "/tiny_scene.png", img);
    FAIL("reference " << ref << " missing; this run's image is in " << ICE_BINARY_DIR);
  }
  Image golden = read_png(ref);
  ImageDiff d = compare(img, golden, 40);
  INFO("mean |diff| " << d.mean_abs << ", fraction of pixels off by > 40: " << d.fraction_over << ", max " << d.max_abs);
  CHECK(d.mean_abs < 0.5);
  CHECK(d.fraction_over < 0.002);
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
  r.camera = resolve_sequence(test::tiny_scene().scene, [] {
               MemoryFrames m;
               m.frames = {test::tiny_scene().frame};
               return m;
             }(), spec, {{0, 0, -1}}).camera;
  Renderer renderer(t.scene, spec.width, spec.height);
  Image b = render_frame(renderer, t.scene, t.frame, spec, r, {});
  ImageDiff d = compare(a, b, 40);
  CHECK(d.fraction_over > 0.002);
}
