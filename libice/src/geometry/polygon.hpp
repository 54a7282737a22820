// Internal helpers shared by clipping and intersection: a polygon buffer
// that lives on the stack for small polygons, the Sutherland-Hodgman cut of
// a convex polygon by a half-space, and the divergence-theorem sums of one
// face polygon.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include "ice/geometry.hpp"

namespace ice::detail {

// Two ping-pong vertex buffers plus distances. Inline storage for up to
// kInline vertices; larger polygons fall back to the heap.
class PolygonScratch {
 public:
  static constexpr int kInline = 64;

  Vec3* points(int which, int n) {
    if (n <= kInline) return inline_pts_[which];
    heap_pts_[which].resize(n);
    return heap_pts_[which].data();
  }
  double* distances(int n) {
    if (n <= kInline) return inline_dist_;
    heap_dist_.resize(n);
    return heap_dist_.data();
  }

 private:
  Vec3 inline_pts_[2][kInline];
  double inline_dist_[kInline];
  std::vector<Vec3> heap_pts_[2];
  std::vector<double> heap_dist_;
};

// Keeps the part of the convex polygon at(0..n) with d <= 0 (d the signed
// distances of the vertices). Vertices with d == 0 are kept, crossing points
// are made only for strict sign changes, so t lies in (0, 1) and no NaN can
// arise. out must hold 2n points (n + 1 suffice for a truly convex polygon;
// 2n covers rounding noise). Returns the number of output vertices.
template <class At>
inline int clip_polygon_at(At at, const double* d, int n, Vec3* out) {
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1 == n) ? 0 : i + 1;
    const double di = d[i], dj = d[j];
    const Vec3& vi = at(i);
    if (di <= 0.0) out[m++] = vi;
    if ((di < 0.0 && dj > 0.0) || (di > 0.0 && dj < 0.0)) {
      const double t = di / (di - dj);
      out[m++] = vi + t * (at(j) - vi);
    }
  }
  return m;
}

// The polygon in[0..n).
inline int clip_polygon(const Vec3* in, const double* d, int n, Vec3* out) {
  return clip_polygon_at([in](int i) -> const Vec3& { return in[i]; }, d, n, out);
}

// The face verts[loop[0..n)] of a body, read in place instead of copied.
inline int clip_polygon_indexed(const Vec3* verts, const int* loop, const double* d, int n, Vec3* out) {
  return clip_polygon_at([verts, loop](int i) -> const Vec3& { return verts[loop[i]]; }, d, n, out);
}

// Area and area-weighted first moment (relative to o) of a planar polygon
// with unit normal n (the polygon is counter-clockwise about n).
struct FaceSums {
  double area = 0.0;
  Vec3 moment = Vec3::Zero();  // integral of (x - o) dA
};

inline FaceSums face_sums(const Vec3* p, int m, const Vec3& n, const Vec3& o) {
  FaceSums s;
  if (m < 3) return s;
  const Vec3 p0 = p[0] - o;
  double area2 = 0.0;
  Vec3 mom6 = Vec3::Zero();
  Vec3 prev = p[1] - o;
  for (int k = 2; k < m; ++k) {
    const Vec3 cur = p[k] - o;
    const double a = n.dot((prev - p0).cross(cur - p0));
    area2 += a;
    mom6 += a * (p0 + prev + cur);
    prev = cur;
  }
  s.area = 0.5 * area2;
  s.moment = mom6 / 6.0;
  return s;
}

// The second moment of area of the same polygon about o: the integral of
// (x - o)(x - o)^T dA, from its fan of triangles (each A/12 (sum of its
// vertices' outer products + that of their sum)).
inline Mat3 face_second_moment(const Vec3* p, int m, const Vec3& n, const Vec3& o) {
  Mat3 j12 = Mat3::Zero();
  if (m < 3) return j12;
  const Vec3 p0 = p[0] - o;
  Vec3 prev = p[1] - o;
  for (int k = 2; k < m; ++k) {
    const Vec3 cur = p[k] - o;
    const double a = 0.5 * n.dot((prev - p0).cross(cur - p0));
    const Vec3 sum = p0 + prev + cur;
    j12 += a * (p0 * p0.transpose() + prev * prev.transpose() + cur * cur.transpose() + sum * sum.transpose());
    prev = cur;
  }
  return j12 / 12.0;
}

// Accumulates one boundary face of a closed body into the volume and the
// first moment about o (divergence theorem, cone from o over the face).
// h is the height of the face plane above o along n.
struct VolumeSums {
  double volume = 0.0;
  Vec3 moment = Vec3::Zero();  // integral of (x - o) dV
  void add(const FaceSums& f, double h) {
    volume += f.area * h / 3.0;
    moment += (h / 4.0) * f.moment;
  }
};

}  // namespace ice::detail
