// The code version written into every output file (/ attribute code_version).
#pragma once

namespace ice {

inline constexpr const char* code_version() { return "ice-fdem 0.1.0"; }

}  // namespace ice
