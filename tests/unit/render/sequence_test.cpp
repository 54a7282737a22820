// Sequences: frame selection, events files, the series-wide colour range,
// resumable rendering from a run file, the resolved spec and bad input.
#include <catch2/catch.hpp>

#include <limits>
#include <filesystem>
#include <fstream>

#include <cstring>

#include "icerender/overlay.hpp"
#include "icerender/sequence.hpp"
#include "tiny_run.hpp"

using namespace ice;
using namespace ice::render;
namespace fs = std::filesystem;

namespace {
fs::path scratch(const std::string& name) {
  fs::path p = fs::path(ICE_BINARY_DIR) / "test_render_scratch" / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}
void write_file(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }
}  // namespace

TEST_CASE("frames_between picks the nearest stored frames once each, in order", "[render]") {
  std::vector<double> t = {0.0, 0.5, 1.0, 1.5, 2.0, 2.5};
  auto f = frames_between(t, 0.4, 2.1, 0.5);
  REQUIRE(f.size() == 4);
  CHECK(f[0].frame == 1);
  CHECK(f[3].frame == 4);
  // Finer than the stored interval: no frame twice.
  auto g = frames_between(t, 0.0, 1.0, 0.1);
  REQUIRE(g.size() == 3);
  CHECK(g[1].frame == 1);
  // every <= 0: every stored frame in the interval.
  CHECK(frames_between(t, 1.0, 10.0, 0.0).size() == 4);
  CHECK_THROWS_AS(frames_between(t, 2.0, 1.0, 0.1), Error);
  CHECK_THROWS_AS(frames_between({}, 0, 1, 0.1), Error);
  // Messages print times readably, also the open end of a range (DBL_MAX).
  CHECK_THROWS_WITH(frames_between(t, 1e308, std::numeric_limits<double>::max(), 0.1),
                    "no stored frame between 1e+308 s and 2.5 s (the run has frames from 0 s to 2.5 s)");
  CHECK(nearest_frame(t, 1.26).frame == 3);
  CHECK(nearest_frame(t, 99).frame == 5);
}

TEST_CASE("events files: icefl JSON and CSV, frames around each event", "[render]") {
  fs::path d = scratch("events");
  write_file(d / "events.json",
             R"({"structure": "plane", "events": [{"start_time": 1.0, "peak_time": 1.5, "end_time": 2.0, "peak_force": 10},
                                                 {"start_time": 3.0, "peak_time": 3.2, "end_time": 3.5}]})");
  write_file(d / "events.csv", "# icefl events\nindex,start_time_s,start_L_m,peak_time_s,end_time_s\n0,1.0,0.05,1.5,2.0\n");
  auto e = read_events((d / "events.json").string());
  REQUIRE(e.size() == 2);
  CHECK(e[1].peak == Approx(3.2));
  auto c = read_events((d / "events.csv").string());
  REQUIRE(c.size() == 1);
  CHECK(c[0].end == Approx(2.0));
  std::vector<double> t;
  for (int k = 0; k <= 40; ++k) t.push_back(0.1 * k);
  auto f = event_frames(t, e, 0.0, 0.5, 0.5);
  // [0.5, 2.5] -> 21 frames; [2.5, 4.0] -> 16 frames.
  CHECK(f.size() == 37);
  CHECK(f.front().event == 0);
  CHECK(f.back().event == 1);
  write_file(d / "bad.csv", "index,peak_time\n0,1\n");
  CHECK_THROWS_WITH(read_events((d / "bad.csv").string()), Catch::Contains("start_time"));
  write_file(d / "bad.json", R"({"events": [{"start_time": 2, "peak_time": 1, "end_time": 3}]})");
  CHECK_THROWS_AS(read_events((d / "bad.json").string()), Error);
}

