// Finite-value check after each step: names the first body that went bad
// and, if one of its beams carries a non-finite force, that beam.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "ice/step.hpp"
#include "ice/time_step.hpp"
#include "util/parallel.hpp"

namespace ice {

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }

const char* kind_name(BodyKind k) {
  switch (k) {
    case BodyKind::dynamic: return "dynamic";
    case BodyKind::driven: return "driven";
    case BodyKind::fixed: return "fixed";
  }
  return "?";
}

}  // namespace

void check_finite(const Model& m, const State& s, const Workspace& w) {
  const int n = m.body_count();
  int bad = n;  // none
#pragma omp parallel for schedule(static) reduction(min : bad) if (n > parallel_threshold)
  for (int i = 0; i < n; ++i) {
    const Quat& q = s.orientation[i];
    const bool ok = finite(s.position[i]) && finite(s.velocity[i]) && finite(s.angular_velocity[i]) &&
                    std::isfinite(q.w()) && finite(q.vec());
    if (!ok) bad = std::min(bad, i);
  }
  if (bad == n) return;
  std::ostringstream msg;
  msg << "non-finite state at step " << s.step << " (t = " << s.time << " s): body " << bad << " ("
      << kind_name(m.kind[bad]) << ", started at " << m.initial_position[bad].transpose() << " m)";
  if (static_cast<int>(w.beam_slot.size()) == m.beam_count() && !m.body_beam_start.empty()) {
    for (int e = m.body_beam_start[bad]; e < m.body_beam_start[bad + 1]; ++e) {
      const int k = m.body_beams[e];
      const auto& slot = w.beam_slot[k];
      if (!finite(slot[0]) || !finite(slot[1]) || !finite(slot[2])) {
        msg << "; beam " << k << " (bodies " << m.beams[k].a << "-" << m.beams[k].b << ") has a non-finite force";
        break;
      }
    }
  }
  if (static_cast<int>(w.force.size()) == n && !finite(w.force[bad])) msg << "; its total force is non-finite";
  msg << ". Is the time step above the stable limit (" << stable_time_step(m) << " s)?";
  throw NumericalError(msg.str());
}

}  // namespace ice
