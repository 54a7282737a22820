// icemesh speed on the paper's 4.6 m x 17.5 m x 0.045 m sheet: the coarse
// (1 422) and fine (36 709 elements) meshes, and writing the mesh file.
// Record results in docs/performance.md, "Meshing (icemesh)".
#include <benchmark/benchmark.h>

#include <filesystem>

#include "ice/mesh.hpp"

namespace {

ice::SheetMesh paper_mesh(int n) {
  ice::MeshOptions o;
  o.thickness = 0.045;
  o.elements = n;
  o.seed = 1;
  return ice::make_sheet_mesh(ice::rect_outline(4.6, 17.5), o);
}

void BM_mesh_paper_sheet(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  ice::SheetMesh m;
  for (auto _ : state) {
    m = paper_mesh(n);
    benchmark::DoNotOptimize(m.cells.data());
  }
  const ice::MeshQuality q = ice::mesh_quality(m);
  state.counters["cells"] = q.cells;
  state.counters["beams"] = q.beams;
  state.counters["3n-3-boundary"] = q.expected_beams;
  state.counters["lloyd_iterations"] = m.lloyd_iterations;
  state.counters["final_move_per_l"] = m.lloyd_final_move / q.element_size;
  state.counters["cells_per_s"] = benchmark::Counter(static_cast<double>(q.cells) * state.iterations(),
                                                     benchmark::Counter::kIsRate);
}
BENCHMARK(BM_mesh_paper_sheet)->Arg(1422)->Arg(36709)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();

void BM_write_mesh(benchmark::State& state) {
  const ice::SheetMesh m = paper_mesh(static_cast<int>(state.range(0)));
  const std::string path = (std::filesystem::temp_directory_path() / "bench_mesh.h5").string();
  for (auto _ : state) ice::write_mesh(path, m);
  std::filesystem::remove(path);
  std::filesystem::remove(ice::xdmf_path_for(path));
  state.counters["cells"] = m.cell_count();
}
BENCHMARK(BM_write_mesh)->Arg(1422)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
