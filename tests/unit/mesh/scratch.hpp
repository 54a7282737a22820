// A scratch file for the mesh tests: one folder per process, because ctest
// runs the test cases of one executable as parallel processes.
#pragma once
#include <unistd.h>

#include <filesystem>
#include <string>

namespace ice::test {

inline std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::path(ICE_BINARY_DIR) / "test_scratch" / ("mesh_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d / name;
}

}  // namespace ice::test
