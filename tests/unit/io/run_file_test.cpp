// Run file: write a tiny run with RunWriter, read it back with RunReader.
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "ice/run_file.hpp"
#include "ice/util/h5.hpp"
#include "unit/io/tiny_model.hpp"

using namespace ice;

namespace {
std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("ice_io_test_" + std::to_string(getpid()) + "_" + name)).string();
}
}  // namespace

TEST_CASE("run file round trip: model, frames, loads, energy", "[io][run_file]") {
  const Model m = test::tiny_model();
  const std::string path = temp_path("roundtrip.h5");
  {
    RunWriter w(path, m, "{\"answer\": 42}");
    for (int k = 0; k < 5; ++k) {
      const State s = test::tiny_state(m, k);
      w.write_sample(m, s);
      if (k % 2 == 0) w.write_frame(m, s);
    }
    w.set_status("complete");
    w.close();
  }
  RunReader r(path);
  CHECK(r.status() == "complete");
  CHECK(r.case_json() == "{\"answer\": 42}");
  REQUIRE(r.body_count() == 3);
  CHECK(r.kinds() == m.kind);
  CHECK(r.roles() == m.role);
  CHECK(r.structure_of() == m.structure_of);
  CHECK(r.masses() == m.mass);
  CHECK(r.initial_positions() == m.initial_position);
  REQUIRE(r.beams().size() == 1);
  CHECK(r.beams()[0] == std::array<int, 2>{0, 1});
  CHECK(r.structure_names() == std::vector<std::string>{"plane"});
  CHECK(r.structure_widths() == std::vector<double>{4.6});
  const auto shapes = r.shapes();
  REQUIRE(shapes.size() == 3);
  for (size_t i = 0; i < 3; ++i) {
    CHECK(shapes[i].vertices == m.shape[i].vertices);
    CHECK(shapes[i].faces == m.shape[i].faces);
    for (size_t f = 0; f < shapes[i].planes.size(); ++f) {
      CHECK((shapes[i].planes[f].normal - m.shape[i].planes[f].normal).norm() < 1e-15);
      CHECK(shapes[i].planes[f].offset == Approx(m.shape[i].planes[f].offset).margin(1e-15));
    }
  }

  REQUIRE(r.frame_count() == 3);
  CHECK(r.frame_times() == std::vector<double>{test::tiny_state(m, 0).time, test::tiny_state(m, 2).time,
                                                test::tiny_state(m, 4).time});
  const RunFrame f = r.frame(2);
  const State s4 = test::tiny_state(m, 4);
  CHECK(f.time == s4.time);
  CHECK(f.pushed_length == s4.pushed_length);
  REQUIRE(f.position.size() == 3);
  for (size_t i = 0; i < 3; ++i) {
    // float32 storage: relative 1e-7.
    CHECK((f.position[i] - s4.position[i]).norm() < 1e-6);
    CHECK((f.velocity[i] - s4.velocity[i]).norm() < 1e-6);
    CHECK(std::abs(f.orientation[i].w() - s4.orientation[i].w()) < 1e-7);
    CHECK((f.orientation[i].vec() - s4.orientation[i].vec()).norm() < 1e-7);
  }
  CHECK(f.beam_damage == std::vector<float>{0.5f});
  CHECK_THROWS_AS(r.frame(3), Error);

  const LoadRecord L = r.loads();
  REQUIRE(L.time.size() == 5);
  for (int k = 0; k < 5; ++k) {
    const State s = test::tiny_state(m, k);
    CHECK(L.time[static_cast<size_t>(k)] == s.time);
    CHECK(L.pushed_length[static_cast<size_t>(k)] == s.pushed_length);
    CHECK(L.force[static_cast<size_t>(k)].at(0) == s.structure_force[0]);
    CHECK(L.moment[static_cast<size_t>(k)].at(0) == s.structure_moment[0]);
    CHECK(L.broken_beams[static_cast<size_t>(k)] == s.broken_beams);
  }
  const auto E = r.energy();
  CHECK(E.size() == energy_terms(EnergyLedger{}).size());
  CHECK(E.at("kinetic") == std::vector<double>{1, 2, 3, 4, 5});
  CHECK(E.at("driven_work") == std::vector<double>{0, 2, 4, 6, 8});

  // The world vertices of frame 2, body 0, vertex 7 = R p + x.
  h5::File h = h5::File::open_read(path);
  std::vector<hsize_t> dims;
  const auto vp = h.read<float>("/frames/vertex_position", &dims);
  REQUIRE(dims == std::vector<hsize_t>{3, 24, 3});
  const Vec3 expect = s4.orientation[0] * m.shape[0].vertices[7] + s4.position[0];
  const size_t o = (2 * 24 + 7) * 3;
  CHECK((Vec3(vp[o], vp[o + 1], vp[o + 2]) - expect).norm() < 1e-6);
  std::filesystem::remove(path);
}

