// The interaction camera: the tiny scene's structure and the ice at it,
// with a long sheet beyond (floes out to x = 15.5 m, a "tank" far larger
// than the interaction zone). Through a sequence in which a fragment rides
// up, another drifts, and a floe 5 m out is suddenly tipped out of the
// sheet's plane (rubble far from the structure), every vertex of the
// structure and of every rubble body projects inside the scene part of
// the image at every frame, the far sheet stays out of the picture, and the
// camera moves without jumps.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "icerender/sequence.hpp"
#include "tiny_scene.hpp"

using namespace ice;
using namespace ice::render;
namespace fs = std::filesystem;

namespace {
struct LongTank {
  SceneModel scene;
  MemoryFrames frames;
  std::vector<int> far_floes;       // in the sheet's plane, x >= 5 m
  int tipped = -1;                  // the far floe tipped out of plane from t = 6 s
  std::vector<int> rubble(double t) const {
    std::vector<int> r = {10, 11};  // riding up the slope; tilted in the water
    if (t >= 6.0) r.push_back(tipped);
    return r;
  }
};

LongTank long_tank() {
  LongTank lt;
  auto t = test::tiny_scene();
  lt.scene = t.scene;
  RunFrame base = t.frame;
  for (int k = 0; k < 8; ++k) {
    Vec3 c;
    const double x = 5.0 + 1.5 * k;
    lt.scene.shapes.push_back(centred_prism({{x, -0.3}, {x + 0.5, -0.3}, {x + 0.5, 0.2}, {x, 0.2}}, -0.09, 0.01, &c));
    lt.scene.roles.push_back(BodyRole::ice);
    lt.far_floes.push_back(static_cast<int>(base.position.size()));
    base.position.push_back(c);
    base.orientation.push_back(Quat::Identity());
    base.velocity.push_back(Vec3::Zero());
  }
  lt.tipped = lt.far_floes[0];
  for (int k = 0; k <= 20; ++k) {
    const double time = 0.5 * k;
    RunFrame f = base;
    f.time = time;
    f.pushed_length = 0.02 * time;
    for (int i = 0; i < 10; ++i) f.position[i].x() -= 0.02 * time;  // the sheet's drive
    for (int i : lt.far_floes) f.position[i].x() -= 0.02 * time;
    f.position[10] += Vec3(-0.03, 0.0, 0.035) * time;  // up the 50-degree face
    f.position[11] += Vec3(0.0, -0.05, 0.0) * time;
    if (time >= 6.0) {
      f.position[lt.tipped].z() += 0.3;
      f.orientation[lt.tipped] = Quat(Eigen::AngleAxisd(0.7, Vec3::UnitY()));
    }
    lt.frames.frames.push_back(f);
  }
  return lt;
}

// Largest pixel coordinate excursion outside [0, w] x [0, h] (<= 0: inside).
double outside(const Camera& c, int w, int h, const SceneModel& s, const RunFrame& f, int body, bool* in_front) {
  const Mat3 R = f.orientation[body].normalized().toRotationMatrix();
  double worst = -1e300;
  for (const Vec3& v : s.shapes[body].vertices) {
    Vec2 p;
    *in_front &= project(c, w, h, f.position[body] + R * v, &p);
    worst = std::max({worst, -p.x(), p.x() - w, -p.y(), p.y() - h});
  }
  return worst;
}
}  // namespace

