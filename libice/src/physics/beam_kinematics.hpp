// Co-rotational kinematics and forces of one beam (docs/theory.md, "Beams"),
// shared by the beam stage (intact beams) and the cohesive stage (failed
// beams, same law scaled by 1 - D).
#pragma once
#include <cmath>

#include "ice/model.hpp"
#include "ice/state.hpp"
#include "ice/workspace.hpp"

namespace ice {

// Generalised deformation of a beam in its element frame: axial extension,
// node rotations relative to the frame (local components), and their rates.
struct BeamDeformation {
  Mat3 E;            // element frame, columns e1 (chord), e2, e3
  double length;     // current chord length
  double u, u_dot;   // extension and its rate
  Vec3 theta_a, theta_b, theta_a_dot, theta_b_dot;
};

// Generalised forces conjugate to the deformation: N (tension positive) and
// the local moments g_a, g_b (dU/dtheta).
struct BeamGeneralisedForce {
  double N = 0.0;
  Vec3 g_a = Vec3::Zero(), g_b = Vec3::Zero();
};

// Rotation vector of a rotation matrix close to the identity (exact log).
inline Vec3 rotation_vector(const Mat3& R) {
  const Vec3 s(0.5 * (R(2, 1) - R(1, 2)), 0.5 * (R(0, 2) - R(2, 0)), 0.5 * (R(1, 0) - R(0, 1)));
  const double sn = s.norm();
  const double c = 0.5 * (R.trace() - 1.0);
  if (sn < 1e-12) return s;  // angle/sin(angle) = 1 to machine precision
  if (sn < 1e-3 && c > 0.0) {
    // angle / sin(angle) = asin(x)/x by its series in x^2 (beams of an intact
    // sheet turn by far less than 1e-3 rad): the next term, 35 x^8/1152, is
    // below 1e-25 here, and it saves the atan2.
    const double x2 = sn * sn;
    return (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0)))) * s;
  }
  return (std::atan2(sn, c) / sn) * s;
}

inline BeamDeformation beam_deformation(const BeamCoefficients& c, const Mat3& Ra, const Mat3& Rb, const Vec3& xa,
                                        const Vec3& xb, const Vec3& va, const Vec3& vb, const Vec3& wa,
                                        const Vec3& wb) {
  BeamDeformation d;
  const Mat3 Na = Ra * c.frame0;  // node triads
  const Mat3 Nb = Rb * c.frame0;
  const Vec3 chord = xb - xa;
  d.length = chord.norm();
  const Vec3 e1 = chord / d.length;
  // Mean of the nodes' second axes fixes the twist of the frame
  // (Crisfield-type frame: follows both nodes, not the chord alone).
  const Vec3 r2 = Na.col(1) + Nb.col(1);
  const Vec3 e3 = e1.cross(r2).normalized();
  const Vec3 e2 = e3.cross(e1);
  d.E.col(0) = e1;
  d.E.col(1) = e2;
  d.E.col(2) = e3;
  d.u = d.length - c.rest_length;
  d.theta_a = rotation_vector(d.E.transpose() * Na);
  d.theta_b = rotation_vector(d.E.transpose() * Nb);
  // Rates: frame angular velocity = chord rotation rate (about e2, e3) and
  // the mean twist rate of the nodes (about e1).
  const Vec3 dv = d.E.transpose() * (vb - va);
  const Vec3 wal = d.E.transpose() * wa, wbl = d.E.transpose() * wb;
  const Vec3 frame_rate(0.5 * (wal.x() + wbl.x()), -dv.z() / d.length, dv.y() / d.length);
  d.u_dot = dv.x();
  d.theta_a_dot = wal - frame_rate;
  d.theta_b_dot = wbl - frame_rate;
  return d;
}

// K applied to a generalised displacement (u, theta_a, theta_b).
inline BeamGeneralisedForce beam_stiffness_times(const BeamCoefficients& c, double u, const Vec3& ta, const Vec3& tb) {
  BeamGeneralisedForce g;
  g.N = c.axial * u;
  const double T = c.torsion * (ta.x() - tb.x());
  g.g_a.x() = T;
  g.g_b.x() = -T;
  g.g_a.y() = c.bend_out1 * ta.y() + c.bend_out2 * tb.y();
  g.g_b.y() = c.bend_out2 * ta.y() + c.bend_out1 * tb.y();
  g.g_a.z() = c.bend_in1 * ta.z() + c.bend_in2 * tb.z();
  g.g_b.z() = c.bend_in2 * ta.z() + c.bend_in1 * tb.z();
  return g;
}

// Elastic energy 1/2 d^T K d.
inline double beam_energy_of(const BeamCoefficients& c, const BeamDeformation& d) {
  const BeamGeneralisedForce g = beam_stiffness_times(c, d.u, d.theta_a, d.theta_b);
  return 0.5 * (g.N * d.u + g.g_a.dot(d.theta_a) + g.g_b.dot(d.theta_b));
}

// Body forces and torques of generalised forces g: the exact gradient of
// U(d) to first order in the deformation. Returns force on b (a gets the
// opposite), torques on a and b.
struct BeamBodyForces {
  Vec3 force_b, torque_a, torque_b;
};
inline BeamBodyForces beam_body_forces(const BeamDeformation& d, const BeamGeneralisedForce& g) {
  BeamBodyForces f;
  const Vec3 Ga = d.E * g.g_a, Gb = d.E * g.g_b;
  const Vec3 e1 = d.E.col(0);
  f.force_b = -g.N * e1 + (Ga + Gb).cross(e1) / d.length;
  f.torque_a = -Ga;
  f.torque_b = -Gb;
  return f;
}

// End-section stresses of generalised forces (failure check).
inline void beam_section_stresses(const BeamCoefficients& c, const BeamDeformation& d, const BeamGeneralisedForce& g,
                                  SectionStress& end_a, SectionStress& end_b) {
  const double sigma_n = g.N / c.area;
  const double shear_force = std::hypot(g.g_a.y() + g.g_b.y(), g.g_a.z() + g.g_b.z()) / d.length;
  const double tau = shear_force / c.area + std::abs(g.g_a.x()) / c.torsion_modulus;
  end_a.normal = sigma_n + std::abs(g.g_a.y()) / c.modulus_out + std::abs(g.g_a.z()) / c.modulus_in;
  end_b.normal = sigma_n + std::abs(g.g_b.y()) / c.modulus_out + std::abs(g.g_b.z()) / c.modulus_in;
  end_a.shear = end_b.shear = tau;
}

}  // namespace ice
