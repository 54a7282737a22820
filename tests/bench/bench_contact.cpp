// Contact benchmarks (docs/performance.md, "Contact"), one thread:
//  - BM_ContactStep/N: broad phase check + narrow phase + forces per step on
//    a packed pile of N ice blocks (0.2 x 0.2 x 0.045 m, small random tilts,
//    neighbours overlapping by 20 um, on a fixed floor): items = touching
//    contact pairs, so items/s = contact-pair-steps per second per core;
//  - BM_BroadPhaseRebuild/N: one full rebuild, items = bodies;
//  - BM_NarrowRejected: the same pile with 1 mm gaps (bounding spheres
//    overlap, separating planes reject), items = candidate pairs;
//  - BM_NarrowOverlapping: items = touching pairs of the overlapping pile
//    (narrow phase + force law per pair, no broad phase; the rejected
//    candidates' time included);
//  - BM_NarrowOverlappingPairsOnly: the same without the rejected candidates;
//  - BM_NarrowOverlappingCvtPile: the same on a pile of CVT prisms (the
//    solver's ice elements) instead of boxes;
//  - BM_NarrowOverlappingKernelOnly: the geometry kernel's part of it;
//  - BM_NarrowOverlappingCvtPairsOnly, ...CvtKernelOnly: the same two for
//    the CVT pile;
//  - BM_NarrowSettledRubblePairsOnly, ...KernelOnly: the same two for a pile
//    of 1 000 CVT elements dropped into a box and settled by the solver
//    (about a minute to build, once per process);
//  - BM_ContactDampingSettledRubble: the contact damping stage on that pile
//    (contact_damping: mid-velocity estimate, final force pass, gather).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>
#include <vector>

#include "contact/contact.hpp"
#include "ice/mesh.hpp"
#include "ice/model.hpp"
#include "ice/state.hpp"
#include "ice/step.hpp"
#include "ice/time_step.hpp"

using namespace ice;

namespace {

Vec2 vertex_mean(const std::vector<Vec2>& plan) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& v : plan) c += v;
  return c / static_cast<double>(plan.size());
}

struct Pile {
  Model m;
  State s;
  Workspace w;
};

// Ten layers of the same CVT tessellation of a square (ice elements as the
// solver meshes them: mostly hexagonal prisms, 0.045 m thick), each cell
// grown by `grow` about its centroid so that neighbours overlap along their
// shared walls, layers overlapping by 20 um, small random tilts, on a fixed
// floor. The crushed contacts it settles into are what a rubble pile of
// ice elements gives the narrow phase.
Pile make_cvt_pile(int n, double grow) {
  Pile p;
  Model& m = p.m;
  m.switches.water = false;
  const int per_layer = n / 10;
  const double h = 0.045, cell = 0.2, side = cell * std::sqrt(static_cast<double>(per_layer));
  ice::MeshOptions o;
  o.thickness = h;
  o.elements = per_layer;
  o.seed = 1;
  const ice::SheetMesh mesh = ice::make_sheet_mesh(ice::rect_outline(side, side), o);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int floor = add_body(m, ConvexPolyhedron::box(Vec3(-1, -side, -0.5), Vec3(side + 1, side, 0)), 1.0,
                             BodyKind::fixed, BodyRole::structure);
  m.structures.push_back(Structure{"floor", StructureType::wall, {floor}, 1.0});
  m.structure_of[floor] = 0;
  for (int k = 0; k < 10; ++k)
    for (const auto& plan : mesh.cells) {
      const Vec2 c = vertex_mean(plan);
      std::vector<Vec2> grown;
      for (const Vec2& v : plan) grown.push_back(c + (1.0 + grow) * (v - c));
      const Mat3 R = (Eigen::AngleAxisd(0.002 * u(rng), Vec3::UnitX()) * Eigen::AngleAxisd(0.002 * u(rng), Vec3::UnitY()) *
                      Eigen::AngleAxisd(0.01 * u(rng), Vec3::UnitZ()))
                         .toRotationMatrix();
      const Vec3 at(c.x(), c.y(), (k + 0.5) * (h - 20e-6));
      const ConvexPolyhedron b = ConvexPolyhedron::prism(grown, -h / 2, h / 2);
      add_body(m, b.transformed(Mat3::Identity(), -Vec3(c.x(), c.y(), 0.0)).transformed(R, at), m.ice_density,
               BodyKind::dynamic, BodyRole::ice);
    }
  finalize(m);
  m.dt = 0.5 * stable_time_step(m);
  p.s = initial_state(m);
  p.w.resize(m);
  return p;
}

