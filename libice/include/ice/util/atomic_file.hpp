// Good results are never overwritten by partial ones: write to a temporary
// name beside the target and rename over it only when complete.
#pragma once
#include <string>

namespace ice {

class AtomicPath {
 public:
  // Checks that the target's folder exists and is writable (ice::Error naming it otherwise).
  explicit AtomicPath(std::string target);
  ~AtomicPath();  // removes the temporary if commit() was not called
  AtomicPath(const AtomicPath&) = delete;
  AtomicPath& operator=(const AtomicPath&) = delete;
  const std::string& temporary() const { return temp_; }
  const std::string& target() const { return target_; }
  void commit();  // rename temporary -> target

 private:
  std::string target_, temp_;
  bool committed_ = false;
};

}  // namespace ice
