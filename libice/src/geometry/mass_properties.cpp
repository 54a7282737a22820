// Exact volume, centroid and inertia of a convex polyhedron: every face is
// fanned into triangles and each triangle makes a tetrahedron with a
// reference point near the body (the vertex mean), which keeps the sums
// well conditioned far from the origin. Tetrahedron covariance after Tonon
// (2004): C = det/120 (sum v v^T + (sum v)(sum v)^T).
#include "ice/geometry.hpp"

namespace ice {

MassProperties mass_properties(const ConvexPolyhedron& p) {
  MassProperties m;
  if (p.vertices.empty()) return m;
  Vec3 o = Vec3::Zero();
  for (const Vec3& v : p.vertices) o += v;
  o /= static_cast<double>(p.vertices.size());

  double six_vol = 0.0;
  Vec3 moment24 = Vec3::Zero();  // 24 x first moment about o
  Mat3 cov120 = Mat3::Zero();    // 120 x second moment about o
  for (const auto& loop : p.faces) {
    const Vec3 a = p.vertices[loop[0]] - o;
    for (size_t k = 1; k + 1 < loop.size(); ++k) {
      const Vec3 b = p.vertices[loop[k]] - o;
      const Vec3 c = p.vertices[loop[k + 1]] - o;
      const double det = a.dot(b.cross(c));
      const Vec3 s = a + b + c;
      six_vol += det;
      moment24 += det * s;
      cov120 += det * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
  }
  m.volume = six_vol / 6.0;
  if (!(m.volume > 0.0)) {
    m.volume = std::max(m.volume, 0.0);
    m.centroid = o;
    return m;
  }
  const Vec3 r = moment24 / 24.0 / m.volume;  // centroid relative to o
  m.centroid = o + r;
  const Mat3 cov = cov120 / 120.0 - m.volume * r * r.transpose();  // about the centroid
  m.inertia = cov.trace() * Mat3::Identity() - cov;
  m.inertia = 0.5 * (m.inertia + m.inertia.transpose()).eval();
  return m;
}

}  // namespace ice
