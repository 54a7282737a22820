// The submerged part of a body below the still water surface, in the body
// frame (docs/theory.md, "Water"): one pass over the body's faces clips each
// at the waterline and sums, exactly, the submerged volume and its centroid
// (divergence theorem with the reference point on the water plane, so the
// cut face adds nothing) and, for drag, each face's submerged area and
// centroid. Fast paths for bodies wholly dry or wholly submerged, and a
// closed form for a right prism whose side edges all cross the water line
// (submerged_prism: the floating ice element, no clipping). Shared by
// the water stage and finalize() so the buoyancy potential at t = 0 is the
// same computation as in the run.
#pragma once
#include "ice/geometry.hpp"
#include "ice/model.hpp"

namespace ice {

struct Submerged {
  double volume = 0.0;
  Vec3 centroid = Vec3::Zero();  // body frame
  bool wholly = false;           // wholly submerged (faces are the precomputed ones)
};

inline constexpr int max_waterline_face_vertices = 64;
inline constexpr int max_waterline_body_vertices = 256;

// The closed form for a right prism (Model::prism) whose side edges all
// cross the water plane up . x = offset (body frame), bottom cap wet and
// top cap dry (the floating ice element's usual state); false (nothing
// done) otherwise. With s(y) the wet length of the side line through point
// y of the bottom cap, linear in y: V = A s(c), and the moment is the
// integral of y s + e s^2/2 over the cap, which needs only the cap's area
// A, centroid c and second moment J. Each side face's wet part is a
// trapezoid. Reads only the prism data and the bottom vertices (the water
// stage is bound by memory traffic).
template <class FaceFn>
inline bool submerged_prism(const Model& m, int body, const Vec3& up, double offset, FaceFn&& face, Submerged& s) {
  if (static_cast<std::size_t>(body) >= m.prism.size()) return false;
  const PrismShape& pr = m.prism[body];
  const int n = pr.sides;
  if (n == 0 || 2 * n > max_waterline_body_vertices) return false;
  const Vec3& e = pr.axis;
  const double ue = up.dot(e);  // cosine of the tilt
  if (!(ue > 0.0)) return false;
  const double rise = pr.height * ue;  // a top vertex is this much higher than its bottom vertex
  const Vec3* bottom = m.vertex.data() + m.vertex_start[body];
  double wet[max_waterline_body_vertices / 2];  // wet length of each side edge
  for (int k = 0; k < n; ++k) {
    const double height = up.dot(bottom[k]) - offset;  // of the bottom vertex over the water
    if (!(height < 0.0 && height + rise > 0.0)) return false;
    wet[k] = -height / ue;
  }
  const double A = pr.base_area;
  const Vec3& c = pr.base_centroid;
  const double sc = (offset - up.dot(c)) / ue;  // wet length at the centroid
  const Vec3 g = -up / ue;                      // its gradient over the cap
  const Vec3 Jg = pr.base_second_moment * g;
  s.volume = A * sc;
  s.centroid = (A * sc * c + Jg + (0.5 * (A * sc * sc + g.dot(Jg))) * e) / s.volume;
  face(0, A, c, Vec3(-e));  // the bottom cap, all wet
  for (int k = 0; k < n; ++k) {
    const int k1 = k + 1 == n ? 0 : k + 1;
    const double s0 = wet[k], s1 = wet[k1], sum = s0 + s1;
    const Vec3 d = bottom[k1] - bottom[k];
    const double width = d.norm();
    const Vec3 centroid =
        bottom[k] + ((s0 + 2.0 * s1) / (3.0 * sum)) * d + ((s0 * s0 + s0 * s1 + s1 * s1) / (3.0 * sum)) * e;
    face(2 + k, 0.5 * width * sum, centroid, Vec3(d.cross(e) / width));
  }
  return true;
}

// face(f, area, centroid, normal) is called for every face with a submerged part
// (body frame), unless the body is wholly submerged (then the caller uses
// Model::face_area / face_centroid).
template <class FaceFn>
inline Submerged submerged_part(const Model& m, int body, const Mat3& R, const Vec3& p, FaceFn&& face) {
  Submerged s;
  const double offset = m.water.surface_z - p.z();  // the plane up . x = offset in body axes
  const double r = m.radius[body];
  if (offset >= r) {
    s.volume = m.volume[body];
    s.wholly = true;
    return s;
  }
  if (offset <= -r) return s;
  const Vec3 up = R.row(2).transpose();
  if (submerged_prism(m, body, up, offset, face, s)) return s;
  const Vec3 o = offset * up;  // reference point on the plane
  // Flat shape arrays (Model::vertex, face_loop): contiguous in body order.
  const int v0 = m.vertex_start[body], nvb = m.vertex_start[body + 1] - v0;
  if (nvb > max_waterline_body_vertices) throw Error("water: a body with more than 256 vertices");
  const Vec3* vert = m.vertex.data() + v0;
  double dist[max_waterline_body_vertices];  // height of each vertex over the water plane
  bool any_wet = false;
  for (int k = 0; k < nvb; ++k) {
    dist[k] = up.dot(vert[k]) - offset;
    any_wet |= dist[k] < 0.0;
  }
  if (!any_wet) return s;
  double volume = 0.0;
  Vec3 moment = Vec3::Zero();
  Vec3 poly[2 * max_waterline_face_vertices];
  const int f0 = m.face_start[body], nf = m.face_start[body + 1] - f0;
  for (int f = 0; f < nf; ++f) {
    const std::int32_t* loop = m.face_loop.data() + m.face_loop_start[f0 + f];
    const int nv = m.face_loop_start[f0 + f + 1] - m.face_loop_start[f0 + f];
    if (nv > max_waterline_face_vertices) throw Error("water: a face with more than 64 vertices");
    bool face_wet = false, face_dry = false;
    for (int k = 0; k < nv; ++k) {
      face_wet |= dist[loop[k]] < 0.0;
      face_dry |= dist[loop[k]] > 0.0;
    }
    if (!face_wet) continue;
    int n = 0;
    if (!face_dry) {
      for (int k = 0; k < nv; ++k) poly[n++] = vert[loop[k]];
    } else {
      for (int k = 0; k < nv; ++k) {
        const int k1 = k + 1 == nv ? 0 : k + 1;
        const double di = dist[loop[k]], dj = dist[loop[k1]];
        const Vec3& vi = vert[loop[k]];
        if (di <= 0.0) poly[n++] = vi;
        if ((di < 0.0 && dj > 0.0) || (di > 0.0 && dj < 0.0)) {
          const double t = di / (di - dj);
          poly[n++] = vi + t * (vert[loop[k1]] - vi);
        }
      }
    }
    if (n < 3) continue;
    const Vec3& normal = m.face_normal[f0 + f];
    double area = 0.0;
    Vec3 area_moment = Vec3::Zero();
    const Vec3 p0 = poly[0];
    const double h0 = (p0 - o).dot(normal);  // height of the fan's apex over the face plane
    for (int k = 1; k + 1 < n; ++k) {
      const double a = 0.5 * (poly[k] - p0).cross(poly[k + 1] - p0).dot(normal);
      area += a;
      area_moment += a * (p0 + poly[k] + poly[k + 1]);
    }
    // The pyramid (apex o, this face as base): volume A h0 / 3, centroid
    // (o + 3 c) / 4 with c = area_moment / (3 A) the face's centroid; summed
    // over the fan's tetrahedra this is exact for the planar face.
    const double v = area * h0 / 3.0;
    volume += v;
    moment += (h0 / 3.0) * (area * o + area_moment);
    if (area > 0.0) face(f, area, Vec3(area_moment / (3.0 * area)), normal);
  }
  if (volume > 0.0) {
    s.volume = volume;
    s.centroid = moment / (4.0 * volume);
  }
  return s;
}

// Potential of the buoyancy field of that submerged part [J]:
// rho_w g V_sub (z_s - z_c), so that -grad gives rho_w g V_sub upwards.
inline double buoyancy_potential_of(const Model& m, const Submerged& sub, const Mat3& R, const Vec3& p) {
  if (!(sub.volume > 0.0)) return 0.0;
  const double zc = p.z() + R.row(2).dot(sub.centroid);
  return m.water.density * m.gravity * sub.volume * (m.water.surface_z - zc);
}

}  // namespace ice
