// Thread shares of the contact passes (ContactWorkspace::shares): speed
// only, a body or a pair is computed the same on any thread.
//
// A cache line one core wrote costs the other about 200 ns to read on
// this class of machine, more than a miss to memory (about 180 ns;
// tests/bench/bench_core_to_core.cpp, docs/performance.md). With a dynamic schedule, each pass
// over the pairs read the slots and world shapes the other core had just
// written. So the bodies are split once into slabs of space, one per
// thread, and every per-body and per-pair pass gives a thread its own
// share: what one pass writes the next reads from the same core's caches.
#pragma once
#include <cstdint>
#include <vector>

#include "ice/model.hpp"
#include "ice/state.hpp"
#include "ice/workspace.hpp"
#include "util/parallel.hpp"

namespace ice {

// Assigns the thread shares, one per OpenMP thread: slabs along the longest
// axis of the box around the moving bodies of live candidates, with equal
// expected narrow-phase cost. Kept for share_refresh_steps steps (the
// bodies move little in that time, and a share a little off costs only
// balance), then assigned again. Needs cw.live, need_world, history_of.
void assign_thread_shares(const Model& m, const State& s, ContactWorkspace& cw);

// One accumulator per share, each on its own cache line (a counter two
// cores bump in turn would cost a line transfer per bump).
template <class T>
struct alignas(64) ShareLocal {
  T value{};
};

// Calls f(i) for every body i, each thread for the bodies of its own share
// (ascending within a share).
template <class F>
void for_each_body_by_share(const ContactWorkspace& cw, bool parallel, F&& f) {
  for_each_share(cw.shares, parallel, [&](int share) {
    for (int e = cw.share_body_start[share]; e < cw.share_body_start[share + 1]; ++e) f(cw.share_bodies[e]);
  });
}

// Pairs ahead at which for_each_live_by_share_ahead calls `ahead` (far
// enough for a line to arrive from the other core's cache, about 200 ns,
// while the pairs between are computed; 4 and 8 measured the same).
inline constexpr std::int64_t live_lookahead = 4;

// Calls f(share, k) for every live candidate k in cw.live_order, each
// thread for the pairs of its own share (a pair's share is its body a's),
// and before pair k, ahead(k2) for the pair k2 that comes live_lookahead
// pairs later in the same share (to prefetch its data: docs/performance.md,
// "Prefetching the pairs").
template <class Ahead, class F>
void for_each_live_by_share_ahead(const ContactWorkspace& cw, bool parallel, Ahead&& ahead, F&& f) {
  for_each_share(cw.shares, parallel, [&](int share) {
    const std::int64_t end = cw.share_live_start[share + 1];
    for (std::int64_t i = cw.share_live_start[share]; i < end; ++i) {
      if (i + live_lookahead < end) ahead(cw.live_order[i + live_lookahead]);
      f(share, cw.live_order[i]);
    }
  });
}

}  // namespace ice
