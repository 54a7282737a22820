// When the physics stages run their loops in parallel.
#pragma once
#include <omp.h>

namespace ice {
// Loops over fewer items than this run serially: a parallel region costs
// more than it saves on tiny models. Results are identical either way.
// (At 2048 the 1 422-element sheet ran its body stages serially and gained
// nothing from a second thread; at 512 it runs 1.45x faster on two.)
inline constexpr int parallel_threshold = 512;
// The same for loops over contact pairs that reach the exact overlap (about
// 1 us each): a parallel region pays for itself from a few tens of them.
// Below it (stacks of a few blocks, unit tests) forking threads every step
// cost more than the work, and much more on a machine running other jobs.
inline constexpr int parallel_pair_threshold = 64;

// Calls f(share) for each share 0 .. shares - 1, share t on thread t modulo
// the threads of the region (all on the calling thread when !parallel). For
// work split by ownership (ContactWorkspace's thread shares): a thread takes
// the same share in every pass, so what one pass writes the next reads from
// its own core's caches.
template <class F>
void for_each_share(int shares, bool parallel, F&& f) {
#pragma omp parallel if (parallel)
  {
    const int nt = omp_get_num_threads();
    for (int share = omp_get_thread_num(); share < shares; share += nt) f(share);
  }
}
}  // namespace ice
