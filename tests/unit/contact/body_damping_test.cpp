// The 6 x 6 solve of contact damping (src/contact/body_damping.hpp): it
// solves the system, and its bits do not depend on where the stack lies.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstring>
#include <random>

#include "contact/body_damping.hpp"

using namespace ice;

namespace {

// D = A A^T + a body's masses on the diagonal, lower half, and b = D x_true.
struct System {
  BodyDamping d;
  double x_true[6], b[6];
};

System random_system(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double a[6][6], full[6][6];
  for (auto& row : a)
    for (double& x : row) x = u(rng);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      full[i][j] = i == j ? (i < 3 ? 2.5 : 0.04) : 0.0;  // mass [kg], inertia [kg m^2]
      for (int k = 0; k < 6; ++k) full[i][j] += 0.3 * a[i][k] * a[j][k];
    }
  System s;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j <= i; ++j) s.d.at(i, j) = full[i][j];
  for (double& x : s.x_true) x = u(rng);
  for (int i = 0; i < 6; ++i) {
    s.b[i] = 0.0;
    for (int j = 0; j < 6; ++j) s.b[i] += full[i][j] * s.x_true[j];
  }
  return s;
}

[[gnu::noinline]] void solve_in_own_frame(const System& s, double x[6]) { solve_body_damping(s.d, s.b, x); }

// The solve with its frame `shift` bytes further down the stack.
[[gnu::noinline]] void solve_shifted(int shift, const System& s, double x[6]) {
  volatile char* pad = static_cast<char*>(__builtin_alloca(shift + 1));
  pad[0] = 0;
  solve_in_own_frame(s, x);
}

}  // namespace

TEST_CASE("body damping: the Cholesky solve recovers x from D x", "[contact][damping]") {
  std::mt19937 rng(7);
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    const System s = random_system(rng);
    double x[6];
    solve_body_damping(s.d, s.b, x);
    for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(x[i] - s.x_true[i]));
  }
  // (x_true is of order 1: a backward-stable solve errs by about cond(D) x 1e-16)
  CHECK(worst < 1e-11);
}

TEST_CASE("body damping: the same bits at any stack position", "[contact][damping]") {
  std::mt19937 rng(11);
  int differing = 0;
  for (int n = 0; n < 500; ++n) {
    const System s = random_system(rng);
    double first[6];
    solve_shifted(0, s, first);
    for (int shift = 8; shift <= 120; shift += 8) {
      double x[6];
      solve_shifted(shift, s, x);
      differing += std::memcmp(x, first, sizeof x) != 0;
    }
  }
  CHECK(differing == 0);
}
