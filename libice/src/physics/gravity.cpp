// Gravity: -m g ez at the centroid of every dynamic body. This stage also
// starts the per-body force accumulators that stage_gather adds to.
#include "ice/workspace.hpp"
#include "util/parallel.hpp"

namespace ice {

void gravity_forces(const Model& m, State& s, Workspace& w) {
  const int n = m.body_count();
  const bool on = m.switches.gravity;
  const double g = m.gravity;
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (int i = 0; i < n; ++i) {
    w.force[i] = (on && m.kind[i] == BodyKind::dynamic) ? Vec3(0.0, 0.0, -m.mass[i] * g) : Vec3::Zero();
    w.torque[i].setZero();
  }
}

}  // namespace ice
