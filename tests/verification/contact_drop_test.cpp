// Blocks dropped onto each other must come to rest stacked, and may not
// crush into each other by more than the work done on them can crush:
// hexagonal prisms (0.045 m thick, tilted) dropped 0.04-0.5 m onto a
// floor. While the crushing cut was kept between steps and only turned and
// moved (before session 5), it drifted out of parallel with the face it
// pressed on, the elastic overlap became a sliver, the capped force
// sigma_p A collapsed, and blocks sank into and through each other with
// four times the interpenetration that the crushing work could make
// (docs/theory.md, "Crushing").
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <unistd.h>

#include <filesystem>

#include "contact_support.hpp"
#include "ice/checkpoint.hpp"

using namespace ice;
using namespace ice::contact_test;

namespace {

constexpr double thickness = 0.045;

// A floor and `blocks` hexagonal prisms above it, tilted +-tilt in turn.
Model drop_model(int blocks, double tilt) {
  Model m = bare_model();
  m.switches.gravity = true;
  add_structure(m, ConvexPolyhedron::box(Vec3(-2, -2, -0.2), Vec3(2, 2, 0)), "floor", StructureType::wall);
  std::vector<Vec2> hex;
  for (int k = 0; k < 6; ++k) hex.push_back(0.1 * Vec2(std::cos(k * pi / 3), std::sin(k * pi / 3)));
  for (int k = 0; k < blocks; ++k) {
    const Mat3 R = Eigen::AngleAxisd(k % 2 ? -tilt : tilt, Vec3(1, 0.3 * k, 0).normalized()).toRotationMatrix();
    const ConvexPolyhedron prism = ConvexPolyhedron::prism(hex, -thickness / 2, thickness / 2);
    add_body(m, prism.transformed(R, Vec3(0.01 * k, 0, 0.06 + 0.09 * k)), m.ice_density, BodyKind::dynamic,
             BodyRole::ice);
  }
  finalize(m);
  m.dt = recommended_time_step(m);
  return m;
}

void check_stacked(const Model& m, const State& s) {
  std::vector<double> z;
  for (int i = 1; i < m.body_count(); ++i) z.push_back(s.position[i].z());
  std::sort(z.begin(), z.end());
  std::string heights;
  for (double zk : z) heights += " " + std::to_string(zk);
  INFO("resting heights [m]:" << heights);
  CHECK(z[0] > 0.4 * thickness);  // the lowest block still above the floor's surface
  for (std::size_t k = 1; k < z.size(); ++k) CHECK(z[k] - z[k - 1] > 0.5 * thickness);  // none sunk by over h / 2
}

bool same_vec(const Vec3& x, const Vec3& y) { return std::memcmp(x.data(), y.data(), sizeof(Vec3)) == 0; }
bool same_num(double x, double y) { return std::memcmp(&x, &y, sizeof(double)) == 0; }

// Two states of the same drop with the same bodies to the bit.
bool same_bodies(const Model& m, const State& x, const State& y) {
  bool same = true;
  for (int i = 0; i < m.body_count(); ++i)
    same = same && same_vec(x.position[i], y.position[i]) && same_vec(x.velocity[i], y.velocity[i]) &&
           same_vec(x.angular_velocity[i], y.angular_velocity[i]) &&
           std::memcmp(x.orientation[i].coeffs().data(), y.orientation[i].coeffs().data(), 4 * sizeof(double)) == 0;
  return same;
}

// Two runs of the same drop have the same bodies, pair histories and
// crushing work to the bit.
void check_same_bits(const Model& m, const State& x, const State& y) {
  CHECK(same_bodies(m, x, y));
  REQUIRE(x.contacts.size() == y.contacts.size());
  bool same_history = true;
  for (std::size_t k = 0; k < x.contacts.size(); ++k) {
    const ContactPair &p = x.contacts[k], &q = y.contacts[k];
    same_history = same_history && p.a == q.a && p.b == q.b && p.cut_body == q.cut_body &&
                   same_vec(p.cut_normal, q.cut_normal) && same_num(p.cut_offset, q.cut_offset) &&
                   same_vec(p.tangential_spring, q.tangential_spring) && same_num(p.plastic_volume, q.plastic_volume) &&
                   same_num(p.elastic_energy, q.elastic_energy);
  }
  CHECK(same_history);
  REQUIRE(x.contact_references.size() == y.contact_references.size());
  bool same_references = true;
  for (std::size_t k = 0; k < x.contact_references.size(); ++k) {
    const ContactReference &p = x.contact_references[k], &q = y.contact_references[k];
    same_references = same_references && p.steps_since_exact == q.steps_since_exact &&
                      same_num(p.volume, q.volume) && same_vec(p.area_moment, q.area_moment) &&
                      std::memcmp(p.rotation_moment.data(), q.rotation_moment.data(), 9 * sizeof(double)) == 0;
  }
  CHECK(same_references);
  CHECK(same_num(x.energy.contact_plastic, y.energy.contact_plastic));
}

}  // namespace

TEST_CASE("contact: dropped blocks come to rest stacked, not through each other", "[verification][contact]") {
  const Model m = drop_model(4, 0.15);
  State s = initial_state(m);
  Workspace w;
  for (int k = 0; k < 20000; ++k) step(m, s, w);  // about 1.9 s
  check_stacked(m, s);
}

