// The stable time step of a 1-D stack of n blocks on a fixed floor under the
// leapfrog with contact dashpots taken in different ways: the table in
// docs/theory.md ("Contact damping at the step's time level"). The
// validation case's numbers: a hexagonal block (circumradius 0.1 m,
// h = 0.045 m) of m = 1.087 kg, contact spring k = k_n A = 4.04e7 N/m,
// damping ratio 0.75 per pair with the pair's reduced mass. For each dt the
// spectral radius of the step's amplification matrix (state: x(t),
// u(t - dt/2)) is computed; the largest dt with radius <= 1 is printed.
//   g++ -O2 -I/usr/include/eigen3 docs/analysis/chain_stability.cpp -o chain && ./chain
#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

using Eigen::MatrixXd;

enum Scheme { lagged, per_pair, exact, sweeps };

// Largest stable dt [s] for n blocks (sweeps: the number of block-Jacobi sweeps).
double limit(int n, Scheme scheme, int sweep_count = 1) {
  const double m = 1.087, k = 4.04e7, zeta = 0.75;
  double stable = 0.0;
  for (double dt = 2e-5; dt < 4e-4; dt += 1e-6) {
    MatrixXd K = MatrixXd::Zero(n, n), C = MatrixXd::Zero(n, n);
    for (int c = 0; c < n; ++c) {  // contact c: block c on block c - 1 (c = 0: on the floor)
      const double mr = c == 0 ? m : m / 2, cc0 = 2 * zeta * std::sqrt(k * mr);
      const double cc = scheme == per_pair ? cc0 / (1 + cc0 * dt / (2 * mr)) : cc0;
      K(c, c) += k, C(c, c) += cc;
      if (c > 0) {
        K(c - 1, c - 1) += k, K(c - 1, c) -= k, K(c, c - 1) -= k;
        C(c - 1, c - 1) += cc, C(c - 1, c) -= cc, C(c, c - 1) -= cc;
      }
    }
    const MatrixXd I = MatrixXd::Identity(n, n);
    // u(t + dt/2) = Px x + Pv u(t - dt/2)
    MatrixXd Px, Pv;
    if (scheme == exact) {  // (M + dt/2 C) u+ = (M - dt/2 C) u- - dt K x
      const MatrixXd Minv = (m * I + dt / 2 * C).inverse();
      Px = -dt * Minv * K, Pv = Minv * (m * I - dt / 2 * C);
    } else if (scheme == sweeps) {  // u_mid by block-Jacobi sweeps from u-, then the force at u_mid
      const MatrixXd Cd = C.diagonal().asDiagonal();
      const MatrixXd Dinv = (m * I + dt / 2 * Cd).inverse();
      MatrixXd Bx = MatrixXd::Zero(n, n), Bv = I;  // u_mid = Bx x + Bv u-
      for (int s = 0; s < sweep_count; ++s) {
        const MatrixXd nBx = Dinv * (-dt / 2 * K + dt / 2 * (Cd - C) * Bx);
        const MatrixXd nBv = Dinv * (m * I + dt / 2 * (Cd - C) * Bv);
        Bx = nBx, Bv = nBv;
      }
      Px = -dt / m * (K + C * Bx), Pv = I - dt / m * C * Bv;
    } else {  // the force at u-
      Px = -dt / m * K, Pv = I - dt / m * C;
    }
    MatrixXd A(2 * n, 2 * n);
    A << I + dt * Px, dt * Pv, Px, Pv;
    if (A.eigenvalues().cwiseAbs().maxCoeff() <= 1 + 1e-9) stable = dt;
    else break;
  }
  return stable;
}

int main() {
  const int ns[] = {1, 2, 3, 4, 6, 8};
  struct Row { const char* name; Scheme s; int sweeps; } rows[] = {
      {"lagged u-", lagged, 0}, {"exact u_mid", exact, 0}, {"one sweep", sweeps, 1},
      {"two sweeps", sweeps, 2}, {"per pair c/(1 + c dt/2m_r)", per_pair, 0}};
  std::printf("%-28s", "dashpots at \\ n =");
  for (int n : ns) std::printf(" %8d", n);
  std::printf("\n");
  for (const Row& r : rows) {
    std::printf("%-28s", r.name);
    for (int n : ns) std::printf(" %8.2e", limit(n, r.s, r.sweeps));
    std::printf("\n");
  }
}
