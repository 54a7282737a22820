// Intersection of two convex polyhedra reduced to what the contact model
// needs (volume, centroid, area vector on A). The surface of A n B is made of
// the faces of A clipped by B's planes and the faces of B clipped by A's
// planes; volume and centroid follow from the divergence theorem over these
// polygons, so no topology is ever built. See docs/theory.md, Geometry.
//
// Two implementations that take identical decisions in the identical order
// (so they give identical bits): a fast one for bodies of at most 64 faces
// and 64 vertices (vertices x planes <= 1024), with per-vertex bit masks of
// plane sides and everything on the stack, and a general one with heap
// tables for larger bodies. intersect_cut (a crushed contact: one body
// blunted by a half-space) runs the fast path with the cut as one more plane
// of both bodies' classification, and no face.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>
#if defined(__AVX2__)
#include <immintrin.h>
#endif

#include "geometry/pair_tolerance.hpp"
#include "geometry/polygon.hpp"
#include "ice/geometry.hpp"

namespace ice {

namespace {

using detail::kMaxEntries;
using detail::kMaxFaces;
using detail::small_enough;
// Up to kLanes planes are stored as kLanes columns, up to 2 kLanes as
// 2 kLanes, zero padded, so that a point's distances to all of them are one
// or two fixed-width vector operations (a hexagonal prism and a cut: 9).
constexpr int kLanes = 8;

// Relative tolerances of the coplanar-face rule: a face of A and a face of B
// are one plane when their normals agree to kParallel (sine of the angle)
// and all vertices of one of the two faces lie within kCoplanar x (size +
// position scale of the pair, detail::pair_scale) of the other's plane.
constexpr double kParallel = 1e-9;
using detail::kCoplanar;

enum class Rule { none, same, opposite };

Rule parallel_rule(const Plane& pa, const Plane& pb) {
  const double c = pa.normal.dot(pb.normal);
  if (std::abs(c) < 0.5 || pa.normal.cross(pb.normal).squaredNorm() > kParallel * kParallel) return Rule::none;
  return c > 0.0 ? Rule::same : Rule::opposite;
}

// True when all of q's vertices lie on or outside one of p's planes: the
// early exit of a near miss (intersect without spheres given; the side
// masks find the same separation later, at the cost of the full
// classification of both bodies).
bool separated_by_planes(const ConvexPolyhedron& p, const ConvexPolyhedron& q) {
  for (const Plane& pl : p.planes) {
    bool all_out = true;
    for (const Vec3& v : q.vertices)
      if (pl.signed_distance(v) < 0.0) {
        all_out = false;
        break;
      }
    if (all_out) return true;
  }
  return false;
}

struct Accumulator {
  Vec3 o;  // reference point of the divergence sums, near the overlap
  detail::PolygonScratch scratch;
  detail::VolumeSums sums;
  Vec3 area_vector = Vec3::Zero();
  Vec3 area_moment = Vec3::Zero();    // of A's pieces about o
  bool sum_b = false;                 // sum the area vector and moment of B's pieces instead
  Vec3 area_vector_b = Vec3::Zero();  // (A cut by a half-space: S_A = -S_B, see intersect_cut)
  Vec3 area_moment_b = Vec3::Zero();
  // The summed side's (A's, or B's with sum_b) OverlapMoments about o,
  // only when moments is set (the entry points zero *moments, finish sets
  // it for a non-empty overlap).
  OverlapMoments* moments = nullptr;
  Mat3 translation = Mat3::Zero();
  Mat3 rotation = Mat3::Zero();
};

Mat3 cross_matrix(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// Adds a summed face's OverlapMoments about o (rotation: its second moment
// times [n]x, as (y x n)^T = y^T [n]x).
void add_face_moments(const Vec3* poly, int m, const Vec3& normal, const detail::FaceSums& fs, Accumulator& acc) {
  acc.translation += fs.moment * normal.transpose();
  acc.rotation += detail::face_second_moment(poly, m, normal, acc.o) * cross_matrix(normal);
}

// Clips face f of p by the planes of q that next_cut() yields (ncut of
// them; index q.planes.size() is the cut plane `cut` of intersect_cut,
// whichever body it blunts) and adds the piece. The first cut uses
// precomputed distances of p's vertices, first[v * stride]; later cuts act
// on new vertices.
template <class NextCut>
void clip_and_add(const ConvexPolyhedron& p, int f, const ConvexPolyhedron& q, const Plane* cut,
                  const double* first, size_t stride, int ncut, NextCut next_cut, bool p_is_a, Accumulator& acc) {
  const auto& loop = p.faces[f];
  const int n = static_cast<int>(loop.size());
  const int nq = static_cast<int>(q.planes.size());
  const Vec3* poly;
  int m = n, which = 0, c = 0;
  if (ncut > 0) {
    // The first cut reads the body's vertices and the precomputed
    // distances; the masks guarantee it really cuts, so the shortcuts below
    // are not needed for it.
    double* d = acc.scratch.distances(n);
    for (int k = 0; k < n; ++k) d[k] = first[loop[k] * stride];
    next_cut();
    c = 1;
    Vec3* out = acc.scratch.points(0, 2 * n);
    m = detail::clip_polygon_indexed(p.vertices.data(), loop.data(), d, n, out);
    poly = out;
  } else {
    Vec3* copy = acc.scratch.points(0, n);
    for (int k = 0; k < n; ++k) copy[k] = p.vertices[loop[k]];
    poly = copy;
  }
  for (; c < ncut && m >= 3; ++c) {
    const int j = next_cut();
    const Plane& pl = j < nq ? q.planes[j] : *cut;
    double* d = acc.scratch.distances(m);
    double dmin = INFINITY, dmax = -INFINITY;
    for (int k = 0; k < m; ++k) {
      d[k] = pl.signed_distance(poly[k]);
      dmin = std::min(dmin, d[k]), dmax = std::max(dmax, d[k]);
    }
    // (the shortcuts give what clip_polygon would: all kept, or none)
    if (dmax <= 0.0) continue;  // earlier cuts removed all this plane would
    if (dmin > 0.0) return;
    which = 1 - which;
    Vec3* out = acc.scratch.points(which, 2 * m);
    m = detail::clip_polygon(poly, d, m, out);
    poly = out;
  }
  if (m < 3) return;
  const Plane& own = p.planes[f];
  const detail::FaceSums fs = detail::face_sums(poly, m, own.normal, acc.o);
  acc.sums.add(fs, own.offset - own.normal.dot(acc.o));
  if (p_is_a) {
    acc.area_vector += fs.area * own.normal;
    acc.area_moment += fs.moment.cross(own.normal);
  } else if (acc.sum_b) {
    acc.area_vector_b += fs.area * own.normal;
    acc.area_moment_b += fs.moment.cross(own.normal);
  }
  if (acc.moments && p_is_a != acc.sum_b) add_face_moments(poly, m, own.normal, fs, acc);
}

// The OverlapMoments about the centroid c = o + e from the summed side's
// sums about o (its area vector S and area moment M about o): y = z - e
// with z = x - o gives G = G_o - e S^T and
// H = H_o + G_o [e]x - e M^T + e e^T [S]x. On B's faces (sum_b) A's follow
// from the closed surface: V I - G and -H.
OverlapMoments moments_about_centroid(const Accumulator& acc, const Vec3& e, double volume) {
  const Vec3& s = acc.sum_b ? acc.area_vector_b : acc.area_vector;
  const Vec3& m = acc.sum_b ? acc.area_moment_b : acc.area_moment;
  OverlapMoments r;
  r.translation = acc.translation - e * s.transpose();
  r.rotation = acc.rotation + acc.translation * cross_matrix(e) - e * m.transpose() + e * e.transpose() * cross_matrix(s);
  if (acc.sum_b) {
    r.translation = volume * Mat3::Identity() - r.translation;
    r.rotation = -r.rotation;
  }
  return r;
}

Overlap finish(const Accumulator& acc) {
  Overlap r;
  if (!(acc.sums.volume > 0.0) || !std::isfinite(acc.sums.volume)) return r;
  r.volume = acc.sums.volume;
  r.centroid = acc.o + acc.sums.moment / acc.sums.volume;
  r.area_vector_a = acc.sum_b ? Vec3(-acc.area_vector_b) : acc.area_vector;
  r.area = r.area_vector_a.norm();
  // (the overlap's surface is closed: the moments of A's and B's faces
  // about any point cancel, as their area vectors do)
  const Vec3 moment_about_o = acc.sum_b ? Vec3(-acc.area_moment_b) : acc.area_moment;
  r.area_moment_a = moment_about_o - (r.centroid - acc.o).cross(r.area_vector_a);
  if (acc.moments) *acc.moments = moments_about_centroid(acc, r.centroid - acc.o, r.volume);
  return r;
}

// ---- fast path: at most 64 faces and 64 vertices per body -----------------

struct SideMasks {
  // Per vertex of p, bit j for plane j of q: outside (d > 0), not inside
  // (d >= 0), within eps of the plane.
  uint64_t out[kMaxFaces], nonneg[kMaxFaces], near[kMaxFaces];
  // Per face of p: OR of out, AND of nonneg, AND of near over its vertices.
  uint64_t face_out[kMaxFaces], face_nonneg[kMaxFaces], face_near[kMaxFaces];
  uint64_t same[kMaxFaces];  // coplanar-same planes of q, per face of p
  double d[kMaxEntries + 2 * kLanes];  // d[v * stride + j], vertex-major (+ room for padded writes)
  size_t stride = 0;         // planes of q, and the cut plane if any
};

// The planes of a body as columns (structure of arrays), so that the
// distances of one point to all planes vectorise.
struct PlaneColumns {
  const double *nx, *ny, *nz, *off;
  int n = 0;
  int lanes = 0;  // columns stored: n padded to kLanes or 2 kLanes, else n
  // buf holds 4 x max(planes, 2 kLanes); extra (the cut plane) goes last.
  void set(const ConvexPolyhedron& q, double* buf, const Plane* extra = nullptr) {
    const int nq = static_cast<int>(q.planes.size());
    n = nq + (extra ? 1 : 0);
    lanes = n <= kLanes ? kLanes : n <= 2 * kLanes ? 2 * kLanes : n;
    const int L = lanes;
    double* w[4] = {buf, buf + L, buf + 2 * L, buf + 3 * L};
    const Plane none{Vec3::Zero(), 0.0};
    for (int j = 0; j < L; ++j) {
      const Plane& pl = j < nq ? q.planes[j] : j < n ? *extra : none;
      w[0][j] = pl.normal.x();
      w[1][j] = pl.normal.y();
      w[2][j] = pl.normal.z();
      w[3][j] = pl.offset;
    }
    nx = w[0], ny = w[1], nz = w[2], off = w[3];
  }
};

// Bits of the sign tests of plane distances (bit j for plane j): d > 0,
// d >= 0, |d| <= eps.
// (no default member initialisers: classify's array of them would be
// zeroed on every call)
struct SignBits {
  uint64_t out, nonneg, near;
};

// Bits of the sign tests of d[0..n) (n <= 64).
inline SignBits sign_bits(const double* d, int n, double eps) {
  SignBits b{};
  int j = 0;
#if defined(__AVX2__)
  const __m256d zero = _mm256_setzero_pd(), e = _mm256_set1_pd(eps);
  const __m256d abs_mask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
  for (; j + 4 <= n; j += 4) {
    const __m256d x = _mm256_loadu_pd(d + j);
    b.out |= uint64_t(_mm256_movemask_pd(_mm256_cmp_pd(x, zero, _CMP_GT_OQ))) << j;
    b.nonneg |= uint64_t(_mm256_movemask_pd(_mm256_cmp_pd(x, zero, _CMP_GE_OQ))) << j;
    b.near |= uint64_t(_mm256_movemask_pd(_mm256_cmp_pd(_mm256_and_pd(x, abs_mask), e, _CMP_LE_OQ))) << j;
  }
#endif
  for (; j < n; ++j) {
    b.out |= uint64_t{d[j] > 0.0} << j;
    b.nonneg |= uint64_t{d[j] >= 0.0} << j;
    b.near |= uint64_t{std::abs(d[j]) <= eps} << j;
  }
  return b;
}

// Signed distances of the points x[0..nx) to every plane, point i's into
// d[i * stride ..], and their sign bits into bits[i] (when given). A row
// writes c.lanes values (the padding gets zeros; the next row overwrites
// them), so d needs room for them after the last row. Not inlined: both
// intersection paths call this one function, so their distances are the
// same bits. With AVX-512 and at most 2 kLanes planes the bits come from the
// registers the distances are in (reading back the stored distances as one
// vector would stall on store forwarding).
[[gnu::noinline]] void distances_to_planes(const PlaneColumns& c, const Vec3* x, int nx, double eps, double* d,
                                           size_t stride, SignBits* bits) {
#if defined(__AVX512F__)
  if (c.lanes == kLanes || c.lanes == 2 * kLanes) {
    const int blocks = c.lanes / kLanes;
    const __m512d zero = _mm512_setzero_pd(), e = _mm512_set1_pd(eps);
    for (int i = 0; i < nx; ++i) {
      const __m512d px = _mm512_set1_pd(x[i].x()), py = _mm512_set1_pd(x[i].y()), pz = _mm512_set1_pd(x[i].z());
      double* di = d + i * stride;
      SignBits b{};
      for (int k = 0; k < blocks; ++k) {
        const int o = k * kLanes;
        __m512d t = _mm512_mul_pd(_mm512_loadu_pd(c.nx + o), px);
        t = _mm512_fmadd_pd(_mm512_loadu_pd(c.ny + o), py, t);
        t = _mm512_fmadd_pd(_mm512_loadu_pd(c.nz + o), pz, t);
        t = _mm512_sub_pd(t, _mm512_loadu_pd(c.off + o));
        _mm512_storeu_pd(di + o, t);
        if (bits) {
          const int left = c.n - o;
          const __mmask8 keep = left >= kLanes ? 0xff : static_cast<__mmask8>((1u << left) - 1);
          b.out |= uint64_t{_mm512_mask_cmp_pd_mask(keep, t, zero, _CMP_GT_OQ)} << o;
          b.nonneg |= uint64_t{_mm512_mask_cmp_pd_mask(keep, t, zero, _CMP_GE_OQ)} << o;
          b.near |= uint64_t{_mm512_mask_cmp_pd_mask(keep, _mm512_abs_pd(t), e, _CMP_LE_OQ)} << o;
        }
      }
      if (bits) bits[i] = b;
    }
    return;
  }
#endif
  for (int i = 0; i < nx; ++i) {
    const double px = x[i].x(), py = x[i].y(), pz = x[i].z();
    double* di = d + i * stride;
    for (int j = 0; j < c.lanes; ++j) di[j] = c.nx[j] * px + c.ny[j] * py + c.nz[j] * pz - c.off[j];
    if (bits) bits[i] = sign_bits(di, c.n, eps);
  }
}

void classify(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const Plane* q_cut, double eps, SideMasks& s) {
  const int np = static_cast<int>(p.vertices.size());
  PlaneColumns cols;
  double buf[4 * kMaxFaces];
  cols.set(q, buf, q_cut);
  const int nq = cols.n;
  s.stride = static_cast<size_t>(nq);
  SignBits bits[kMaxFaces];
  distances_to_planes(cols, p.vertices.data(), np, eps, s.d, s.stride, bits);
  for (int v = 0; v < np; ++v) s.out[v] = bits[v].out, s.nonneg[v] = bits[v].nonneg, s.near[v] = bits[v].near;
  const int nf = static_cast<int>(p.faces.size());
  for (int f = 0; f < nf; ++f) {
    uint64_t out = 0, nonneg = ~uint64_t{0}, near = ~uint64_t{0};
    for (int v : p.faces[f]) {
      out |= s.out[v];
      nonneg &= s.nonneg[v];
      near &= s.near[v];
    }
    s.face_out[f] = out;
    s.face_nonneg[f] = nonneg;
    s.face_near[f] = near;
    s.same[f] = 0;
  }
}

// True when all of p's vertices lie on or outside one of q's planes (its
// cut plane included; only the lanes given): the overlap is empty.
bool separated(const SideMasks& s, size_t np, uint64_t lanes = ~uint64_t{0}) {
  uint64_t all = lanes;
  for (size_t v = 0; v < np && all; ++v) all &= s.nonneg[v];
  return all != 0;
}

// For an empty cut overlap, what the two classifications of the cut pass
// say about the bodies without the cut (UncutOverlap). Lane nq of p's
// masks (and np of q's) is the cut's; margin: how far inside a vertex must
// be for the overlap to be certainly non-empty.
UncutOverlap uncut_overlap(const SideMasks& ma, size_t nva, int nfb, const SideMasks& mb, size_t nvb, int nfa,
                           double margin) {
  const uint64_t planes_b = (uint64_t{1} << nfb) - 1, planes_a = (uint64_t{1} << nfa) - 1;  // (nf < 64 here)
  if (separated(ma, nva, planes_b) || separated(mb, nvb, planes_a)) return UncutOverlap::apart;
  auto inside = [margin](const SideMasks& s, size_t nv, int nplanes) {
    for (size_t v = 0; v < nv; ++v) {
      const double* d = s.d + v * s.stride;
      bool in = true;
      for (int j = 0; j < nplanes && in; ++j) in = d[j] < -margin;
      if (in) return true;
    }
    return false;
  };
  return inside(ma, nva, nfb) || inside(mb, nvb, nfa) ? UncutOverlap::overlapping : UncutOverlap::unknown;
}

// skip: faces of p that add nothing (their planes pass through the
// reference point; only the cut body's, whose area vector is not summed).
void add_faces_small(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const Plane* cut, const SideMasks& s,
                     uint64_t skip, bool p_is_a, Accumulator& acc) {
  const int nf = static_cast<int>(p.faces.size());
  const size_t nq = s.stride;
  for (int f = 0; f < nf; ++f) {
    uint64_t cuts = s.face_out[f], gone = s.face_nonneg[f];
    if (p_is_a) {  // coplanar-same planes of B do not cut A's face
      cuts &= ~s.same[f];
      gone &= ~s.same[f];
    } else if (s.same[f]) {
      continue;  // the face is counted on A
    }
    if (gone || (skip >> f & 1)) continue;  // wholly outside (or on) some plane of q or the cut
    const int ncut = std::popcount(cuts);
    // The cut plane first, then q's planes in order: a crushed pair's
    // elastic overlap is a thin layer along its cut, so the cut leaves the
    // least polygon for the other planes (a quarter fewer clips on a
    // settled rubble pile).
    uint64_t lead = cut ? cuts & (uint64_t{1} << (nq - 1)) : 0;
    if (!lead) lead = cuts & (~cuts + 1);
    const double* first = ncut ? s.d + std::countr_zero(lead) : nullptr;
    auto next_cut = [&cuts, &lead]() {
      const uint64_t bit = lead ? lead : cuts & (~cuts + 1);
      lead = 0;
      cuts &= ~bit;
      return std::countr_zero(bit);
    };
    clip_and_add(p, f, q, cut, first, nq, ncut, next_cut, p_is_a, acc);
  }
}

// A n B, or with a cut (A n H) n B (cut_a) or A n (B n H). The cut plane
// H is one more plane of both bodies' classification, after the other
// body's planes, and it has no face: the reference point then lies on it,
// so its face adds nothing to the volume sums, and its area follows from the
// closed surface (finish). o: the reference point without a cut.
Overlap intersect_small(const ConvexPolyhedron& a, const ConvexPolyhedron& b, double eps, const Vec3& o,
                        OverlapMoments* moments, const Plane* cut = nullptr, bool cut_a = false,
                        UncutOverlap* uncut = nullptr) {
  const int nfa = static_cast<int>(a.faces.size()), nfb = static_cast<int>(b.faces.size());
  SideMasks ma, mb;  // a against b's planes (and the cut), b against a's planes (and the cut)
  Accumulator acc;
  acc.o = o;
  acc.moments = moments;
  uint64_t skip = 0;
  if (cut) {
    // The cut body p first: the cut's side of each of its vertices.
    const ConvexPolyhedron& p = cut_a ? a : b;
    SideMasks& mp = cut_a ? ma : mb;
    classify(p, cut_a ? b : a, cut, eps, mp);
    const int lane = cut_a ? nfb : nfa;
    const uint64_t bit = uint64_t{1} << lane;
    const size_t nv = p.vertices.size();
    uint64_t out = 0, nonneg = ~uint64_t{0};
    for (size_t v = 0; v < nv; ++v) out |= mp.out[v], nonneg &= mp.nonneg[v];
    if (!(out & bit)) {  // the cut removes nothing
      const Overlap whole = intersect_small(a, b, eps, o, moments);
      if (uncut) *uncut = whole.empty() ? UncutOverlap::apart : UncutOverlap::overlapping;
      return whole;
    }
    if (nonneg & bit) return {};  // nothing is left
    const int nf = static_cast<int>(p.faces.size());
    uint64_t crossing = 0;
    for (int f = 0; f < nf; ++f) {
      mp.face_near[f] &= ~bit;  // (a face is not coplanar with its own body's cut)
      if ((mp.face_out[f] & bit) && !(mp.face_nonneg[f] & bit)) crossing |= uint64_t{1} << f;
    }
    // The reference point on the cut plane, so the cut face adds nothing to
    // the sums. Better: at the corner where the cut meets two faces of the
    // cut body that it crosses (near the overlap, which lies at the cut):
    // their pieces then add nothing either, and the cut body's pieces count
    // only for volume and moment (S_A comes from the other body's pieces or
    // is A's own), so they are skipped.
    int f1 = -1, f2 = -1;
    double best = 0.5;  // |det| of the three unit normals: the corner must be well conditioned
    for (uint64_t i = crossing; i; i &= i - 1) {
      const int fi = std::countr_zero(i);
      const Vec3 ci = cut->normal.cross(p.planes[fi].normal);
      for (uint64_t j = i & (i - 1); j; j &= j - 1) {
        const int fj = std::countr_zero(j);
        const double det = std::abs(ci.dot(p.planes[fj].normal));
        if (det > best) best = det, f1 = fi, f2 = fj;
      }
    }
    if (f1 >= 0) {
      const Vec3 &n0 = cut->normal, &n1 = p.planes[f1].normal, &n2 = p.planes[f2].normal;
      const double det = n0.dot(n1.cross(n2));
      acc.o = (cut->offset * n1.cross(n2) + p.planes[f1].offset * n2.cross(n0) +
               p.planes[f2].offset * n0.cross(n1)) /
              det;
      skip = uint64_t{1} << f1 | uint64_t{1} << f2;
    } else {
      acc.o = o - cut->signed_distance(o) * cut->normal;
    }
    acc.sum_b = cut_a;  // S_A includes A's cut face: take -S_B
    classify(cut_a ? b : a, p, cut, eps, cut_a ? mb : ma);
  } else {
    classify(a, b, nullptr, eps, ma);
    classify(b, a, nullptr, eps, mb);
  }
  // (with a cut: what the masks say about the uncut bodies when the cut
  // overlap is empty)
  auto empty_cut = [&]() {
    if (cut && uncut)
      *uncut = uncut_overlap(ma, a.vertices.size(), nfb, mb, b.vertices.size(), nfa, detail::kInsideFactor * eps);
    return Overlap{};
  };
  if (separated(ma, a.vertices.size()) || separated(mb, b.vertices.size())) return empty_cut();
  // Coplanar pairs: face i of A near plane j of B, or face j of B near plane i of A.
  const auto plane_a = [&](int i) -> const Plane& { return i < nfa ? a.planes[i] : *cut; };
  const auto plane_b = [&](int j) -> const Plane& { return j < nfb ? b.planes[j] : *cut; };
  for (int i = 0; i < nfa; ++i)
    for (uint64_t bits = ma.face_near[i]; bits; bits &= bits - 1) {
      const int j = std::countr_zero(bits);
      const Rule r = parallel_rule(a.planes[i], plane_b(j));
      if (r == Rule::opposite) return empty_cut();  // touching face to face: A n B lies in the plane
      if (r == Rule::same) {
        ma.same[i] |= uint64_t{1} << j;
        if (j < nfb) mb.same[j] |= uint64_t{1} << i;
      }
    }
  for (int j = 0; j < nfb; ++j)
    for (uint64_t bits = mb.face_near[j]; bits; bits &= bits - 1) {
      const int i = std::countr_zero(bits);
      const Rule r = parallel_rule(plane_a(i), b.planes[j]);
      if (r == Rule::opposite) return empty_cut();
      if (r == Rule::same) {
        if (i < nfa) ma.same[i] |= uint64_t{1} << j;
        mb.same[j] |= uint64_t{1} << i;
      }
    }
  add_faces_small(a, b, cut, ma, cut && cut_a ? skip : 0, true, acc);
  add_faces_small(b, a, cut, mb, cut && !cut_a ? skip : 0, false, acc);
  const Overlap r = finish(acc);
  return r.empty() ? empty_cut() : r;
}

// ---- general path: any size, heap tables ----------------------------------

// d[j * np + v]: distance of p's vertex v to q's plane j.
std::vector<double> distance_table(const ConvexPolyhedron& p, const ConvexPolyhedron& q) {
  const size_t np = p.vertices.size(), nq = q.planes.size();
  std::vector<double> d(nq * np), buf(4 * std::max<size_t>(nq, 2 * kLanes)), dv(std::max<size_t>(nq, 2 * kLanes));
  PlaneColumns cols;
  cols.set(q, buf.data());
  for (size_t v = 0; v < np; ++v) {
    distances_to_planes(cols, &p.vertices[v], 1, 0.0, dv.data(), 0, nullptr);
    for (size_t j = 0; j < nq; ++j) d[j * np + v] = dv[j];
  }
  return d;
}

// The same test on a distance table of p's vertices (np) to q's planes (nq).
bool separated(const std::vector<double>& d, size_t np, size_t nq) {
  for (size_t j = 0; j < nq; ++j)
    if (std::all_of(d.begin() + j * np, d.begin() + (j + 1) * np, [](double x) { return x >= 0.0; })) return true;
  return false;
}

bool face_near(const std::vector<int>& loop, const double* row, double eps) {
  for (int v : loop)
    if (!(std::abs(row[v]) <= eps)) return false;
  return true;
}

// same(f, j): face f of p and plane j of q form a coplanar-same pair.
template <class Same>
void add_faces_general(const ConvexPolyhedron& p, const ConvexPolyhedron& q, const std::vector<double>& d,
                       Same same, bool p_is_a, Accumulator& acc) {
  const size_t np = p.vertices.size();
  const int nf = static_cast<int>(p.faces.size()), nq = static_cast<int>(q.planes.size());
  std::vector<int> cuts(nq);
  for (int f = 0; f < nf; ++f) {
    const auto& loop = p.faces[f];
    int ncut = 0;
    bool gone = false;
    for (int j = 0; j < nq && !gone; ++j) {
      if (same(f, j)) {
        if (!p_is_a) gone = true;
        continue;
      }
      const double* row = d.data() + j * np;
      double mn = INFINITY, mx = -INFINITY;
      for (int v : loop) {
        mn = std::min(mn, row[v]);
        mx = std::max(mx, row[v]);
      }
      if (mn >= 0.0) gone = true;
      else if (mx > 0.0) cuts[ncut++] = j;
    }
    if (gone) continue;
    const double* first = ncut ? d.data() + cuts[0] * np : nullptr;
    int next = 0;
    clip_and_add(p, f, q, nullptr, first, 1, ncut, [&]() { return cuts[next++]; }, p_is_a, acc);
  }
}

Overlap intersect_general(const ConvexPolyhedron& a, const ConvexPolyhedron& b, double eps, const Vec3& o,
                          OverlapMoments* moments) {
  const std::vector<double> d_ab = distance_table(a, b), d_ba = distance_table(b, a);
  const size_t nva = a.vertices.size(), nvb = b.vertices.size();
  if (separated(d_ab, nva, b.planes.size()) || separated(d_ba, nvb, a.planes.size())) return {};
  const int nfa = static_cast<int>(a.faces.size()), nfb = static_cast<int>(b.faces.size());
  std::vector<char> same(static_cast<size_t>(nfa) * nfb, 0);
  for (int i = 0; i < nfa; ++i)
    for (int j = 0; j < nfb; ++j) {
      if (!face_near(a.faces[i], d_ab.data() + j * nva, eps) && !face_near(b.faces[j], d_ba.data() + i * nvb, eps))
        continue;
      const Rule r = parallel_rule(a.planes[i], b.planes[j]);
      if (r == Rule::opposite) return {};
      same[static_cast<size_t>(i) * nfb + j] = r == Rule::same;
    }
  Accumulator acc;
  acc.o = o;
  acc.moments = moments;
  add_faces_general(a, b, d_ab, [&](int i, int j) { return same[static_cast<size_t>(i) * nfb + j] != 0; }, true, acc);
  add_faces_general(b, a, d_ba, [&](int j, int i) { return same[static_cast<size_t>(i) * nfb + j] != 0; }, false, acc);
  return finish(acc);
}

// The cheap rejections shared by intersect and intersect_cut (false: A n B
// is certainly empty), then the coplanar tolerance and the reference point.
// plane_test: also the face planes' early exit (callers that give the
// spheres have rejected near misses already; the face-plane separation is
// found in either path anyway, on the distances it computes).
bool prepare(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const BoundingSphere& sa,
             const BoundingSphere& sb, bool plane_test, double& eps, Vec3& o) {
  if (a.vertices.empty() || b.vertices.empty() || a.faces.empty() || b.faces.empty()) return false;
  const double reach = sa.radius + sb.radius;
  if ((sa.center - sb.center).squaredNorm() > reach * reach) return false;
  if (plane_test && (separated_by_planes(a, b) || separated_by_planes(b, a))) return false;
  eps = kCoplanar * detail::pair_scale(sa, sb);
  o = 0.5 * (sa.center + sb.center);
  return true;
}

Overlap intersect_dispatch(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const BoundingSphere& sa,
                           const BoundingSphere& sb, bool plane_test, bool allow_small,
                           OverlapMoments* moments = nullptr) {
  double eps;
  Vec3 o;
  if (moments) *moments = OverlapMoments{};
  if (!prepare(a, b, sa, sb, plane_test, eps, o)) return {};
  if (allow_small && small_enough(a, b) && small_enough(b, a)) return intersect_small(a, b, eps, o, moments);
  return intersect_general(a, b, eps, o, moments);
}

}  // namespace

Overlap intersect(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  return intersect_dispatch(a, b, bounding_sphere(a), bounding_sphere(b), true, true);
}

Overlap intersect(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const BoundingSphere& sa,
                  const BoundingSphere& sb) {
  return intersect_dispatch(a, b, sa, sb, false, true);
}

Overlap intersect(const ConvexPolyhedron& a, const ConvexPolyhedron& b, OverlapMoments& moments) {
  return intersect_dispatch(a, b, bounding_sphere(a), bounding_sphere(b), true, true, &moments);
}

namespace {

Overlap intersect_cut_with(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Plane& cut, bool cut_a,
                           const BoundingSphere& sa, const BoundingSphere& sb, bool plane_test,
                           UncutOverlap* uncut = nullptr, OverlapMoments* moments = nullptr) {
  const ConvexPolyhedron& p = cut_a ? a : b;
  const ConvexPolyhedron& q = cut_a ? b : a;
  if (uncut) *uncut = UncutOverlap::unknown;
  if (moments) *moments = OverlapMoments{};
  if (p.vertices.empty()) return {};
  if (!small_enough(p, q, 1) || !small_enough(q, p, 1)) {  // large bodies: the general path on the clipped body
    const ConvexPolyhedron clipped = clip(p, cut);
    const ConvexPolyhedron &ca = cut_a ? clipped : a, &cb = cut_a ? b : clipped;
    return intersect_dispatch(ca, cb, bounding_sphere(ca), bounding_sphere(cb), true, true, moments);
  }
  double eps;
  Vec3 o;
  if (!prepare(a, b, sa, sb, plane_test, eps, o)) {  // A n B empty, so is the cut one
    if (uncut) *uncut = UncutOverlap::apart;
    return {};
  }
  return intersect_small(a, b, eps, o, moments, &cut, cut_a, uncut);
}

}  // namespace

Overlap intersect_cut(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Plane& cut, bool cut_a) {
  return intersect_cut_with(a, b, cut, cut_a, bounding_sphere(a), bounding_sphere(b), true);
}

Overlap intersect_cut(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Plane& cut, bool cut_a,
                      const BoundingSphere& sa, const BoundingSphere& sb) {
  return intersect_cut_with(a, b, cut, cut_a, sa, sb, false);
}

Overlap intersect_cut(const ConvexPolyhedron& a, const ConvexPolyhedron& b, const Plane& cut, bool cut_a,
                      const BoundingSphere& sa, const BoundingSphere& sb, UncutOverlap& uncut,
                      OverlapMoments* moments) {
  return intersect_cut_with(a, b, cut, cut_a, sa, sb, false, &uncut, moments);
}

Overlap detail::intersect_general_path(const ConvexPolyhedron& a, const ConvexPolyhedron& b) {
  return intersect_dispatch(a, b, bounding_sphere(a), bounding_sphere(b), true, false);
}

}  // namespace ice
