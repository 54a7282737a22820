// Determinism: the same model stepped with 1 and with 2 OpenMP threads gives
// bit-identical states (forces per interaction slot, gathered in a fixed
// order; no reductions on doubles in varying order).
#include <catch2/catch.hpp>
#include <cstring>
#include <omp.h>

#include "ice/step.hpp"
#include "ice/time_step.hpp"
#include "verification/lattice.hpp"

using namespace ice;

namespace {

State run(const Model& m, int threads, int steps) {
  omp_set_num_threads(threads);
  State s = initial_state(m);
  Workspace w;
  for (int k = 0; k < steps; ++k) step(m, s, w);
  return s;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

}  // namespace

TEST_CASE("1 and 2 threads give identical state bits", "[verification][determinism]") {
  const double h = 0.045, dx = 2 * h;
  Model m = test::bare_model(true, true, true);
  test::add_grid(m, 64, 40, dx, h, 930.0, -0.93 * h, 1);  // 2560 bodies: above the parallel threshold
  m.drive_velocity = Vec3(-0.05, 0.0, -0.2);
  finalize(m);
  m.dt = recommended_time_step(m);
  const int steps = 100;
  const State one = run(m, 1, steps);
  const State two = run(m, 2, steps);
  omp_set_num_threads(omp_get_num_procs());
  CHECK(same_bits(one.position, two.position));
  CHECK(same_bits(one.orientation, two.orientation));
  CHECK(same_bits(one.velocity, two.velocity));
  CHECK(same_bits(one.angular_velocity, two.angular_velocity));
  CHECK(same_bits(one.damage, two.damage));
  CHECK(std::memcmp(&one.energy, &two.energy, sizeof(EnergyLedger)) == 0);
  CHECK(one.broken_beams == two.broken_beams);
}