// A rubble pile settled by the solver: four layers of a CVT tessellation of
// 250 cells (0.2 m ice elements, 0.045 m thick), spread apart by 1.2 in
// plan, each layer shifted by up to 0.1 m, each block turned at random
// about the vertical and tilted by up to 0.15 rad, dropped from 0.06-0.33 m
// into a box with a fixed floor and walls, and run for 2.5 s (water off):
// at the end the fastest block moves at about 6 mm/s. (Ten stacked layers
// of 100 cells kept toppling for over 4 s.) Built once per process (about
// a minute of wall time on two cores) and copied to each benchmark.
const Pile& settled_rubble() {
  static const Pile pile = [] {
    Pile p;
    Model& m = p.m;
    m.switches.water = false;
    const int layers = 4, per_layer = 250;
    const double seconds = 2.5;
    const double h = 0.045, side = 0.2 * std::sqrt(static_cast<double>(per_layer)), spread = 1.2;
    ice::MeshOptions o;
    o.thickness = h;
    o.elements = per_layer;
    o.seed = 1;
    const ice::SheetMesh mesh = ice::make_sheet_mesh(ice::rect_outline(side, side), o);  // y in [-side/2, side/2]
    const double lo = -0.15, hi = spread * side + 0.15;
    auto wall = [&](const Vec3& a, const Vec3& b, const char* name) {
      const int i = add_body(m, ConvexPolyhedron::box(a, b), 1.0, BodyKind::fixed, BodyRole::structure);
      m.structures.push_back(Structure{name, StructureType::wall, {i}, 1.0});
      m.structure_of[i] = static_cast<int>(m.structures.size()) - 1;
    };
    wall(Vec3(lo - 0.2, lo - 0.2, -0.2), Vec3(hi + 0.2, hi + 0.2, 0), "floor");
    wall(Vec3(lo - 0.2, lo - 0.2, 0), Vec3(lo, hi + 0.2, 1.5), "wall x-");
    wall(Vec3(hi, lo - 0.2, 0), Vec3(hi + 0.2, hi + 0.2, 1.5), "wall x+");
    wall(Vec3(lo, lo - 0.2, 0), Vec3(hi, lo, 1.5), "wall y-");
    wall(Vec3(lo, hi, 0), Vec3(hi, hi + 0.2, 1.5), "wall y+");
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < layers; ++k) {
      const Vec2 shift(0.1 * u(rng), 0.1 * u(rng));
      for (const auto& plan : mesh.cells) {
        const Vec2 c = vertex_mean(plan);
        const ConvexPolyhedron b = ConvexPolyhedron::prism(plan, -h / 2, h / 2);
        const Mat3 R = (Eigen::AngleAxisd(pi * u(rng), Vec3::UnitZ()) *
                        Eigen::AngleAxisd(0.15 * u(rng), Vec3(u(rng), u(rng), 0).normalized()))
                           .toRotationMatrix();
        const Vec2 at = spread * (c + shift + Vec2(0.0, side / 2));
        add_body(m, b.transformed(Mat3::Identity(), -Vec3(c.x(), c.y(), 0)).transformed(R, Vec3(at.x(), at.y(), 0.06 + k * 0.09)),
                 m.ice_density, BodyKind::dynamic, BodyRole::ice);
      }
    }
    finalize(m);
    m.dt = recommended_time_step(m);
    p.s = initial_state(m);
    omp_set_num_threads(omp_get_num_procs());
    const auto steps = static_cast<std::int64_t>(seconds / m.dt);
    for (std::int64_t k = 0; k < steps; ++k) step(m, p.s, p.w);
    return p;
  }();
  return pile;
}

