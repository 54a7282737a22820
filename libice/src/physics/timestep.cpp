// Stable time step estimate (docs/theory.md, "Time step"). For each beam,
// the largest eigenfrequency of its 12 x 12 Timoshenko stiffness with the
// mass and rotary inertia of its two end bodies, each shared among the
// body's beams (mass / number of beams): by the element eigenvalue
// inequality (Irons) this bounds the largest frequency of the assembled
// lattice. With the beam's stiffness-proportional damping (beta) that mode
// has zeta = beta omega / 2, and the explicit scheme with lagged damping is
// stable for dt <= (2 / omega) (sqrt(1 + zeta^2) - zeta). The limit is the
// smallest over the beams (and the contact springs' limit once contact is
// on), without a safety factor.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "ice/contact.hpp"
#include "physics/stages.hpp"

namespace ice {

namespace {

using Mat12 = Eigen::Matrix<double, 12, 12>;

Mat12 local_stiffness(const Beam& beam) {
  const BeamSection& s = beam.section;
  const double E = beam.youngs_modulus, G = beam.shear_modulus, L = s.length;
  Mat12 K = Mat12::Zero();
  // DOFs: 0-2 u_a, 3-5 theta_a, 6-8 u_b, 9-11 theta_b (local axes).
  const double ka = E * s.area / L, kt = G * s.torsion_j / L;
  K(0, 0) = K(6, 6) = ka, K(0, 6) = K(6, 0) = -ka;
  K(3, 3) = K(9, 9) = kt, K(3, 9) = K(9, 3) = -kt;
  auto plane = [&](double I, int w_a, int t_a, int w_b, int t_b, double sgn) {
    const double phi = 12.0 * E * I / (s.kappa * G * s.area * L * L);
    const double c = E * I / (L * L * L * (1.0 + phi));
    const int idx[4] = {w_a, t_a, w_b, t_b};
    const double k[4][4] = {{12, sgn * 6 * L, -12, sgn * 6 * L},
                            {sgn * 6 * L, (4 + phi) * L * L, -sgn * 6 * L, (2 - phi) * L * L},
                            {-12, -sgn * 6 * L, 12, -sgn * 6 * L},
                            {sgn * 6 * L, (2 - phi) * L * L, -sgn * 6 * L, (4 + phi) * L * L}};
    for (int r = 0; r < 4; ++r)
      for (int q = 0; q < 4; ++q) K(idx[r], idx[q]) += c * k[r][q];
  };
  plane(s.i_out, 2, 4, 8, 10, -1.0);  // w along e3, rotation about e2 (theta_2 = -dw/dx)
  plane(s.i_in, 1, 5, 7, 11, +1.0);   // v along e2, rotation about e3 (theta_3 = dv/dx)
  return K;
}

// Square root of a symmetric positive semi-definite 3 x 3 matrix.
Mat3 sqrt_spd(const Mat3& A) {
  Eigen::SelfAdjointEigenSolver<Mat3> es(A);
  return es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal() * es.eigenvectors().transpose();
}

}  // namespace

double stable_time_step(const Model& m) {
  const int nb = m.beam_count();
  double limit = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(min : limit)
  for (int k = 0; k < nb; ++k) {
    const Beam& beam = m.beams[k];
    const Mat3& F = beam.frame;
    Mat12 S = Mat12::Zero();  // (M_e)^(-1/2), block diagonal
    const int ends[2] = {beam.a, beam.b};
    for (int e = 0; e < 2; ++e) {
      const int i = ends[e];
      const double share = m.body_beam_start[i + 1] - m.body_beam_start[i];
      S.block<3, 3>(6 * e, 6 * e) = std::sqrt(m.inv_mass[i] * share) * Mat3::Identity();
      S.block<3, 3>(6 * e + 3, 6 * e + 3) = sqrt_spd(share * F.transpose() * m.inv_inertia[i] * F);
    }
    const Mat12 A = S * local_stiffness(beam) * S;
    Eigen::SelfAdjointEigenSolver<Mat12> es(A, Eigen::EigenvaluesOnly);
    const double lambda = es.eigenvalues().maxCoeff();
    if (!(lambda > 0.0)) continue;
    const double omega = std::sqrt(lambda);
    const double zeta = 0.5 * m.beam_coef[k].damping_time * omega;
    limit = std::min(limit, 2.0 / omega * (std::sqrt(1.0 + zeta * zeta) - zeta));
  }
#if ICE_HAVE_CONTACT
  if (m.switches.contact) limit = std::min(limit, contact_time_step_limit(m));
#endif
  return limit;
}

}  // namespace ice
