// A number as messages and reports print it: std::ostream's shortest form
// at `precision` significant digits (6, the stream's default).
#pragma once
#include <iomanip>
#include <sstream>
#include <string>

namespace ice {

inline std::string fmt(double v, int precision = 6) {
  std::ostringstream o;
  o << std::setprecision(precision) << v;
  return o.str();
}

}  // namespace ice