Pile make_pile(int n, double gap) {
  Pile p;
  Model& m = p.m;
  m.switches.water = false;
  const double L = 0.2, h = 0.045;
  // Ten layers, square in plan: the pile grows in plan with N.
  const int nz = 10, nx = std::max(1, static_cast<int>(std::lround(std::sqrt(n / 10.0)))), ny = nx;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int floor = add_body(m, ConvexPolyhedron::box(Vec3(-1, -1, -0.5), Vec3(nx * L + 1, ny * L + 1, 0)), 1.0,
                             BodyKind::fixed, BodyRole::structure);
  m.structures.push_back(Structure{"floor", StructureType::wall, {floor}, 1.0});
  m.structure_of[floor] = 0;
  int count = 0;
  for (int k = 0; k < nz && count < n; ++k)
    for (int j = 0; j < ny && count < n; ++j)
      for (int i = 0; i < nx && count < n; ++i, ++count) {
        const Mat3 R = (Eigen::AngleAxisd(0.002 * u(rng), Vec3::UnitX()) * Eigen::AngleAxisd(0.002 * u(rng), Vec3::UnitY()) *
                        Eigen::AngleAxisd(0.01 * u(rng), Vec3::UnitZ()))
                           .toRotationMatrix();
        const Vec3 c((i + 0.5) * (L + gap), (j + 0.5) * (L + gap), (k + 0.5) * (h + gap));
        const ConvexPolyhedron b = ConvexPolyhedron::box(Vec3(-L / 2, -L / 2, -h / 2), Vec3(L / 2, L / 2, h / 2));
        add_body(m, b.transformed(R, c), m.ice_density, BodyKind::dynamic, BodyRole::ice);
      }
  finalize(m);
  m.dt = 0.5 * stable_time_step(m);
  p.s = initial_state(m);
  p.w.resize(m);
  return p;
}

// contact_forces (narrow phase, provisional forces, crushing cuts) after
// the ledger booking of the call before, which it did itself before the
// booking became a stage of its own: the figures time the same work as
// before. (Nothing moves between calls, so the pair histories, which
// contact_damping updates, stay as they are.)
void contact_call(Pile& p) {
  book_pending_contact_energy(p.m, p.s, p.w);
  contact_forces(p.m, p.s, p.w);
}

// A pile after its first broad phase and two whole contact steps
// (contact_pipeline): the crushing cuts the first made are in the pair
// histories, as in a running case.
Pile ready(Pile p) {
  broad_phase(p.m, p.s, p.w);
  for (int k = 0; k < 2; ++k) {
    book_pending_contact_energy(p.m, p.s, p.w);
    contact_pipeline(p.m, p.s, p.w);
  }
  return p;
}

void BM_ContactStep(benchmark::State& state) {
  omp_set_num_threads(1);
  Pile p = ready(make_pile(static_cast<int>(state.range(0)), -20e-6));
  const std::int64_t pairs = static_cast<std::int64_t>(p.s.contacts.size());
  for (auto _ : state) {
    broad_phase(p.m, p.s, p.w);
    contact_call(p);
    benchmark::DoNotOptimize(p.s.structure_force.data());
  }
  state.counters["bodies"] = p.m.body_count();
  state.counters["touching_pairs"] = static_cast<double>(pairs);
  state.counters["candidates"] = static_cast<double>(p.w.contact.candidates.size());
  state.SetItemsProcessed(state.iterations() * pairs);
}
BENCHMARK(BM_ContactStep)->Arg(1000)->Arg(4000)->Unit(benchmark::kMicrosecond);

void BM_BroadPhaseRebuild(benchmark::State& state) {
  omp_set_num_threads(1);
  Pile p = make_pile(static_cast<int>(state.range(0)), -20e-6);
  for (auto _ : state) {
    invalidate_broadphase(p.w.contact);
    broad_phase(p.m, p.s, p.w);
    benchmark::DoNotOptimize(p.w.contact.candidates.data());
  }
  state.counters["candidates"] = static_cast<double>(p.w.contact.candidates.size());
  state.SetItemsProcessed(state.iterations() * p.m.body_count());
}
BENCHMARK(BM_BroadPhaseRebuild)->Arg(1000)->Arg(4000)->Arg(16000)->Unit(benchmark::kMicrosecond);

