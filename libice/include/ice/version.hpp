// The code version written into every output file (/ attribute code_version).
#pragma once

namespace ice {

inline constexpr const char* code_version() { return "ice-fdem 0.1.0"; }

// The git commit the binary was built from, "+changes" appended when its
// code differed from that commit; "unknown" outside a git checkout. Written
// beside code_version into every output file (/ attribute code_commit).
const char* code_commit();

}  // namespace ice
