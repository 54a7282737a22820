// Broad phase: candidate body pairs from axis-aligned boxes inflated by half
// the Verlet skin, rebuilt only when some body has moved (translation plus
// bounding radius x rotation angle) more than half the skin since the last
// rebuild. Ice elements go into a uniform grid whose cell is the largest ice
// element box, so each element needs only its 27 neighbour cells; larger
// bodies (structures, ice cover blocks) query the grid cells under their box.
// Cost ~ linear in the number of bodies; the candidate list is sorted by
// (a, b), so everything downstream runs in a fixed order.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <omp.h>

#include "contact/contact.hpp"
#include "contact/world_shape.hpp"
#include "util/parallel.hpp"

namespace ice {
namespace {

struct Box {
  Vec3 lo, hi;
};

Box world_box(const ConvexPolyhedron& shape, const Mat3& R, const Vec3& x, double pad) {
  Box b{Vec3::Constant(1e300), Vec3::Constant(-1e300)};
  for (const Vec3& v : shape.vertices) {
    const Vec3 p = R * v + x;
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  if (shape.vertices.empty()) b.lo = b.hi = x;
  b.lo.array() -= pad;
  b.hi.array() += pad;
  return b;
}

bool overlap(const Box& p, const Box& q) {
  return p.lo.x() <= q.hi.x() && q.lo.x() <= p.hi.x() && p.lo.y() <= q.hi.y() && q.lo.y() <= p.hi.y() &&
         p.lo.z() <= q.hi.z() && q.lo.z() <= p.hi.z();
}

std::uint64_t cell_key(std::int64_t ix, std::int64_t iy, std::int64_t iz) {
  const std::int64_t off = std::int64_t(1) << 20;
  return (std::uint64_t(ix + off) << 42) | (std::uint64_t(iy + off) << 21) | std::uint64_t(iz + off);
}

int beam_between(const Model& m, int a, int b) {
  if (m.body_beam_start.size() != static_cast<std::size_t>(m.body_count()) + 1) {
    for (int k = 0; k < m.beam_count(); ++k)  // adjacency not built: slow path
      if ((m.beams[k].a == a && m.beams[k].b == b) || (m.beams[k].a == b && m.beams[k].b == a)) return k;
    return -1;
  }
  for (int k = m.body_beam_start[a]; k < m.body_beam_start[a + 1]; ++k) {
    const int beam = m.body_beams[k];
    const Beam& bm = m.beams[beam];
    if ((bm.a == a && bm.b == b) || (bm.a == b && bm.b == a)) return beam;
  }
  return -1;
}

// Largest distance any point of a body has moved since the last rebuild
// (bounded by translation + radius x rotation angle).
double moved_since_rebuild(const Model& m, const State& s, const ContactWorkspace& cw, int i) {
  const double dx = (s.position[i] - cw.rebuild_position[i]).norm();
  const Quat q = s.orientation[i] * cw.rebuild_orientation[i].conjugate();
  const double sin_half = std::min(1.0, q.vec().norm());
  const double angle = 2.0 * std::asin(sin_half);
  return dx + m.radius[i] * angle;
}

void rebuild(const Model& m, const State& s, ContactWorkspace& cw) {
  const int n = m.body_count();
  if (cw.body_count != n || !cw.built) cw.coeff = contact_coefficients(m);
  const double pad = 0.5 * cw.coeff.skin;

  std::vector<Box> box(n);
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i) box[i] = world_box(m.shape[i], s.orientation[i].toRotationMatrix(), s.position[i], pad);

  // Grid over the ice elements; cell = the largest ice element box.
  double cell = 0.0;
  std::vector<std::int32_t> small, large;
  for (int i = 0; i < n; ++i)
    if (m.role[i] == BodyRole::ice) cell = std::max(cell, (box[i].hi - box[i].lo).maxCoeff());
  for (int i = 0; i < n; ++i) {
    const bool is_small = cell > 0.0 && (box[i].hi - box[i].lo).maxCoeff() <= cell;
    (is_small ? small : large).push_back(i);
  }
  const double inv_cell = cell > 0.0 ? 1.0 / cell : 0.0;
  auto cell_of = [&](const Vec3& p, std::int64_t& ix, std::int64_t& iy, std::int64_t& iz) {
    ix = static_cast<std::int64_t>(std::floor(p.x() * inv_cell));
    iy = static_cast<std::int64_t>(std::floor(p.y() * inv_cell));
    iz = static_cast<std::int64_t>(std::floor(p.z() * inv_cell));
  };
  std::vector<std::pair<std::uint64_t, std::int32_t>> keyed(small.size());
  for (std::size_t k = 0; k < small.size(); ++k) {
    std::int64_t ix, iy, iz;
    cell_of(0.5 * (box[small[k]].lo + box[small[k]].hi), ix, iy, iz);
    keyed[k] = {cell_key(ix, iy, iz), small[k]};
  }
  std::sort(keyed.begin(), keyed.end());
  std::unordered_map<std::uint64_t, std::pair<std::int32_t, std::int32_t>> cells;
  cells.reserve(keyed.size());
  for (std::size_t k = 0; k < keyed.size();) {
    std::size_t e = k;
    while (e < keyed.size() && keyed[e].first == keyed[k].first) ++e;
    cells[keyed[k].first] = {static_cast<std::int32_t>(k), static_cast<std::int32_t>(e)};
    k = e;
  }

  // Pairs of two fixed bodies never contact; driven bodies do (their
  // reaction is the driven boundary's work).
  auto wanted = [&](int a, int b) {
    return (m.kind[a] != BodyKind::fixed || m.kind[b] != BodyKind::fixed) && overlap(box[a], box[b]);
  };

  const int threads = omp_get_max_threads();
  std::vector<std::vector<ContactCandidate>> found(threads);
  // Small - small through the 27 neighbour cells (j > i).
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t k = 0; k < small.size(); ++k) {
    auto& out = found[omp_get_thread_num()];
    const int i = small[k];
    std::int64_t ix, iy, iz;
    cell_of(0.5 * (box[i].lo + box[i].hi), ix, iy, iz);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          auto it = cells.find(cell_key(ix + dx, iy + dy, iz + dz));
          if (it == cells.end()) continue;
          for (int q = it->second.first; q < it->second.second; ++q) {
            const int j = keyed[q].second;
            if (j > i && wanted(i, j)) out.push_back({i, j, -1});
          }
        }
  }
  // Large - small (grid cells under the large box, or all small bodies when
  // that is fewer) and large - large (all pairs).
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t k = 0; k < large.size(); ++k) {
    auto& out = found[omp_get_thread_num()];
    const int i = large[k];
    auto add = [&](int j) {
      if (wanted(i, j)) out.push_back({std::min(i, j), std::max(i, j), -1});
    };
    if (!small.empty()) {
      std::int64_t x0, y0, z0, x1, y1, z1;
      const Vec3 span = Vec3::Constant(0.5 * cell);  // small boxes are found by their centre
      cell_of(box[i].lo - span, x0, y0, z0);
      cell_of(box[i].hi + span, x1, y1, z1);
      const double ncells = double(x1 - x0 + 1) * double(y1 - y0 + 1) * double(z1 - z0 + 1);
      if (ncells < double(small.size())) {
        for (std::int64_t ix = x0; ix <= x1; ++ix)
          for (std::int64_t iy = y0; iy <= y1; ++iy)
            for (std::int64_t iz = z0; iz <= z1; ++iz) {
              auto it = cells.find(cell_key(ix, iy, iz));
              if (it == cells.end()) continue;
              for (int q = it->second.first; q < it->second.second; ++q) add(keyed[q].second);
            }
      } else {
        for (int j : small) add(j);
      }
    }
    for (std::size_t l = k + 1; l < large.size(); ++l) add(large[l]);
  }

  std::vector<ContactCandidate> cand;
  std::size_t total = 0;
  for (auto& f : found) total += f.size();
  cand.reserve(total);
  for (auto& f : found) cand.insert(cand.end(), f.begin(), f.end());
  std::sort(cand.begin(), cand.end(),
            [](const ContactCandidate& p, const ContactCandidate& q) { return p.a != q.a ? p.a < q.a : p.b < q.b; });
  for (auto& c : cand) c.beam = beam_between(m, c.a, c.b);

  // Carry the cached separating planes over to the new list (both sorted).
  std::vector<Plane> plane(cand.size());
  std::vector<std::uint8_t> has(cand.size(), 0);
  for (std::size_t i = 0, j = 0; i < cand.size() && j < cw.candidates.size();) {
    const auto& p = cand[i];
    const auto& q = cw.candidates[j];
    if (p.a == q.a && p.b == q.b) {
      plane[i] = cw.separating_plane[j];
      has[i] = cw.has_plane[j];
      ++i, ++j;
    } else if (p.a < q.a || (p.a == q.a && p.b < q.b)) {
      ++i;
    } else {
      ++j;
    }
  }
  cw.candidates = std::move(cand);
  cw.separating_plane = std::move(plane);
  cw.has_plane = std::move(has);
  cw.slot.resize(cw.candidates.size());
  cw.slot_active.assign(cw.candidates.size(), 1);  // slots now stale: contact_forces clears each

  cw.in_candidate.assign(n, 0);
  for (const auto& c : cw.candidates) cw.in_candidate[c.a] = cw.in_candidate[c.b] = 1;
  cw.world.resize(n);
  cw.world_sphere.resize(n);
  // Fixed bodies' world shapes, once per rebuild (they do not move);
  // contact_forces updates the moving ones it needs each step.