void BM_NarrowRejected(benchmark::State& state) {
  omp_set_num_threads(1);
  Pile p = ready(make_pile(1000, 1e-3));  // (the separating planes are cached)
  for (auto _ : state) {
    contact_call(p);
    benchmark::DoNotOptimize(p.s.contacts.data());
  }
  const auto& cw = p.w.contact;
  state.counters["candidates"] = static_cast<double>(cw.candidates.size());
  state.counters["touching"] = static_cast<double>(p.s.contacts.size());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cw.candidates.size()));
}
BENCHMARK(BM_NarrowRejected)->Unit(benchmark::kMicrosecond);

// Times contact_forces on a pile made ready by the caller; items =
// touching pairs; exact_overlaps = pairs reaching the exact overlap per call.
void time_overlapping_pile(benchmark::State& state, Pile& p) {
  const std::int64_t clipped0 = p.w.contact.clipped, witnessed0 = p.w.contact.witnessed;
  for (auto _ : state) {
    contact_call(p);
    benchmark::DoNotOptimize(p.s.contacts.data());
  }
  int cut = 0;
  for (const ContactPair& c : p.s.contacts) cut += c.cut_body >= 0;
  state.counters["touching"] = static_cast<double>(p.s.contacts.size());
  state.counters["crushed"] = cut;
  state.counters["candidates"] = static_cast<double>(p.w.contact.candidates.size());
  state.counters["exact_overlaps"] = static_cast<double>(p.w.contact.clipped - clipped0) / state.iterations();
  state.counters["witnessed"] = static_cast<double>(p.w.contact.witnessed - witnessed0) / state.iterations();
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.s.contacts.size()));
}

void BM_NarrowOverlapping(benchmark::State& state) {
  omp_set_num_threads(1);
  Pile p = ready(make_pile(1000, -20e-6));
  time_overlapping_pile(state, p);
}
BENCHMARK(BM_NarrowOverlapping)->Unit(benchmark::kMicrosecond);

// Cuts a ready pile's candidate list to the pairs that touch (no rebuild
// follows: nothing moves), so that contact_forces times the narrow phase
// and force law of overlapping pairs alone.
void keep_touching_candidates(Pile& p) {
  ContactWorkspace& cw = p.w.contact;
  std::vector<ContactCandidate> kept;
  std::vector<Plane> plane;
  std::vector<std::uint8_t> has;
  for (std::size_t k = 0; k < cw.candidates.size(); ++k)
    if (cw.slot_active[k] && cw.slot[k].active) {
      kept.push_back(cw.candidates[k]);
      plane.push_back(cw.separating_plane[k]);
      has.push_back(cw.has_plane[k]);
    }
  cw.candidates = kept;
  cw.separating_plane = plane;
  cw.has_plane = has;
  cw.slot.assign(kept.size(), ContactSlot{});
  cw.slot_active.assign(kept.size(), 1);
  contact_call(p);
}

// BM_NarrowOverlapping without the rejected candidates.
void BM_NarrowOverlappingPairsOnly(benchmark::State& state) {
  omp_set_num_threads(1);
  Pile p = ready(make_pile(1000, -20e-6));
  keep_touching_candidates(p);
  time_overlapping_pile(state, p);
}
BENCHMARK(BM_NarrowOverlappingPairsOnly)->Unit(benchmark::kMicrosecond);

// BM_NarrowOverlapping on the CVT pile (hexagonal-ish prisms): items =
// touching pairs, the non-touching candidates' time included.
void BM_NarrowOverlappingCvtPile(benchmark::State& state) {
  omp_set_num_threads(1);
  Pile p = ready(make_cvt_pile(1000, 2e-4));
  time_overlapping_pile(state, p);
}
BENCHMARK(BM_NarrowOverlappingCvtPile)->Unit(benchmark::kMicrosecond);

