// icerender frame rate for the paper's two mesh sizes (1 422 and 36 709
// elements on the 4.6 m x 17.5 m sheet, h = 0.045 m) with the inclined plane
// and the ice cover, 1280 x 720, iso camera, 4x multisampling.
//   draw:  upload poses + colours, draw, read back; with and without
//          multisampling and edge lines
//   frame: + colour field, overlays (colour bar, labels, F-L inset) and PNG file
// items_per_second = frames per second.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>

#include "ice/mesh.hpp"
#include "icerender/sequence.hpp"

using namespace ice;
using namespace ice::render;

namespace {

struct Bench {
  SceneModel scene;
  RunFrame frame;
  LoadCurve curve;
};

// The sheet from make_sheet_mesh (few Lloyd iterations: the cell count and
// shapes are what matter here), floating at its draft, partly broken; a 50
// degree plane at x = 0 and a cover block each side.
std::unique_ptr<Bench> make_bench(int elements) {
  auto b = std::make_unique<Bench>();
  MeshOptions o;
  o.elements = elements;
  o.thickness = 0.045;
  o.lloyd_max_iterations = 5;
  SheetMesh mesh = make_sheet_mesh(rect_outline(4.6, 17.5), o);
  std::vector<Vec3> pos;
  const double z0 = -0.04185, z1 = z0 + 0.045;
  for (const auto& cell : mesh.cells) {
    Vec3 c;
    b->scene.shapes.push_back(centred_prism(cell, z0, z1, &c));
    b->scene.roles.push_back(BodyRole::ice);
    pos.push_back(c);
  }
  for (const auto& bc : mesh.beam_cells) b->scene.beams.push_back({bc[0], bc[1]});
  Vec3 c;
  b->scene.shapes.push_back(centred_prism({{0.3, -2.3}, {0.3, 2.3}, {-1.0, 2.3}, {-1.0, -2.3}}, -0.6, 0.9, &c));
  b->scene.roles.push_back(BodyRole::structure);
  pos.push_back(c);
  for (double side : {-1.0, 1.0}) {
    double y0 = side * 2.345, y1 = side * 4.0;
    if (side < 0) std::swap(y0, y1);
    b->scene.shapes.push_back(centred_prism({{0.0, y0}, {17.5, y0}, {17.5, y1}, {0.0, y1}}, z0, z1, &c));
    b->scene.roles.push_back(BodyRole::ice_cover);
    pos.push_back(c);
  }
  b->frame = rest_frame(b->scene, pos, 100.0);
  // Lift and tilt the first metre of ice (ride-up), break its beams.
  for (size_t i = 0; i < mesh.cells.size(); ++i) {
    if (pos[i].x() < 1.0) {
      b->frame.position[i].z() += 0.3 * (1.0 - pos[i].x());
      b->frame.orientation[i] = Quat(Eigen::AngleAxisd(0.6, Vec3(0, 1, 0)));
      b->frame.velocity[i] = Vec3(0.02, 0, 0.05);
    }
  }
  for (size_t k = 0; k < mesh.beam_cells.size(); ++k)
    b->frame.beam_damage[k] = pos[mesh.beam_cells[k][0]].x() < 1.0 ? 1.0f : 0.0f;
  for (int i = 0; i <= 1000; ++i) {
    b->curve.pushed_length.push_back(0.005 * i);
    b->curve.force.push_back(1000 * std::abs(std::sin(0.01 * i)));
  }
  return b;
}

Bench& bench(int elements) {
  static std::map<int, std::unique_ptr<Bench>> cache;
  auto& p = cache[elements];
  if (!p) p = make_bench(elements);
  return *p;
}

void BM_RenderDraw(benchmark::State& state) {
  Bench& b = bench(static_cast<int>(state.range(0)));
  const Box box = scene_box(b.scene, b.frame);
  Renderer r(b.scene, 1280, 720, static_cast<int>(state.range(1)));
  const Camera cam = preset_camera(CameraPreset::iso, box, 1280.0 / 720);
  const auto colours = body_colours(b.scene, b.frame, ColourField::fragment, {0, 1});
  DrawOptions opt;
  opt.edges = state.range(2) != 0;
  for (auto _ : state) {
    Image img = r.draw(b.frame, colours, cam, box, opt);
    benchmark::DoNotOptimize(img.rgba.data());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["bodies"] = b.scene.body_count();
}

void BM_RenderFrameToPng(benchmark::State& state) {
  Bench& b = bench(static_cast<int>(state.range(0)));
  MemoryFrames src;
  src.frames = {b.frame};
  src.curve = b.curve;
  RenderSpec spec;
  spec.colour = ColourField::damage;
  spec.inset = true;
  ResolvedSequence res = resolve_sequence(b.scene, src, spec, {{0, b.frame.time, -1}});
  auto r = make_renderer(b.scene, spec, res);
  const std::string out = (std::filesystem::temp_directory_path() / "bench_render_frame.png").string();
  for (auto _ : state) write_png(out, render_frame(*r, b.scene, b.frame, spec, res, 0, b.curve));
  std::filesystem::remove(out);
  state.SetItemsProcessed(state.iterations());
}

void BM_RendererSetup(benchmark::State& state) {
  Bench& b = bench(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    Renderer r(b.scene, 1280, 720, 4);
    benchmark::DoNotOptimize(&r);
  }
}

}  // namespace

// Args: elements, multisampling (1 or 4), edges (0/1).
BENCHMARK(BM_RenderDraw)->ArgsProduct({{1422, 36709}, {1, 4}, {0, 1}})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_RenderFrameToPng)->Arg(1422)->Arg(36709)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_RendererSetup)->Arg(1422)->Arg(36709)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK_MAIN();
