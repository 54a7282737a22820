// The exact overlaps of a real rubble pile's touching pairs, in cache: the
// pairs of a Saarinen checkpoint (tests/bench/real_case.sh makes them) that
// touch after STEPS steps, their world shapes and crushing cuts taken out
// and intersected again and again, as the narrow phase does
// (intersect_cut for a crushed pair, intersect for the others). For work on
// the overlap kernel: the cost per pair of the pairs the run really has
// (docs/performance.md, "Where the rubble-phase step goes, by pair kind"),
// without the rest of the step, and a checksum of the results that any
// change of the kernel meant to be exact must keep.
//
//   bench_crushed_pairs CHECKPOINT [STEPS] [SECONDS]     (defaults 20, 2)
//
// Prints one JSON object: the pairs by kind, ns per pair of each kind, and
// the checksum (FNV-1a over each overlap's volume, centroid and area vector).
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "checkpoint_scene.hpp"
#include "contact/world_shape.hpp"
#include "ice/step.hpp"
#include "ice/workspace.hpp"

using namespace ice;

namespace {

struct Pair {
  int a, b;
  bool cut;  // crushed: intersect_cut with `plane` on body a (cut_a) or b
  bool cut_a;
  Plane plane;
};

std::uint64_t add_bits(std::uint64_t h, const Overlap& o) {
  const double v[] = {o.volume, o.centroid.x(), o.centroid.y(), o.centroid.z(),
                      o.area_vector_a.x(), o.area_vector_a.y(), o.area_vector_a.z()};
  return bench::fnv1a(h, v, sizeof(v));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: bench_crushed_pairs CHECKPOINT [STEPS] [SECONDS]\n";
    return 2;
  }
  try {
    const long steps = argc > 2 ? std::stol(argv[2]) : 20;
    const double seconds = argc > 3 ? std::stod(argv[3]) : 2.0;
    auto [m, s] = bench::load_checkpoint_scene(argv[1]);
    Workspace w;
    w.resize(m);
    for (long k = 0; k < steps; ++k) step(m, s, w);
    // The pairs that touch now, with the cut each carries into the next step.
    const int n = m.body_count();
    std::vector<ConvexPolyhedron> world(n);
    std::vector<BoundingSphere> sphere(n);
    for (int i = 0; i < n; ++i) {
      update_world_shape(m.shape[i], s.orientation[i].toRotationMatrix(), s.position[i], world[i]);
      sphere[i] = bounding_sphere(world[i]);
    }
    std::vector<Pair> pairs;
    for (const ContactPair& h : s.contacts) {
      Pair p{h.a, h.b, h.cut_body >= 0, h.cut_body == 0, Plane{}};
      if (p.cut) {
        const int cb = p.cut_a ? h.a : h.b;
        p.plane.normal = s.orientation[cb].toRotationMatrix() * h.cut_normal;
        p.plane.offset = h.cut_offset + p.plane.normal.dot(s.position[cb]);
      }
      pairs.push_back(p);
    }
    auto overlap = [&](const Pair& p) {
      UncutOverlap uncut;
      return p.cut ? intersect_cut(world[p.a], world[p.b], p.plane, p.cut_a, sphere[p.a], sphere[p.b], uncut)
                   : intersect(world[p.a], world[p.b], sphere[p.a], sphere[p.b]);
    };
    // Each kind timed on its own, repeated for the given time.
    std::uint64_t checksum = bench::fnv1a_start;
    for (const Pair& p : pairs) checksum = add_bits(checksum, overlap(p));
    double ns[2] = {0.0, 0.0};
    long count[2] = {0, 0};
    for (int kind = 0; kind < 2; ++kind) {
      std::vector<Pair> some;
      for (const Pair& p : pairs)
        if (p.cut == (kind == 1)) some.push_back(p);
      count[kind] = static_cast<long>(some.size());
      if (some.empty()) continue;
      double sink = 0.0;
      long calls = 0;
      const auto start = std::chrono::steady_clock::now();
      double elapsed = 0.0;
      do {
        for (const Pair& p : some) sink += overlap(p).volume;
        calls += count[kind];
        elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      } while (elapsed < seconds / 2);
      ns[kind] = 1e9 * elapsed / static_cast<double>(calls);
      if (sink == -1.0) std::printf("%g", sink);  // (keeps the calls)
    }
    std::printf("{\"checkpoint\": \"%s\", \"t_s\": %.4f, \"pairs\": %zu, \"uncut\": %ld, \"crushed\": %ld,\n"
                " \"ns_per_uncut_pair\": %.1f, \"ns_per_crushed_pair\": %.1f, \"checksum\": \"%016llx\"}\n",
                argv[1], s.time, pairs.size(), count[0], count[1], ns[0], ns[1],
                static_cast<unsigned long long>(checksum));
  } catch (const std::exception& e) {
    std::cerr << "bench_crushed_pairs: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