// The geometry kernel's share: a ready pile's touching pairs (with their
// crushing cuts, from the pairs' history) through intersect /
// intersect_cut alone, called as contact calls them (bounding spheres
// given), in history order; items = touching pairs.
void time_kernel_only(benchmark::State& state, Pile& p) {
  const auto& world = p.w.contact.world;
  const auto& sphere = p.w.contact.world_sphere;  // as contact passes them
  std::vector<Plane> cut(p.s.contacts.size());
  for (std::size_t k = 0; k < cut.size(); ++k) {
    const ContactPair& h = p.s.contacts[k];
    if (h.cut_body < 0) continue;
    const int cb = h.cut_body == 0 ? h.a : h.b;
    cut[k].normal = p.s.orientation[cb].toRotationMatrix() * h.cut_normal;
    cut[k].offset = h.cut_offset + cut[k].normal.dot(p.s.position[cb]);
  }
  for (auto _ : state) {
    double v = 0.0;
    for (std::size_t k = 0; k < cut.size(); ++k) {
      const ContactPair& h = p.s.contacts[k];
      const BoundingSphere &sa = sphere[h.a], &sb = sphere[h.b];
      const Overlap o = h.cut_body < 0 ? intersect(world[h.a], world[h.b], sa, sb)
                                       : intersect_cut(world[h.a], world[h.b], cut[k], h.cut_body == 0, sa, sb);
      v += o.volume;
    }
    benchmark::DoNotOptimize(v);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(cut.size()));
}

// The kernel's share of BM_NarrowOverlapping.
void BM_NarrowOverlappingKernelOnly(benchmark::State& state) {
  omp_set_num_threads(1);
  Pile p = ready(make_pile(1000, -20e-6));
  time_kernel_only(state, p);
}
BENCHMARK(BM_NarrowOverlappingKernelOnly)->Unit(benchmark::kMicrosecond);

// The CVT pile's touching pairs alone, and the kernel's share of them.
void BM_NarrowOverlappingCvtPairsOnly(benchmark::State& state) {
  omp_set_num_threads(1);
  Pile p = ready(make_cvt_pile(1000, 2e-4));
  keep_touching_candidates(p);
  time_overlapping_pile(state, p);
}
BENCHMARK(BM_NarrowOverlappingCvtPairsOnly)->Unit(benchmark::kMicrosecond);

void BM_NarrowOverlappingCvtKernelOnly(benchmark::State& state) {
  omp_set_num_threads(1);
  Pile p = ready(make_cvt_pile(1000, 2e-4));
  time_kernel_only(state, p);
}
BENCHMARK(BM_NarrowOverlappingCvtKernelOnly)->Unit(benchmark::kMicrosecond);

// The settled rubble pile's touching pairs alone (the benchmark),
// and the kernel's share of them.
void BM_NarrowSettledRubblePairsOnly(benchmark::State& state) {
  Pile p = settled_rubble();
  omp_set_num_threads(1);
  p = ready(std::move(p));
  keep_touching_candidates(p);
  time_overlapping_pile(state, p);
}
BENCHMARK(BM_NarrowSettledRubblePairsOnly)->Unit(benchmark::kMicrosecond);

void BM_NarrowSettledRubbleKernelOnly(benchmark::State& state) {
  Pile p = settled_rubble();
  omp_set_num_threads(1);
  p = ready(std::move(p));
  time_kernel_only(state, p);
}
BENCHMARK(BM_NarrowSettledRubbleKernelOnly)->Unit(benchmark::kMicrosecond);

// The contact damping stage alone on the settled pile: the mid-velocity
// estimate (a 6 x 6 Cholesky per body in contact), the force law's final
// pass, the gather and the loads on structures; items = touching pairs.
void BM_ContactDampingSettledRubble(benchmark::State& state) {
  Pile p = settled_rubble();
  omp_set_num_threads(1);
  p = ready(std::move(p));
  book_pending_contact_energy(p.m, p.s, p.w);
  contact_pipeline(p.m, p.s, p.w);  // slots, and w.force / force_without_contacts sized
  for (auto _ : state) {
    contact_damping(p.m, p.s, p.w);
    benchmark::DoNotOptimize(p.s.structure_force.data());
  }
  int damped = 0;
  for (std::uint8_t d : p.w.contact.damped_body) damped += d;
  state.counters["touching"] = static_cast<double>(p.s.contacts.size());
  state.counters["damped_bodies"] = damped;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(p.s.contacts.size()));
}
BENCHMARK(BM_ContactDampingSettledRubble)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
