// The contact slots into per-body forces, in candidate order (called by the
// gather stage, src/physics/gather.cpp).
#include "contact/contact.hpp"

namespace ice {

void gather_contacts(const Model& m, const State& s, Workspace& w) {
  if (!m.switches.contact) return;
  const ContactWorkspace& cw = w.contact;
  const std::size_t nb = w.force.size();
  const bool compact = cw.slot_active.size() == cw.slot.size();
  for (std::size_t k = 0; k < cw.candidates.size(); ++k) {
    if (!(compact ? cw.slot_active[k] : cw.slot[k].active)) continue;
    const ContactSlot& slot = cw.slot[k];
    if (!slot.active) continue;
    const std::size_t a = cw.candidates[k].a, b = cw.candidates[k].b;
    if (a >= nb || b >= nb) continue;
    w.force[a] -= slot.force_b;
    w.torque[a] += slot.torque_a;
    w.force[b] += slot.force_b;
    w.torque[b] += slot.torque_b;
  }
}

}  // namespace ice