TEST_CASE("contact: blocks crush into each other no further than the crushing work pays for",
          "[verification][contact]") {
  // Crushing a volume V at the cap sigma_p costs sigma_p V, so the bodies'
  // interpenetration at rest, sigma_p sum |A cap B|, cannot exceed the
  // crushing work the ledger booked (it is far less when blocks tip off
  // the corners they crushed).
  const Model m = drop_model(6, 0.3);
  State s = initial_state(m);
  Workspace w;
  for (int k = 0; k < 10000; ++k) step(m, s, w);  // about 0.94 s
  double interpenetration = 0.0;
  for (int i = 0; i < m.body_count(); ++i)
    for (int j = i + 1; j < m.body_count(); ++j) {
      const ConvexPolyhedron a = m.shape[i].transformed(s.orientation[i].toRotationMatrix(), s.position[i]);
      const ConvexPolyhedron b = m.shape[j].transformed(s.orientation[j].toRotationMatrix(), s.position[j]);
      interpenetration += intersect(a, b).volume;
    }
  const double sigma_p = contact_coefficients(m).plastic_limit;
  INFO("sigma_p x interpenetration " << sigma_p * interpenetration << " J, crushing work "
                                     << s.energy.contact_plastic << " J");
  CHECK(s.energy.contact_plastic > 1.0);  // the drop does crush
  CHECK(sigma_p * interpenetration <= s.energy.contact_plastic);
  check_stacked(m, s);
}

TEST_CASE("contact: the crushed-only witnesses change no bit of a drop", "[verification][contact]") {
  // Pairs that overlap only in crushed volume skip intersect_cut while
  // their witness holds (geometry.hpp). The same drop with every witness
  // forgotten before each step (as a restart forgets them once) must give
  // the same bits.
  const Model m = drop_model(6, 0.3);
  State with = initial_state(m), without = with;
  Workspace w_with, w_without;
  for (int k = 0; k < 4000; ++k) {
    step(m, with, w_with);
    for (ContactSlot& slot : w_without.contact.slot) slot.witness = CrushedOnlyWitness{};
    step(m, without, w_without);
  }
  INFO("steps of crushed-only pairs proved by a witness: " << w_with.contact.witnessed);
  CHECK(w_with.contact.witnessed > 100);
  CHECK(w_without.contact.witnessed == 0);
  check_same_bits(m, with, without);
}

TEST_CASE("contact: with overlaps updated between exact ones, a restart continues a drop bit for bit",
          "[verification][contact]") {
  // contact.overlap_refresh_steps = 4: the pairs' last exact overlaps are
  // part of the State, so a run resumed from a checkpoint taken where they
  // matter (the Workspace rebuilt) goes on as if never stopped; and the
  // blocks still end up stacked.
  Model m = drop_model(6, 0.3);
  m.contact.overlap_refresh_steps = 4;
  State straight = initial_state(m);
  Workspace w;
  for (int k = 0; k < 4000; ++k) step(m, straight, w);
  INFO("pair-steps with an updated overlap: " << w.contact.predicted << " of " << w.contact.clipped);
  CHECK(w.contact.predicted > 0);
  check_stacked(m, straight);

  // The checkpoint is taken at the first step from 1500 on at which the
  // references matter: the next step without them would differ.
  State first = initial_state(m);
  Workspace w_first;
  auto references_matter = [&](const State& s) {
    State with = s, without = s;
    without.contact_references.clear();
    Workspace w_with, w_without;  // (as a restart has)
    step(m, with, w_with);
    step(m, without, w_without);
    return !same_bodies(m, with, without);
  };
  int k = 0;
  for (; k < 1500; ++k) step(m, first, w_first);
  for (; k < 3000 && !references_matter(first); ++k) step(m, first, w_first);
  REQUIRE(k < 3000);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("ice_drop_" + std::to_string(getpid()) + ".ckpt.h5")).string();
  CheckpointInfo info;
  info.dt = m.dt;
  write_checkpoint(path, first, info);
  State resumed = read_checkpoint(path, m);
  std::filesystem::remove(path);
  Workspace w_resumed;
  for (; k < 4000; ++k) step(m, resumed, w_resumed);
  check_same_bits(m, straight, resumed);
}

TEST_CASE("contact: with overlaps updated between exact ones, a dropped stack comes to rest",
          "[verification][contact]") {
  // Six blocks dropped into a stack with contact.overlap_refresh_steps = 4
  // rest on the floor as with every overlap exact: from 0.94 s to 1.13 s
  // the floor carries their weight, and its force changes from step to step
  // by under 1 % of it (RMS). Exact, that change is 0.01 N on 64 N; with the
  // centroid only carried by the bodies between exact steps (no centre of
  // pressure shift, no rocking stiffness on 3 steps of 4) it was 9.4 N.
  Model m = drop_model(6, 0.3);
  m.contact.overlap_refresh_steps = 4;
  double weight = 0.0;
  for (int i = 1; i < m.body_count(); ++i) weight += m.mass[i] * m.gravity;
  State s = initial_state(m);
  Workspace w;
  for (int k = 0; k < 10000; ++k) step(m, s, w);
  const std::int64_t predicted_before = w.contact.predicted, clipped_before = w.contact.clipped;
  double last = s.structure_force[0].z(), sum = 0.0, sum_squared_change = 0.0;
  const int steps = 2000;
  for (int k = 0; k < steps; ++k) {
    step(m, s, w);
    const double force = s.structure_force[0].z();
    sum += force;
    sum_squared_change += (force - last) * (force - last);
    last = force;
  }
  const double mean = sum / steps, rms_change = std::sqrt(sum_squared_change / steps);
  INFO("weight " << weight << " N, mean floor force " << mean << " N, RMS step change " << rms_change
                 << " N; pair-steps updated " << w.contact.predicted - predicted_before << " of "
                 << w.contact.clipped - clipped_before);
  CHECK(w.contact.predicted - predicted_before > (w.contact.clipped - clipped_before) / 4);  // updates are made
  CHECK(-mean == Approx(weight).epsilon(0.01));  // (the force on the floor: down)
  CHECK(rms_change < 0.01 * weight);
  check_stacked(m, s);
}
