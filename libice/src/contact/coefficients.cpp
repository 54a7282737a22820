// Contact coefficients: every zero in ContactParams replaced by its documented
// rule (docs/theory.md, "Contact").
#include <cmath>

#include "contact/contact.hpp"

namespace ice {

ContactCoefficients contact_coefficients(const Model& m) {
  const ContactParams& p = m.contact;
  ContactCoefficients c;
  c.contact_length = p.contact_length > 0.0 ? p.contact_length : m.ice_thickness;
  if (p.normal_stiffness > 0.0) {
    c.normal_stiffness = p.normal_stiffness;
  } else {
    if (!(c.contact_length > 0.0)) throw Error("contact: contact_length and ice thickness are both zero; cannot derive k_n");
    c.normal_stiffness = m.beam_material.youngs_modulus / c.contact_length;
  }
  c.damping_ratio = p.damping_ratio;
  c.normal_damping = p.normal_damping;
  c.plastic_limit = p.plastic_limit;
  if (p.tangential_stiffness > 0.0) {
    c.tangential_stiffness = p.tangential_stiffness;
  } else {
    // Mindlin's tangential/normal stiffness ratio 2(1-nu)/(2-nu) applied to
    // the normal stiffness of a contact of area h_c^2.
    const double nu = m.beam_material.poisson_ratio;
    c.tangential_stiffness = c.normal_stiffness * c.contact_length * c.contact_length * 2.0 * (1.0 - nu) / (2.0 - nu);
  }
  c.tangential_damping = p.tangential_damping;
  c.friction_ice_ice = p.friction_ice_ice;
  c.friction_ice_structure = p.friction_ice_structure;
  if (p.skin > 0.0) {
    c.skin = p.skin;
  } else {
    // 0.2 x mean bounding radius of the ice elements (of all moving bodies
    // when there is no ice, of all bodies when nothing moves).
    double sum = 0.0;
    int n = 0;
    for (int pass = 0; pass < 3 && n == 0; ++pass)
      for (int i = 0; i < m.body_count(); ++i) {
        const bool take = pass == 0 ? m.role[i] == BodyRole::ice && m.kind[i] != BodyKind::fixed
                          : pass == 1 ? m.kind[i] != BodyKind::fixed
                                      : true;
        if (take && i < static_cast<int>(m.radius.size())) {
          sum += m.radius[i];
          ++n;
        }
      }
    c.skin = n > 0 ? 0.2 * sum / n : 0.0;
  }
  if (c.normal_stiffness < 0 || c.damping_ratio < 0 || c.plastic_limit <= 0 || c.tangential_stiffness < 0 ||
      c.friction_ice_ice < 0 || c.friction_ice_structure < 0 || c.normal_damping < 0 || c.skin < 0 ||
      c.tangential_damping < 0)
    throw Error("contact: negative parameter (or plastic_limit <= 0) in contact parameters");
  return c;
}

double pair_reduced_mass(const Model& m, int a, int b) {
  auto inverse_mass = [&](int i) { return m.kind[i] != BodyKind::fixed && m.mass[i] > 0.0 ? 1.0 / m.mass[i] : 0.0; };
  const double inv = inverse_mass(a) + inverse_mass(b);
  return inv > 0.0 ? 1.0 / inv : 0.0;
}

double normal_damping_coefficient(const ContactCoefficients& c, double area, double reduced_mass) {
  return c.normal_damping > 0.0 ? c.normal_damping * area
                                : 2.0 * c.damping_ratio * std::sqrt(c.normal_stiffness * area * reduced_mass);
}

double tangential_damping_coefficient(const ContactCoefficients& c, double reduced_mass) {
  return c.tangential_damping > 0.0 ? c.tangential_damping
                                    : 2.0 * c.damping_ratio * std::sqrt(c.tangential_stiffness * reduced_mass);
}

double pair_friction(const Model& m, const ContactCoefficients& c, int a, int b) {
  const bool structure = m.role[a] == BodyRole::structure || m.role[b] == BodyRole::structure;
  return structure ? c.friction_ice_structure : c.friction_ice_ice;
}

}  // namespace ice
