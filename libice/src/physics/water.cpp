// Still water (PHYSICS.md section 6; docs/theory.md, "Water"): buoyancy by
// exact waterline clipping of each dynamic body, and quadratic drag per
// submerged face moving into the water,
//   f = -1/2 rho_w C_d A_f max(0, v_f . n)^2 n   at the face's (submerged) centroid,
// where A_f and the centroid are those of the face's submerged part.
#include <cmath>

#include "model/water_line.hpp"
#include "physics/stages.hpp"

namespace ice {

namespace {

constexpr int max_face_vertices = 64;

struct SubmergedFace {
  double area = 0.0;
  Vec3 centroid = Vec3::Zero();
};

// Submerged part of a face (polygon loop) given the vertices' signed
// distances to the water plane (<= 0: submerged), in the body frame.
SubmergedFace clip_face(const ConvexPolyhedron& p, const std::vector<int>& loop, const double* dist) {
  Vec3 poly[2 * max_face_vertices];
  int n = 0;
  const int nv = static_cast<int>(loop.size());
  for (int k = 0; k < nv && n < 2 * max_face_vertices - 1; ++k) {
    const int i = loop[k], j = loop[(k + 1) % nv];
    const double di = dist[k], dj = dist[(k + 1) % nv];
    if (di <= 0.0) poly[n++] = p.vertices[i];
    if ((di < 0.0 && dj > 0.0) || (di > 0.0 && dj < 0.0)) {
      const double t = di / (di - dj);
      poly[n++] = p.vertices[i] + t * (p.vertices[j] - p.vertices[i]);
    }
  }
  SubmergedFace f;
  if (n < 3) return f;
  Vec3 moment = Vec3::Zero();
  double total = 0.0;
  for (int k = 1; k + 1 < n; ++k) {
    const Vec3 t = 0.5 * (poly[k] - poly[0]).cross(poly[k + 1] - poly[0]);
    const double a = t.norm();
    total += a;
    moment += a * (poly[0] + poly[k] + poly[k + 1]) / 3.0;
  }
  f.area = total;
  if (total > 0.0) f.centroid = moment / total;
  return f;
}

}  // namespace

void water_forces(const Model& m, State& s, Workspace& w) {
  const int n = m.body_count();
  const double rho = m.water.density, g = m.gravity;
  const double drag_factor = 0.5 * rho * m.water.drag_coefficient;
  const bool drag = drag_factor > 0.0;
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (int i = 0; i < n; ++i) {
    Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
    Vec3 dforce = Vec3::Zero(), dtorque = Vec3::Zero();
    double potential = 0.0;
    if (m.kind[i] == BodyKind::dynamic) {
      const Mat3& R = w.rotation[i];
      const Vec3& p = s.position[i];
      const ClippedVolume sub = submerged_part(m, i, R, p);
      if (sub.volume > 0.0) {
        const Vec3 arm = R * sub.centroid;
        const Vec3 fb(0.0, 0.0, rho * g * sub.volume);
        force += fb;
        torque += arm.cross(fb);
        potential = buoyancy_potential_of(m, sub, R, p);
        if (drag) {
          const ConvexPolyhedron& shape = m.shape[i];
          const Vec3 up = R.row(2).transpose();  // world z in body axes
          const double offset = m.water.surface_z - p.z();
          const bool submerged = offset >= m.radius[i];
          const Vec3& v = s.velocity[i];
          const Vec3& om = s.angular_velocity[i];
          const int f0 = m.face_start[i];
          for (std::size_t f = 0; f < shape.faces.size(); ++f) {
            const auto& loop = shape.faces[f];
            double area = m.face_area[f0 + f];
            Vec3 centroid = m.face_centroid[f0 + f];
            if (!submerged) {
              double dist[max_face_vertices];
              const int nv = static_cast<int>(loop.size());
              if (nv > max_face_vertices) continue;  // never for ice prisms; documented limit
              bool any_dry = false, any_wet = false;
              for (int k = 0; k < nv; ++k) {
                dist[k] = up.dot(shape.vertices[loop[k]]) - offset;
                any_dry |= dist[k] > 0.0;
                any_wet |= dist[k] < 0.0;
              }
              if (!any_wet) continue;
              if (any_dry) {
                const SubmergedFace sf = clip_face(shape, loop, dist);
                area = sf.area;
                centroid = sf.centroid;
              }
            }
            const Vec3 nrm = R * m.face_normal[f0 + f];
            const Vec3 r = R * centroid;
            const double vn = (v + om.cross(r)).dot(nrm);
            if (vn <= 0.0 || !(area > 0.0)) continue;
            const Vec3 fd = (-drag_factor * area * vn * vn) * nrm;
            dforce += fd;
            dtorque += r.cross(fd);
          }
          force += dforce;
          torque += dtorque;
        }
      }
    }
    w.water_force[i] = force;
    w.water_torque[i] = torque;
    w.drag_force[i] = dforce;
    w.drag_torque[i] = dtorque;
    w.buoyancy_potential[i] = potential;
  }
}

}  // namespace ice
