// Camera presets frame the whole scene: every vertex of every body projects
// inside the image, and the fit is tight (the scene fills most of one axis).
// Checked by projection and by drawing (no body pixel on the image border).
#include <catch2/catch.hpp>

#include "icerender/camera.hpp"
#include "icerender/renderer.hpp"
#include "tiny_scene.hpp"

using namespace ice;
using namespace ice::render;

namespace {
struct Extent {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  bool all_in_front = true;
};
Extent projected(const Camera& c, int w, int h, const SceneModel& s, const RunFrame& f,
                 const std::vector<BodyRole>& roles = {}) {
  Extent e;
  for (int i = 0; i < s.body_count(); ++i) {
    if (!roles.empty() && std::find(roles.begin(), roles.end(), s.roles[i]) == roles.end()) continue;
    for (const Vec3& v : s.shapes[i].vertices) {
      Vec2 p;
      e.all_in_front &= project(c, w, h, f.position[i] + f.orientation[i] * v, &p);
      e.x0 = std::min(e.x0, p.x()); e.x1 = std::max(e.x1, p.x());
      e.y0 = std::min(e.y0, p.y()); e.y1 = std::max(e.y1, p.y());
    }
  }
  return e;
}
}  // namespace

TEST_CASE("camera presets frame every vertex of the scene, tightly", "[render]") {
  auto t = test::tiny_scene();
  // Tilt and lift one body so the box is not axis-trivial.
  t.frame.orientation[3] = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 0.3, 0).normalized()));
  t.frame.position[3].z() += 0.4;
  const Box box = scene_box(t.scene, t.frame);
  for (auto [w, h] : {std::pair{1280, 720}, std::pair{400, 800}}) {
    for (auto preset : {CameraPreset::side, CameraPreset::iso, CameraPreset::top}) {
      Camera c = preset_camera(preset, box, double(w) / h);
      Extent e = projected(c, w, h, t.scene, t.frame);
      INFO(preset_name(preset) << " " << w << "x" << h << ": x " << e.x0 << ".." << e.x1 << ", y " << e.y0 << ".." << e.y1);
      CHECK(e.all_in_front);
      CHECK(e.x0 >= 0);
      CHECK(e.x1 <= w);
      CHECK(e.y0 >= 0);
      CHECK(e.y1 <= h);
      // Tight: the scene's box fills the image but for the margin (6 % of
      // the half size each side) along the width or the height.
      Extent corners;
      for (int k = 0; k < 8; ++k) {
        Vec2 p;
        project(c, w, h, Vec3(k & 1 ? box.hi.x() : box.lo.x(), k & 2 ? box.hi.y() : box.lo.y(), k & 4 ? box.hi.z() : box.lo.z()), &p);
        corners.x0 = std::min(corners.x0, p.x()); corners.x1 = std::max(corners.x1, p.x());
        corners.y0 = std::min(corners.y0, p.y()); corners.y1 = std::max(corners.y1, p.y());
      }
      CHECK(corners.x0 >= 0);
      CHECK(corners.y1 <= h);
      CHECK(std::max((corners.x1 - corners.x0) / w, (corners.y1 - corners.y0) / h) > 0.92);
      // Centred: equal free space left and right or top and bottom (within 2 % of the size).
      CHECK(std::min(std::abs(corners.x0 - (w - corners.x1)) / w, std::abs(corners.y0 - (h - corners.y1)) / h) < 0.02);
    }
  }
  // Views: side looks along +y, top down with +x to the right.
  Camera side = preset_camera(CameraPreset::side, box, 16.0 / 9);
  CHECK((side.target - side.eye).normalized().y() > 0.98);
  Camera top = preset_camera(CameraPreset::top, box, 16.0 / 9);
  Vec2 a, b;
  project(top, 1280, 720, Vec3(0, 0, 0), &a);
  project(top, 1280, 720, Vec3(1, 0, 0), &b);
  CHECK(b.x() > a.x());
  CHECK(b.y() == Approx(a.y()).margin(1e-6));
}

TEST_CASE("the edge camera holds the structure and the ice edge", "[render]") {
  auto t = test::tiny_scene();
  Camera c = edge_camera(t.scene, t.frame, 16.0 / 9);
  Extent s = projected(c, 1280, 720, t.scene, t.frame, {BodyRole::structure});
  CHECK(s.x0 >= 0);
  CHECK(s.x1 <= 1280);
  CHECK(s.y0 >= 0);
  CHECK(s.y1 <= 720);
  // The ice edge: the sheet's vertex with the smallest x.
  Box b = edge_box(t.scene, t.frame, 0.5);
  CHECK(b.lo.x() <= -0.6 + 1e-9);  // structure's back
  CHECK(b.hi.x() >= 0.3 + 0.5 - 1e-9);  // sheet front (x = 0.3) + ahead
}

TEST_CASE("drawn with a preset, no body touches the image border", "[render]") {
  auto t = test::tiny_scene();
  t.scene.water = false;  // the water plane is meant to run past the border
  const Box box = scene_box(t.scene, t.frame);
  const int w = 320, h = 180;
  Renderer r(t.scene, w, h);
  std::vector<Rgb> colours(t.scene.body_count(), Rgb{0.2f, 0.3f, 0.8f});
  for (auto preset : {CameraPreset::side, CameraPreset::iso, CameraPreset::top}) {
    Image img = r.draw(t.frame, colours, preset_camera(preset, box, double(w) / h), box);
    int border = 0, body = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const std::uint8_t* p = img.at(x, y);
        bool bg = p[0] == 255 && p[1] == 255 && p[2] == 255;
        body += !bg;
        if (!bg && (x == 0 || y == 0 || x == w - 1 || y == h - 1)) ++border;
      }
    INFO(preset_name(preset));
    CHECK(border == 0);
    CHECK(body > w * h / 10);
  }
}