TEST_CASE("the colour range is series-wide and the same for every frame of a sequence", "[render]") {
  auto t = test::tiny_scene();
  MemoryFrames src;
  for (int k = 0; k < 3; ++k) {
    RunFrame f = t.frame;
    f.time = k;
    for (auto& v : f.velocity) v *= (k + 1);  // fastest in the last frame
    src.frames.push_back(f);
  }
  RenderSpec spec;
  spec.colour = ColourField::speed;
  std::vector<SequenceFrame> seq = {{0, 0, -1}, {1, 1, -1}, {2, 2, -1}};
  ResolvedSequence r = resolve_sequence(t.scene, src, spec, seq);
  double vmax = 0;
  for (int i = 0; i < t.scene.body_count(); ++i)
    if (t.scene.roles[i] == BodyRole::ice) vmax = std::max(vmax, src.frames[2].velocity[i].norm());
  CHECK(r.range.lo == 0.0);
  CHECK(r.range.hi == Approx(vmax).epsilon(1e-12));
  // A body moving at the same speed in two frames gets the same colour.
  RunFrame a = src.frames[0], b = src.frames[2];
  b.velocity[3] = a.velocity[3];
  auto ca = body_colours(t.scene, a, spec.colour, r.range), cb = body_colours(t.scene, b, spec.colour, r.range);
  CHECK(ca[3] == cb[3]);
  CHECK(!(ca[4] == cb[4]));  // and a faster one does not

  // Rendered: the colour bar (same range) is pixel-identical in the first and last frame.
  spec.width = 320;
  spec.height = 200;
  r = resolve_sequence(t.scene, src, spec, seq);
  auto renderer = make_renderer(t.scene, spec, r);
  Image i0 = render_frame(*renderer, t.scene, src.frames[0], spec, r, 0, {});
  Image i2 = render_frame(*renderer, t.scene, src.frames[2], spec, r, 2, {});
  const Rect bar = legend_rect(i0.width, i0.height, r.style, spec.colour, r.range);
  REQUIRE(bar.x1 - bar.x0 > 20);
  REQUIRE(bar.y1 - bar.y0 > 60);
  // The strip is beside the scene, not over it.
  CHECK(bar.x0 == r.scene.x1);
  CHECK(renderer->width() == r.scene.x1);
  CHECK(renderer->height() == r.scene.height());
  int differing_bar = 0, differing_scene = 0;
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      bool diff = std::memcmp(i0.at(x, y), i2.at(x, y), 3) != 0;
      if (x >= bar.x0 && x < bar.x1 && y >= bar.y0 && y < bar.y1) differing_bar += diff;
      else differing_scene += diff;
    }
  CHECK(differing_bar == 0);
  CHECK(differing_scene > 100);
  // A one-frame sequence of the slow frame alone would have another range.
  CHECK(resolve_sequence(t.scene, src, spec, {{0, 0, -1}}).range.hi < r.range.hi);
}

TEST_CASE("render_sequence from a run file: numbered PNGs, render.json, resume, force", "[render]") {
  fs::path d = scratch("run");
  const std::string run = (d / "run.h5").string();
  test::write_tiny_run(run, 6);
  RunReader reader(run);
  SceneModel scene = scene_from_run(reader);
  RunFrames src(reader);
  REQUIRE(src.frame_count() == 6);
  REQUIRE(scene.body_count() == 14);
  RenderSpec spec;
  spec.width = 200;
  spec.height = 120;
  spec.colour = ColourField::damage;
  spec.inset = true;
  auto frames = frames_between(src.frame_times(), 0.0, 2.5, 0.5);
  SequenceOptions opt;
  opt.out_dir = (d / "frames").string();
  auto rep = render_sequence(scene, src, spec, frames, opt);
  CHECK(rep.rendered == 6);
  CHECK(rep.skipped == 0);
  for (int k = 0; k < 6; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    Image img = read_png((d / "frames" / name).string());
    CHECK(img.width == 200);
    CHECK(img.height == 120);
  }
  CHECK(!fs::exists(d / "frames" / "frame_00006.png"));
  // The spec written beside the frames reads back as the same spec.
  RenderSpec back = read_spec((d / "frames" / "render.json").string());
  CHECK(back.colour == ColourField::damage);
  CHECK(back.range == Range{0.0, 1.0});
  CHECK(back.width == 200);
  CHECK(back.camera == "iso");
  // Nothing partial left behind.
  for (const auto& e : fs::directory_iterator(d / "frames"))
    CHECK(e.path().string().find(".partial") == std::string::npos);

  // Resume: a frame removed is redrawn, the others skipped.
  fs::remove(d / "frames" / "frame_00003.png");
  rep = render_sequence(scene, src, spec, frames, opt);
  CHECK(rep.rendered == 1);
  CHECK(rep.skipped == 5);
  opt.force = true;
  CHECK(render_sequence(scene, src, spec, frames, opt).rendered == 6);
  // Another spec into the same folder is refused without --force.
  opt.force = false;
  RenderSpec other = spec;
  other.camera = "top";
  CHECK_THROWS_WITH(render_sequence(scene, src, other, frames, opt), Catch::Contains("different spec"));
  // With --force, a shorter sequence removes the old extra frames.
  opt.force = true;
  render_sequence(scene, src, other, frames_between(src.frame_times(), 0.0, 1.0, 0.5), opt);
  CHECK(fs::exists(d / "frames" / "frame_00002.png"));
  CHECK(!fs::exists(d / "frames" / "frame_00003.png"));
}

