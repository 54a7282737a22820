// When the physics stages run their loops in parallel.
#pragma once

namespace ice {
// Loops over fewer items than this run serially: a parallel region costs
// more than it saves on tiny models. Results are identical either way.
// (At 2048 the 1 422-element sheet ran its body stages serially and gained
// nothing from a second thread; at 512 it runs 1.45x faster on two.)
inline constexpr int parallel_threshold = 512;
}  // namespace ice
