// Explicit symplectic Euler (leapfrog with velocities at half steps) for
// translation, the same for rotation in the body frame with the gyroscopic
// term, and a quaternion update by the exact exponential of the body-frame
// rotation increment, renormalised (docs/theory.md, "Rigid bodies and time
// integration"). Driven bodies move with the prescribed velocity, rotation
// locked; fixed bodies do not move.
#include <cmath>

#include "ice/workspace.hpp"
#include "util/parallel.hpp"

namespace ice {

void integrate_bodies(const Model& m, State& s, Workspace& w) {
  const int n = m.body_count();
  const double dt = m.dt;
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (int i = 0; i < n; ++i) {
    switch (m.kind[i]) {
      case BodyKind::dynamic: {
        const Vec3 v_old = s.velocity[i];
        const Vec3 v_new = v_old + (dt * m.inv_mass[i]) * w.force[i];
        const Mat3& R = w.rotation[i];
        const Vec3 w_old = s.angular_velocity[i];
        const Vec3 wb = R.transpose() * w_old;
        const Vec3 tb = R.transpose() * w.torque[i];
        const Vec3 Lb = m.inertia[i] * wb;
        const Vec3 wb_new = wb + dt * (m.inv_inertia[i] * (tb - wb.cross(Lb)));
        const Vec3 w_new = R * wb_new;  // = R(t+dt) wb_new: the increment is about wb_new itself
        w.gravity_potential[i] = m.mass[i] * m.gravity * (s.position[i].z() - m.initial_position[i].z());
        s.velocity[i] = v_new;
        s.angular_velocity[i] = w_new;
        s.position[i] += dt * v_new;
        const double angle = wb_new.norm() * dt;
        if (angle > 0.0) {
          const Vec3 axis = wb_new / wb_new.norm();
          const double hs = std::sin(0.5 * angle);
          const Quat dq(std::cos(0.5 * angle), hs * axis.x(), hs * axis.y(), hs * axis.z());
          s.orientation[i] = (s.orientation[i] * dq).normalized();
        }
        w.velocity_mid[i] = 0.5 * (v_old + v_new);
        w.angular_velocity_mid[i] = 0.5 * (w_old + w_new);
        // Leapfrog: s.velocity holds half-step velocities, so the velocity
        // at the time level of this step's forces is their mean.
        const Vec3 wb_mid = 0.5 * (wb + wb_new);
        w.kinetic[i] = 0.5 * m.mass[i] * w.velocity_mid[i].squaredNorm() + 0.5 * wb_mid.dot(m.inertia[i] * wb_mid);
        break;
      }
      case BodyKind::driven:
        s.velocity[i] = m.drive_velocity;
        s.angular_velocity[i].setZero();
        s.position[i] += dt * m.drive_velocity;
        w.velocity_mid[i] = m.drive_velocity;
        w.angular_velocity_mid[i].setZero();
        w.kinetic[i] = 0.0;
        w.gravity_potential[i] = 0.0;
        break;
      case BodyKind::fixed:
        w.velocity_mid[i].setZero();
        w.angular_velocity_mid[i].setZero();
        w.kinetic[i] = 0.0;
        w.gravity_potential[i] = 0.0;
        break;
    }
  }
  s.time += dt;
  ++s.step;
  if (m.driven_count > 0) s.pushed_length += dt * m.drive_velocity.norm();
}

}  // namespace ice
