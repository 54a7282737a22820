// One pair's contact force law (docs/theory.md, "Contact"): elastic k_n V
// capped at sigma_p A (the excess is crushed), a viscous part c_n dV/dt, and
// a tangential spring with a dashpot in parallel, capped at mu f_n; with the
// pair's stored energies for the ledger. Separated from the bookkeeping so
// it can be tested on its own.
#include <algorithm>
#include <cmath>

#include "contact/contact.hpp"

namespace ice {

PairForce pair_force(const ContactCoefficients& c, const Overlap& o, const Vec3& relative_velocity,
                     double reduced_mass, double friction, double dt, ContactPair& h) {
  return pair_force(c, o, relative_velocity, relative_velocity, reduced_mass, friction, dt, h);
}

PairForce pair_force(const ContactCoefficients& c, const Overlap& o, const Vec3& relative_velocity,
                     const Vec3& damping_velocity, double reduced_mass, double friction, double dt, ContactPair& h) {
  PairForce r;
  const double kt = c.tangential_stiffness;
  if (!(o.volume > 0.0) || !(o.area > 0.0)) {
    // No elastic overlap: no force; the spring's and the overlap's stored
    // energy are released (booked by the ledger as friction / residual).
    const double len = h.tangential_spring.norm();
    r.spring_energy_change = kt > 0.0 ? -len * len / (2.0 * kt) : 0.0;
    r.elastic_energy_change = -h.elastic_energy;
    r.plastic_step = h.cut_moved || h.cut_body >= 0;
    h.cut_moved = false;
    h.tangential_spring.setZero();
    h.previous_volume = h.previous_area = h.elastic_energy = 0.0;
    h.touching = false;
    return r;
  }
  r.in_contact = true;
  const Vec3 n = o.area_vector_a / o.area;  // from A into B
  r.normal_dir = n;
  const double V = o.volume, A = o.area;
  const double kn = c.normal_stiffness, sp = c.plastic_limit;

  // Elastic part k_n V, capped at sigma_p A: the excess volume is crushed
  // (the caller cuts it off the crushed body, so the next step starts from
  // k_n V = sigma_p A).
  // (Crushing starts beyond a relative 1e-9 so a pair resting exactly at
  // the cap after a cut does not crush again from rounding.)
  double ve = V;
  if (kn * V > sp * A) {
    ve = sp * A / kn;
    if (kn * V > sp * A * (1.0 + 1e-9)) {
      r.excess_volume = V - ve;
      r.yielded = true;
    }
  }
  const double f_el = kn * ve;
  // Viscous part c_n dV/dt with dV/dt = -A vn, at the damping velocity
  // (the step's mid-velocity estimate, contact/damping.cpp). Derived c_n
  // gives the damping ratio zeta of the linearised contact spring k_n A
  // with the pair's reduced mass: c_n A = 2 zeta sqrt(k_n A m).
  const double vn = damping_velocity.dot(n);  // > 0: separating
  const double f_v = -normal_damping_coefficient(c, A, reduced_mass) * vn;
  const double f_n = std::clamp(f_el + f_v, 0.0, sp * A);
  r.normal = f_n;
  r.elastic = f_el;
  r.damping = (f_n - f_el) * (-vn) * dt;
  r.plastic = sp * r.excess_volume;

  // Stored normal elastic energy k_n V_e^2 / (2A): exact for a flat elastic
  // layer (face contacts and every crushed contact, whose elastic part is a
  // layer under the blunted face); 3/4 of the true value for an elastic
  // edge contact (V ~ d^2), returning to 0 when the pair separates.
  const double e_old = h.elastic_energy;
  const double e = kn * ve * ve / (2.0 * A);

  // Tangential spring: rotate into the current contact plane keeping its
  // length, add -k_t v_t dt (the displacement increment: lagged velocity);
  // a dashpot -c_t v_t in parallel at the damping velocity; the sum capped
  // at mu f_n (dynamic Coulomb). While the pair slides the spring carries
  // the whole capped force and the dashpot none.
  Vec3 ft = h.tangential_spring;
  const double len = ft.norm();
  ft -= ft.dot(n) * n;
  const double plen = ft.norm();
  ft = plen > 0.0 ? Vec3(ft * (len / plen)) : Vec3::Zero();
  const Vec3 vt = relative_velocity - relative_velocity.dot(n) * n;
  const Vec3 vt_damp = damping_velocity - vn * n;
  Vec3 spring = ft - kt * dt * vt;
  Vec3 dashpot = -tangential_damping_coefficient(c, reduced_mass) * vt_damp;
  Vec3 trial = spring + dashpot;
  const double cap = friction * f_n;
  const double tl = trial.norm();
  if (tl > cap) {
    trial *= tl > 0.0 ? cap / tl : 0.0;
    spring = trial;
    dashpot.setZero();
  }
  const double u_old = kt > 0.0 ? len * len / (2.0 * kt) : 0.0;
  const double u_new = kt > 0.0 ? spring.squaredNorm() / (2.0 * kt) : 0.0;
  // Work done on the pair's bodies by the spring is spring . v_t dt; what
  // the spring did not store was dissipated by slip (>= 0 by construction).
  r.friction = -spring.dot(vt) * dt - (u_new - u_old);
  r.damping += -dashpot.dot(vt_damp) * dt;
  r.tangential_damping = dashpot;

  r.elastic_energy_change = e - e_old;
  r.plastic_step = r.yielded || h.cut_moved || h.cut_body >= 0;
  h.cut_moved = r.yielded;
  r.tangential = trial;
  r.spring_energy_change = u_new - u_old;
  r.force_b = f_n * n + trial;
  r.stored = e + u_new;
  h.tangential_spring = spring;
  h.plastic_volume += r.excess_volume;
  h.previous_volume = ve;
  h.previous_area = A;
  h.elastic_energy = e;
  h.touching = f_n > 0.0;
  return r;
}

}  // namespace ice