TEST_CASE("run file: reopen cuts frames and samples to a checkpoint's counts", "[io][run_file]") {
  const Model m = test::tiny_model();
  const std::string path = temp_path("reopen.h5");
  {
    RunWriter w(path, m, "{}");
    for (int k = 0; k < 6; ++k) {
      w.write_frame(m, test::tiny_state(m, k));
      w.write_sample(m, test::tiny_state(m, k));
    }
    w.set_status("interrupted");
  }
  {
    auto w = RunWriter::reopen(path, m, 3, 4);
    CHECK(w->frames() == 3);
    CHECK(w->samples() == 4);
    w->write_frame(m, test::tiny_state(m, 10));
    w->close();
  }
  RunReader r(path);
  CHECK(r.status() == "running");
  REQUIRE(r.frame_count() == 4);
  CHECK(r.frame(3).time == test::tiny_state(m, 10).time);
  CHECK(r.frame(2).time == test::tiny_state(m, 2).time);
  CHECK(r.loads().time.size() == 4);
  std::filesystem::remove(path);
}

TEST_CASE("run file: a writer killed after a flush leaves the flushed frames readable", "[io][run_file]") {
  const Model m = test::tiny_model();
  const std::string path = temp_path("killed.h5");
  const pid_t pid = fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    // Child: write 4 frames, flush, write more, then die without closing.
    RunWriter w(path, m, "{}");
    for (int k = 0; k < 4; ++k) {
      w.write_frame(m, test::tiny_state(m, k));
      w.write_sample(m, test::tiny_state(m, k));
    }
    w.flush();
    for (int k = 4; k < 7; ++k) w.write_frame(m, test::tiny_state(m, k));
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  RunReader r(path);
  CHECK(r.status() == "running");
  CHECK(r.frame_count() >= 4);
  CHECK(r.frame(3).time == test::tiny_state(m, 3).time);
  CHECK(r.loads().time.size() >= 4);
  std::filesystem::remove(path);
}

TEST_CASE("run file: garbage, truncated and foreign files give one clear error", "[io][run_file]") {
  const std::string garbage = temp_path("garbage.h5");
  std::ofstream(garbage) << "this is not HDF5\n";
  try {
    RunReader r(garbage);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find(garbage) != std::string::npos);
  }
  CHECK_THROWS_AS(RunReader(temp_path("does_not_exist.h5")), Error);

  // A valid HDF5 file that is not a run file.
  const std::string foreign = temp_path("foreign.h5");
  {
    h5::File f = h5::File::create(foreign);
    f.write("/x", std::vector<double>{1, 2});
  }
  CHECK_THROWS_WITH(RunReader(foreign), Catch::Contains("not an icesim run file"));

  // A real run file cut in half.
  const Model m = test::tiny_model();
  const std::string good = temp_path("good.h5"), cut = temp_path("cut.h5");
  {
    RunWriter w(good, m, "{}");
    for (int k = 0; k < 50; ++k) w.write_frame(m, test::tiny_state(m, k));
    w.close();
  }
  const auto size = std::filesystem::file_size(good);
  {
    std::ifstream in(good, std::ios::binary);
    std::string bytes(size / 2, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    std::ofstream(cut, std::ios::binary) << bytes;
  }
  bool clear_error = false;
  try {
    RunReader r(cut);
    for (int k = 0; k < r.frame_count(); ++k) r.frame(k);
  } catch (const Error& e) {
    clear_error = std::string(e.what()).find(cut) != std::string::npos;
  }
  CHECK(clear_error);
  for (const auto& p : {garbage, foreign, good, cut}) std::filesystem::remove(p);
}

TEST_CASE("run file: xdmf sidecar lists every frame", "[io][run_file]") {
  const Model m = test::tiny_model();
  const std::string path = temp_path("xdmf.h5");
  {
    RunWriter w(path, m, "{}");
    for (int k = 0; k < 3; ++k) w.write_frame(m, test::tiny_state(m, k));
    w.close();
  }
  write_run_xdmf(path);
  const std::string x = std::filesystem::path(path).replace_extension(".xdmf").string();
  std::ifstream in(x);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t frames = 0;
  for (size_t p = text.find("<Time Value"); p != std::string::npos; p = text.find("<Time Value", p + 1)) ++frames;
  CHECK(frames == 3);
  CHECK(text.find("TopologyType=\"Triangle\" NumberOfElements=\"36\"") != std::string::npos);  // 3 boxes x 12
  CHECK(text.find("TopologyType=\"Polyline\"") != std::string::npos);
  std::filesystem::remove(path);
  std::filesystem::remove(x);
}
