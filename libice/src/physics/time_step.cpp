// Stable time step estimate (docs/theory.md, "Time step"). The beam
// lattice is assembled (every beam's 12 x 12 Timoshenko stiffness, the
// bodies' masses and rotary inertias) and the Lanczos method finds the top
// eigenvalues of M^(-1/2) K M^(-1/2) (omega^2) and of M^(-1/2) C M^(-1/2)
// (c, the damping rate; C = sum of beta_k K_k, the beams' stiffness-
// proportional damping). A mode with frequency w_i and damping rate c_i is
// stable in the explicit scheme for dt <= 2 / (sqrt(w_i^2 + c_i^2/4) + c_i/2)
// (= (2/w)(sqrt(1 + zeta^2) - zeta), zeta = c/(2w)), which falls with both, so
// dt = 2 / (sqrt(omega^2 + c^2/4) + c/2) bounds every mode. The limit is
// that, and the contact springs' limit once contact is on, without a safety
// factor. (An earlier estimate took the largest single-beam eigenvalue with
// each body's mass shared among its beams: safe by Irons' inequality, but
// 2.3x below the measured limit of the paper's sheet.)
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Eigenvalues>

#include "ice/contact.hpp"
#include "ice/time_step.hpp"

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

namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Vec12 = Eigen::Matrix<double, 12, 1>;

// Largest eigenvalue of a symmetric operator by the Lanczos method from a
// fixed random start (no reorthogonalisation: only the top Ritz value is
// wanted, and it converges long before orthogonality is lost). Ritz values
// are lower bounds that rise towards the eigenvalue; stops when the top one
// moves less than 1e-9 relative over five steps (checked every five).
template <class Apply>
double top_eigenvalue(int n, Apply&& apply, int max_iterations, int& iterations) {
  std::vector<Vec6> q(n), q_prev(n, Vec6::Zero()), w(n);
  std::mt19937_64 rng(12345);  // fixed seed: the same estimate always
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& v : q)
    for (int c = 0; c < 6; ++c) v[c] = u(rng);
  auto dot = [n](const std::vector<Vec6>& a, const std::vector<Vec6>& b) {
    double d = 0.0;
    for (int i = 0; i < n; ++i) d += a[i].dot(b[i]);
    return d;
  };
  const double q0 = std::sqrt(dot(q, q));
  for (auto& v : q) v /= q0;
  std::vector<double> alpha, beta;
  double top = 0.0, previous = 0.0;
  for (int it = 1; it <= max_iterations; ++it) {
    apply(q, w);
    const double a = dot(q, w);
    alpha.push_back(a);
    const double b_prev = beta.empty() ? 0.0 : beta.back();
    for (int i = 0; i < n; ++i) w[i] -= a * q[i] + b_prev * q_prev[i];
    const double b = std::sqrt(dot(w, w));
    iterations = it;
    const bool exhausted = !(b > 1e-14 * std::abs(a));  // invariant subspace: the Ritz values are exact
    if (it % 5 == 0 || exhausted || it == max_iterations) {
      Eigen::MatrixXd T = Eigen::MatrixXd::Zero(it, it);
      for (int k = 0; k < it; ++k) {
        T(k, k) = alpha[k];
        if (k + 1 < it) T(k, k + 1) = T(k + 1, k) = beta[k];
      }
      top = std::max(top, Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(T, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff());
      if (exhausted || (previous > 0.0 && top - previous <= 1e-9 * top)) break;
      previous = top;
    }
    beta.push_back(b);
    std::swap(q_prev, q);
    for (int i = 0; i < n; ++i) q[i] = w[i] / b;
  }
  return top;
}

}  // namespace

