#include "ice/util/atomic_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <filesystem>

#include "ice/types.hpp"

namespace ice {

AtomicPath::AtomicPath(std::string target) : target_(std::move(target)) {
  namespace fs = std::filesystem;
  fs::path dir = fs::path(target_).parent_path();
  if (dir.empty()) dir = ".";
  if (!fs::is_directory(dir)) throw Error("output folder '" + dir.string() + "' does not exist");
  if (access(dir.c_str(), W_OK) != 0) throw Error("output folder '" + dir.string() + "' is not writable");
  if (fs::is_directory(target_)) throw Error("output '" + target_ + "' is a folder");
  // Same folder as the target, so the rename is atomic; pid keeps parallel runs apart.
  temp_ = target_ + ".partial-" + std::to_string(getpid());
}

AtomicPath::~AtomicPath() {
  if (!committed_) std::remove(temp_.c_str());
}

void AtomicPath::commit() {
  if (std::rename(temp_.c_str(), target_.c_str()) != 0)
    throw Error("cannot rename '" + temp_ + "' to '" + target_ + "'");
  committed_ = true;
}

}  // namespace ice