#pragma omp parallel for schedule(static)
  for (int i = 0; i < n; ++i)
    if (cw.in_candidate[i] && m.kind[i] == BodyKind::fixed) {
      update_world_shape(m.shape[i], s.orientation[i].toRotationMatrix(), s.position[i], cw.world[i]);
      cw.world_sphere[i] = bounding_sphere(cw.world[i]);
    }

  cw.rebuild_position = s.position;
  cw.rebuild_orientation = s.orientation;
  cw.body_count = n;
  cw.built = true;
  ++cw.rebuilds;
}

}  // namespace

void broad_phase(const Model& m, State& s, Workspace& w) {
  if (!m.switches.contact) return;
  ContactWorkspace& cw = w.contact;
  const int n = m.body_count();
  bool need = !cw.built || cw.body_count != n;
  if (!need) {
    const double half_skin = 0.5 * cw.coeff.skin;
    int over = 0;
#pragma omp parallel for schedule(static) reduction(max : over) if (n > parallel_threshold)
    for (int i = 0; i < n; ++i)
      if (m.kind[i] != BodyKind::fixed && moved_since_rebuild(m, s, cw, i) > half_skin) over = 1;
    need = over != 0;
  }
  if (need) rebuild(m, s, cw);
}

void invalidate_broadphase(ContactWorkspace& cw) { cw.built = false; }

}  // namespace ice