TEST_CASE("the interaction camera keeps the structure and the rubble in frame through a sequence", "[render]") {
  const LongTank lt = long_tank();
  RenderSpec spec;
  spec.width = 480;
  spec.height = 300;
  spec.colour = ColourField::elevation;
  spec.inset = false;
  std::vector<SequenceFrame> seq;
  for (int k = 0; k <= 20; ++k) seq.push_back({k, 0.5 * k, 0});  // one peak event: the default camera
  const ResolvedSequence r = resolve_sequence(lt.scene, lt.frames, spec, seq);
  REQUIRE(r.camera == "interaction");
  REQUIRE(r.moving_camera);
  REQUIRE(r.cameras.size() == seq.size());
  const int w = r.scene.width(), h = r.scene.height();
  const int structure = 12;
  for (size_t k = 0; k < seq.size(); ++k) {
    const RunFrame& f = lt.frames.frames[k];
    CAPTURE(k, f.time);
    bool in_front = true;
    CHECK(outside(r.cameras[k], w, h, lt.scene, f, structure, &in_front) <= 0.0);
    for (int b : lt.rubble(f.time)) {
      CAPTURE(b);
      CHECK(outside(r.cameras[k], w, h, lt.scene, f, b, &in_front) <= 0.0);
    }
    CHECK(in_front);
    // The far sheet (floes at 9.5 m and beyond) is not in the picture: the
    // camera frames the zone, not the tank.
    for (size_t j = 3; j < lt.far_floes.size(); ++j) {
      bool front = true;
      CHECK(outside(r.cameras[k], w, h, lt.scene, f, lt.far_floes[j], &front) > 0.0);
    }
  }
  // The structure, fixed in the world, moves across the picture by at most
  // 2 % of the width between frames 0.5 s apart, also when the far floe
  // becomes rubble at t = 6 s; refitting every frame to the unsmoothed
  // zone would jump there.
  auto structure_shift = [&](const Camera& a, const Camera& b) {
    double worst = 0;
    const RunFrame& f = lt.frames.frames[0];
    for (const Vec3& v : lt.scene.shapes[structure].vertices) {
      Vec2 pa, pb;
      project(a, w, h, f.position[structure] + v, &pa);
      project(b, w, h, f.position[structure] + v, &pb);
      worst = std::max(worst, (pa - pb).norm());
    }
    return worst / w;
  };
  double smooth = 0, jumpy = 0;
  for (size_t k = 1; k < seq.size(); ++k) {
    smooth = std::max(smooth, structure_shift(r.cameras[k - 1], r.cameras[k]));
    const double aspect = double(w) / h;
    jumpy = std::max(jumpy, structure_shift(
                                interaction_camera(interaction_box(lt.scene, lt.frames.frames[k - 1]), aspect),
                                interaction_camera(interaction_box(lt.scene, lt.frames.frames[k]), aspect)));
  }
  INFO("largest shift between frames: " << smooth << " of the width (unsmoothed: " << jumpy << ")");
  CHECK(smooth < 0.02);
  CHECK(jumpy > 0.05);

  // Rendered as a sequence: the frames and a render.json that names the
  // camera and each frame's eye and target.
  fs::path d = fs::path(ICE_BINARY_DIR) / "test_render_scratch" / "interaction";
  fs::remove_all(d);
  SequenceOptions opt;
  opt.out_dir = d.string();
  const SequenceReport rep = render_sequence(lt.scene, lt.frames, spec, seq, opt);
  CHECK(rep.rendered == 21);
  std::ifstream in(d / "render.json");
  const std::string json((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(json.find("\"camera\": \"interaction\"") != std::string::npos);
  CHECK(json.find("\"eye\"") != std::string::npos);
  // Without events the default stays the whole-scene iso view.
  for (auto& s : seq) s.event = -1;
  CHECK(resolve_sequence(lt.scene, lt.frames, spec, seq).camera == "iso");
}

TEST_CASE("follow_boxes holds every box and limits how fast a face moves", "[render]") {
  Box a, b, c;
  a.add(Vec3(0, 0, 0)); a.add(Vec3(1, 1, 1));
  b = a;
  c.add(Vec3(0, 0, 0)); c.add(Vec3(3, 1, 1));  // a jump of 2 m in +x at t = 2 s
  auto f = follow_boxes({a, b, c}, {0.0, 1.0, 2.0}, 0.5);
  CHECK(f[2].hi.x() == 3.0);
  CHECK(f[1].hi.x() == Approx(2.5));
  CHECK(f[0].hi.x() == Approx(2.0));
  CHECK(f[0].lo.x() == 0.0);
  CHECK_THROWS_AS(follow_boxes({a}, {0.0, 1.0}, 0.5), Error);
}