TEST_CASE("render_sequence: the inset can draw a record other than the source's", "[render]") {
  fs::path d = scratch("inset_record");
  const std::string run = (d / "run.h5").string();
  test::write_tiny_run(run, 6);
  RunReader reader(run);
  SceneModel scene = scene_from_run(reader);
  RunFrames src(reader);
  RenderSpec spec;
  spec.width = 480;  // room for the inset's plot at the default text size
  spec.height = 300;
  spec.inset = true;
  const auto frames = frames_between(src.frame_times(), 1.0, 1.0, 0.0);
  REQUIRE(frames.size() == 1);
  auto render_with = [&](const LoadCurve& curve, const std::string& name) {
    SequenceOptions opt;
    opt.single_path = (d / name).string();
    opt.inset_curve = curve;
    render_sequence(scene, src, spec, frames, opt);
    return read_png(opt.single_path);
  };
  const LoadCurve own = src.loads();
  REQUIRE(own.pushed_length.size() > 2);
  const Image from_source = render_with({}, "source.png");
  // The source's own record given explicitly: the same picture, pixel for pixel.
  CHECK(from_source.rgba == render_with(own, "same.png").rgba);
  // Another record (twice as long, the load turned over): only the inset
  // changes, so every changed pixel is in the image's lower right quarter.
  LoadCurve other = own;
  for (size_t k = 0; k < other.force.size(); ++k) {
    other.pushed_length[k] *= 2.0;
    other.force[k] = own.force[other.force.size() - 1 - k] + 1.0;
  }
  const Image from_other = render_with(other, "other.png");
  int changed = 0, changed_outside = 0;
  for (int y = 0; y < from_other.height; ++y)
    for (int x = 0; x < from_other.width; ++x)
      if (std::memcmp(from_other.at(x, y), from_source.at(x, y), 3) != 0) {
        ++changed;
        if (x < from_other.width / 2 || y < from_other.height / 2) ++changed_outside;
      }
  CHECK(changed > 20);
  CHECK(changed_outside == 0);
  // Without spec.inset no record is drawn, whatever opt.inset_curve holds.
  spec.inset = false;
  const Image none = render_with({}, "none.png");
  CHECK(render_with(other, "none_other.png").rgba == none.rgba);
  CHECK(none.rgba != from_source.rgba);
}

TEST_CASE("render specs: JSON keys, custom cameras and one-line errors", "[render]") {
  RenderSpec s = parse_spec(R"({"width": 640, "height": 360, "camera": {"eye": [1, -5, 2], "target": [1, 0, 0]},
                                "color": "elevation", "range": [-0.1, 0.5], "inset": true})", "spec.json");
  CHECK(s.camera == "custom");
  CHECK(s.custom_camera.eye.y() == -5);
  CHECK(s.colour == ColourField::elevation);
  REQUIRE(s.range);
  CHECK(s.range->hi == 0.5);
  CHECK_THROWS_WITH(parse_spec(R"({"colur": "damage"})", "spec.json"), Catch::Contains("unknown key 'colur'"));
  CHECK_THROWS_WITH(parse_spec(R"({"camera": "front"})", "spec.json"), Catch::Contains("unknown camera 'front'"));
  CHECK_THROWS_WITH(parse_spec(R"({"range": [1, 0]})", "spec.json"), Catch::Contains("empty"));
  CHECK_THROWS_WITH(parse_spec(R"({"camera": {"eye": [0, 0, 5], "target": [0, 0, 0], "up": [0, 0, 1]}})", "s"),
                    Catch::Contains("parallel"));
  CHECK_THROWS_WITH(parse_spec("{", "spec.json"), Catch::Contains("not valid JSON"));
  CHECK_THROWS_AS(parse_field("colour"), Error);
}

TEST_CASE("bad input: not a run file, a frame that does not fit the scene", "[render]") {
  fs::path d = scratch("bad");
  write_file(d / "junk.h5", "not hdf5");
  CHECK_THROWS_AS(RunReader((d / "junk.h5").string()), Error);
  auto t = test::tiny_scene();
  RunFrame f = t.frame;
  f.position.pop_back();
  CHECK_THROWS_WITH(check_frame(t.scene, f), Catch::Contains("positions"));
  MemoryFrames src;
  src.frames = {f};
  CHECK_THROWS_AS(resolve_sequence(t.scene, src, RenderSpec{}, {{0, 0, -1}}), Error);
}
