#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <chrono>
#include <fstream>
#include <iterator>
#include <thread>
#include <unistd.h>

#include "ice/util/atomic_file.hpp"
#include "ice/util/h5.hpp"

namespace fs = std::filesystem;

static std::string temp_file(const std::string& name) {
  return (fs::temp_directory_path() / ("ice_test_util_" + name)).string();
}

TEST_CASE("h5 datasets, strings and attributes round trip exactly") {
  const std::string path = temp_file("roundtrip.h5");
  std::vector<double> d(5000);
  for (size_t i = 0; i < d.size(); ++i) d[i] = 1.0 / (1.0 + static_cast<double>(i));
  {
    auto f = ice::h5::File::create(path);
    f.write("/a/b/values", d, {1000, 5});
    f.write<std::int32_t>("/a/ints", {1, -2, 3});
    f.write<double>("/scalar", {2.5}, {});
    f.write_string("/text", "{\"key\": 1}");
    f.set_attribute("/", "format", "ice-test");
  }
  auto f = ice::h5::File::open_read(path);
  std::vector<hsize_t> dims;
  CHECK(f.read<double>("/a/b/values", &dims) == d);
  CHECK(dims == std::vector<hsize_t>{1000, 5});
  CHECK(f.read<std::int32_t>("/a/ints") == std::vector<std::int32_t>{1, -2, 3});
  CHECK(f.read<double>("/scalar") == std::vector<double>{2.5});
  CHECK(f.read_string("/text") == "{\"key\": 1}");
  CHECK(f.attribute("/", "format") == "ice-test");
  CHECK(f.attribute("/", "missing").empty());
  CHECK(f.exists("/a/b/values"));
  CHECK_FALSE(f.exists("/a/c/values"));
  CHECK_THROWS_AS(f.read<double>("/nope"), ice::Error);
  fs::remove(path);
}

TEST_CASE("h5 appender grows a dataset row by row") {
  const std::string path = temp_file("append.h5");
  {
    auto f = ice::h5::File::create(path);
    ice::h5::Appender<double> a(f, "/loads/force", {2, 3}, 4);
    for (int r = 0; r < 10; ++r) {
      std::vector<double> row(6, static_cast<double>(r));
      a.append(row.data());
    }
    CHECK(a.rows() == 10);
  }
  auto f = ice::h5::File::open_read(path);
  std::vector<hsize_t> dims;
  auto v = f.read<double>("/loads/force", &dims);
  REQUIRE(dims == std::vector<hsize_t>{10, 2, 3});
  CHECK(v[6 * 7 + 5] == 7.0);
  fs::remove(path);
}

TEST_CASE("h5 reports a file that is not HDF5 with an error naming it") {
  const std::string path = temp_file("garbage.h5");
  std::ofstream(path) << "not an hdf5 file";
  try {
    ice::h5::File::open_read(path);
    FAIL("no error");
  } catch (const ice::Error& e) {
    CHECK(std::string(e.what()).find(path) != std::string::npos);
  }
  fs::remove(path);
}

TEST_CASE("AtomicPath leaves the target untouched unless committed") {
  const std::string target = temp_file("atomic.txt");
  std::ofstream(target) << "good";
  {
    ice::AtomicPath p(target);
    std::ofstream(p.temporary()) << "partial";
  }  // not committed: the partial file is removed, the good one stays
  std::ifstream in(target);
  std::string s;
  in >> s;
  CHECK(s == "good");
  CHECK_FALSE(fs::exists(target + ".partial-" + std::to_string(::getpid())));
  {
    ice::AtomicPath p(target);
    std::ofstream(p.temporary()) << "new";
    p.commit();
  }
  std::ifstream in2(target);
  in2 >> s;
  CHECK(s == "new");
  fs::remove(target);
  CHECK_THROWS_AS(ice::AtomicPath("/nonexistent-folder/x.h5"), ice::Error);
}

static std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST_CASE("h5 files of the same data are byte-identical (no timestamps)") {
  auto write = [](const std::string& path) {
    auto f = ice::h5::File::create(path);
    f.write<double>("/g/x", std::vector<double>(10000, 1.5), {5000, 2});
    f.write_string("/g/s", "text");
    ice::h5::Appender<float> a(f, "/frames/p", {3});
    float row[3] = {1, 2, 3};
    a.append(row);
  };
  const std::string a = temp_file("same_a.h5"), b = temp_file("same_b.h5");
  write(a);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a timestamp would differ
  write(b);
  CHECK(file_bytes(a) == file_bytes(b));
  fs::remove(a);
  fs::remove(b);
}
