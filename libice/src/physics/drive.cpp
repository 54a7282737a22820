// Driven bodies: prescribed velocity, rotation locked (docs/theory.md, "Rigid
// bodies and time integration").
// Also caches each body's rotation matrix for the stages of this step.
#include "ice/workspace.hpp"
#include "util/parallel.hpp"

namespace ice {

void drive_bodies(const Model& m, State& s, Workspace& w) {
  const int n = m.body_count();
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (int i = 0; i < n; ++i) {
    if (m.kind[i] == BodyKind::driven) {
      s.velocity[i] = m.drive_velocity;
      s.angular_velocity[i].setZero();
      s.orientation[i] = Quat::Identity();
    }
    w.rotation[i] = s.orientation[i].toRotationMatrix();
  }
}

}  // namespace ice