LatticeSpectrum lattice_spectrum(const Model& m, int max_iterations) {
  LatticeSpectrum r;
  const int n = m.body_count(), nb = m.beam_count();
  if (nb == 0) return r;
  // S = M^(-1/2) per body (world = body frame at t = 0); 0 for driven and fixed.
  std::vector<Mat3> s_rot(n);
  std::vector<double> s_lin(n);
  for (int i = 0; i < n; ++i) {
    s_lin[i] = std::sqrt(m.inv_mass[i]);
    s_rot[i] = sqrt_spd(m.inv_inertia[i]);
  }
  std::vector<Mat12> K(nb);
  for (int k = 0; k < nb; ++k) K[k] = local_stiffness(m.beams[k]);
  // y = S (sum_k weight_k K_k) S x, each K_k in its beam's frame.
  auto operator_of = [&](bool damping) {
    return [&, damping](const std::vector<Vec6>& x, std::vector<Vec6>& y) {
      for (auto& v : y) v.setZero();
      for (int k = 0; k < nb; ++k) {
        const Mat3& F = m.beams[k].frame;
        const int ends[2] = {m.beams[k].a, m.beams[k].b};
        Vec12 d;
        for (int e = 0; e < 2; ++e) {
          d.segment<3>(6 * e) = F.transpose() * (s_lin[ends[e]] * x[ends[e]].head<3>());
          d.segment<3>(6 * e + 3) = F.transpose() * (s_rot[ends[e]] * x[ends[e]].tail<3>());
        }
        Vec12 f = K[k] * d;
        if (damping) f *= m.beam_coef[k].damping_time;
        for (int e = 0; e < 2; ++e) {
          y[ends[e]].head<3>() += s_lin[ends[e]] * (F * f.segment<3>(6 * e));
          y[ends[e]].tail<3>() += s_rot[ends[e]] * (F * f.segment<3>(6 * e + 3));
        }
      }
    };
  };
  int it_k = 0, it_c = 0;
  r.omega = std::sqrt(std::max(0.0, top_eigenvalue(n, operator_of(false), max_iterations, it_k)));
  r.damping = std::max(0.0, top_eigenvalue(n, operator_of(true), max_iterations, it_c));
  r.iterations = std::max(it_k, it_c);
  return r;
}

double LatticeSpectrum::time_step_limit() const {
  if (!(omega > 0.0)) return std::numeric_limits<double>::infinity();
  return 2.0 / (std::sqrt(omega * omega + 0.25 * damping * damping) + 0.5 * damping);
}

double stable_time_step(const Model& m) {
  double limit = lattice_spectrum(m).time_step_limit();
  if (m.switches.contact) limit = std::min(limit, contact_time_step_limit(m));
  return limit;
}

double contact_time_step_limit(const Model& m) {
  if (!m.switches.contact) return std::numeric_limits<double>::infinity();
  const ContactCoefficients c = contact_coefficients(m);
  // Per moving body: the stiffest its contacts can be is a full face pressed
  // flat on each side (k_n x largest face area, top and bottom) or the
  // tangential springs on both. By Gershgorin's theorem on M^-1 K the
  // stack's top eigenvalue is below 2 x (the body's contact stiffness) / m,
  // whatever its partners' masses: omega^2 <= 4 k / m, the limit of a long
  // chain of flat contacts. Central-difference limit 2 / omega. The normal
  // dashpots are taken at the mid-step velocity (contact/damping.cpp) and
  // do not shorten it; the tangential ones, at a lagged estimate, shorten
  // the tangential limit by sqrt(1 + zeta^2) - zeta.
  double omega2_normal = 0.0, omega2_tangential = 0.0;
  for (int i = 0; i < m.body_count(); ++i) {
    if (!(m.inv_mass[i] > 0.0)) continue;
    const ConvexPolyhedron& p = m.shape[i];
    double amax = 0.0;
    for (const auto& f : p.faces) {
      Vec3 s = Vec3::Zero();
      for (std::size_t k = 0; k < f.size(); ++k) s += p.vertices[f[k]].cross(p.vertices[f[(k + 1) % f.size()]]);
      amax = std::max(amax, 0.5 * s.norm());
    }
    omega2_normal = std::max(omega2_normal, 4.0 * c.normal_stiffness * amax * m.inv_mass[i]);
    omega2_tangential = std::max(omega2_tangential, 4.0 * c.tangential_stiffness * m.inv_mass[i]);
  }
  const double inf = std::numeric_limits<double>::infinity();
  const double zeta = c.tangential_damping > 0.0 ? 0.0 : c.damping_ratio;  // fixed c_t: no per-pair ratio
  const double normal = omega2_normal > 0.0 ? 2.0 / std::sqrt(omega2_normal) : inf;
  const double tangential =
      omega2_tangential > 0.0 ? 2.0 / std::sqrt(omega2_tangential) * (std::sqrt(1.0 + zeta * zeta) - zeta) : inf;
  return std::min(normal, tangential);
}

}  // namespace ice
