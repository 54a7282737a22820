// Gather the per-interaction force slots per body in a fixed order (CSR
// adjacency, beams in increasing index), so the sums are identical for any
// thread count; then external loads and the contacts' provisional forces
// (gather_contacts).
#include "contact/contact.hpp"
#include "ice/workspace.hpp"
#include "util/parallel.hpp"

namespace ice {

void gather_forces(const Model& m, State& s, Workspace& w) {
  const int n = m.body_count();
  const bool water = m.switches.water && m.water.enabled;
#pragma omp parallel for schedule(static) if (n > parallel_threshold)
  for (int i = 0; i < n; ++i) {
    if (m.kind[i] == BodyKind::fixed) continue;
    Vec3 f = w.force[i], t = w.torque[i];
    if (water) f += w.water_force[i], t += w.water_torque[i];
    for (int e = m.body_beam_start[i]; e < m.body_beam_start[i + 1]; ++e) {
      const int k = m.body_beams[e];
      const auto& slot = w.beam_slot[k];
      if (m.beam_ends[k][0] == i) {
        f -= slot[0], t += slot[1];
      } else {
        f += slot[0], t += slot[2];
      }
    }
    w.force[i] = f;
    w.torque[i] = t;
  }
  if (!s.external_force.empty()) {
    for (int i = 0; i < n; ++i)
      if (m.kind[i] == BodyKind::dynamic) w.force[i] += s.external_force[i];
  }
  if (!s.external_torque.empty()) {
    for (int i = 0; i < n; ++i)
      if (m.kind[i] == BodyKind::dynamic) w.torque[i] += s.external_torque[i];
  }
  if (m.switches.contact) {
    // (contact_damping puts the final contact forces in place of these)
    w.contact.force_without_contacts = w.force;
    w.contact.torque_without_contacts = w.torque;
    gather_contacts(m, s, w);
  }
}

}  // namespace ice
