// Still water (docs/theory.md, "Water"): exact
// buoyancy of each dynamic body's submerged part, and quadratic drag per
// submerged face moving into the water,
//   f = -1/2 rho_w C_d A_f max(0, v_f . n)^2 n   at the face's (submerged) centroid,
// where A_f and the centroid are those of the face's submerged part. One
// pass gives both (model/water_line.hpp: a closed form for floating prisms,
// waterline clipping of the faces otherwise).
#include <cmath>

#include "ice/workspace.hpp"
#include "model/water_line.hpp"
#include "util/parallel.hpp"

namespace ice {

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
      // Drag in body axes (no per-face rotation): v_b, omega_b.
      const Vec3 vb = R.transpose() * s.velocity[i];
      const Vec3 wb = R.transpose() * s.angular_velocity[i];
      const int f0 = m.face_start[i];
      Vec3 dforce_b = Vec3::Zero(), dtorque_b = Vec3::Zero();
      // Drag of one face with submerged area A and centroid c (body frame).
      auto face_drag = [&](int, double A, const Vec3& c, const Vec3& nrm) {
        const double vn = (vb + wb.cross(c)).dot(nrm);
        if (vn <= 0.0) return;
        const Vec3 fd = (-drag_factor * A * vn * vn) * nrm;
        dforce_b += fd;
        dtorque_b += c.cross(fd);
      };
      const Submerged sub = drag ? submerged_part(m, i, R, p, face_drag)
                                 : submerged_part(m, i, R, p, [](int, double, const Vec3&, const Vec3&) {});
      if (sub.volume > 0.0) {
        if (drag && sub.wholly)
          for (int f = 0; f < m.face_start[i + 1] - f0; ++f) face_drag(f, m.face_area[f0 + f], m.face_centroid[f0 + f], m.face_normal[f0 + f]);
        dforce = R * dforce_b;
        dtorque = R * dtorque_b;
        const Vec3 arm = R * sub.centroid;
        const Vec3 fb(0.0, 0.0, rho * g * sub.volume);
        force = fb + dforce;
        torque = arm.cross(fb) + dtorque;
        potential = buoyancy_potential_of(m, sub, R, p);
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
