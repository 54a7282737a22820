// The 6 x 6 system of one body in contact damping (damping.cpp):
// D = M + dt/2 sum_c c_c g_c g_c^T, symmetric positive definite, solved by
// Cholesky in plain scalar loops over local arrays of fixed size. The
// operations and their order are then the same wherever D and the stack
// lie. Eigen's LLT is not: its variable-size blocks switch from scalar to
// vector code at an aligned address, and once the compiler fuses the scalar
// code's multiply-adds the two round differently, so its result moved by an
// ulp with the size of the caller's stack frame (the bits then differed
// between builds and, with a dynamic schedule, between thread counts).
#pragma once
#include <cmath>

namespace ice {

// The lower half of D, row by row: entry (i, j), j <= i, at i (i + 1) / 2 + j.
struct BodyDamping {
  double lower[21];
  double& at(int i, int j) { return lower[i * (i + 1) / 2 + j]; }
  double at(int i, int j) const { return lower[i * (i + 1) / 2 + j]; }
  void set_zero() {
    for (double& x : lower) x = 0.0;
  }
  // D += weight g g^T
  void add_outer(const double g[6], double weight) {
    for (int i = 0; i < 6; ++i)
      for (int j = 0; j <= i; ++j) at(i, j) += weight * g[i] * g[j];
  }
};

// x = D^-1 b (D positive definite; otherwise the result is not finite).
inline void solve_body_damping(const BodyDamping& d, const double b[6], double x[6]) {
  double l[6][6];
  for (int j = 0; j < 6; ++j) {
    double diag = d.at(j, j);
    for (int k = 0; k < j; ++k) diag -= l[j][k] * l[j][k];
    l[j][j] = std::sqrt(diag);
    for (int i = j + 1; i < 6; ++i) {
      double s = d.at(i, j);
      for (int k = 0; k < j; ++k) s -= l[i][k] * l[j][k];
      l[i][j] = s / l[j][j];
    }
  }
  double y[6];
  for (int i = 0; i < 6; ++i) {
    double s = b[i];
    for (int k = 0; k < i; ++k) s -= l[i][k] * y[k];
    y[i] = s / l[i][i];
  }
  for (int i = 5; i >= 0; --i) {
    double s = y[i];
    for (int k = i + 1; k < 6; ++k) s -= l[k][i] * x[k];
    x[i] = s / l[i][i];
  }
}

}  // namespace ice
