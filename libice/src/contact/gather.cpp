// The contact slots into per-body forces (called by the gather stage,
// src/physics/gather.cpp, and by contact_damping with the final forces).
// Each body adds its pairs in candidate order (ContactWorkspace::body_pairs),
// the order of a serial loop over the candidates, so the sums are the same
// for any thread count.
#include "contact/contact.hpp"
#include "contact/thread_shares.hpp"

namespace ice {

void gather_contacts(const Model& m, const State&, Workspace& w) {
  if (!m.switches.contact) return;
  const ContactWorkspace& cw = w.contact;
  const int n = static_cast<int>(w.force.size());
  if (cw.body_pair_start.size() != static_cast<std::size_t>(n) + 1) return;  // (no contact stage yet)
  for_each_body_by_share(cw, n > parallel_threshold, [&](int i) {
    const int first = cw.body_pair_start[i], last = cw.body_pair_start[i + 1];
    if (first == last) return;
    Vec3 f = w.force[i], t = w.torque[i];
    for (int e = first; e < last; ++e) {
      const std::int64_t k = cw.body_pairs[e];
      const ContactSlot& slot = cw.slot[k];
      if (cw.candidates[k].a == i) {
        f -= slot.force_b;
        t += slot.torque_a;
      } else {
        f += slot.force_b;
        t += slot.torque_b;
      }
    }
    w.force[i] = f;
    w.torque[i] = t;
  });
}

}  // namespace ice
