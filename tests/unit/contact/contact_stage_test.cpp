// Broad phase + narrow phase + gather on small hand-built scenes: the pairs
// found equal a brute-force search, forces balance, structure loads are the
// reaction of the ice, bonded pairs do not contact, results do not depend
// on the thread count, overlaps between exact ones follow the motion.
#include <catch2/catch.hpp>
#include <omp.h>

#include <random>
#include <set>

#include "scene.hpp"

using namespace ice;
using ice::test::put_body;
using ice::test::size_workspace;

namespace {

Mat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Quat q(g(rng), g(rng), g(rng), g(rng));
  q.normalize();
  return q.toRotationMatrix();
}

// n random rotated boxes (sizes 0.1 - 0.3 m) and one big fixed plate below.
void random_pile(Model& m, State& s, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double L = 0.25 * std::cbrt(double(n));
  for (int i = 0; i < n; ++i) {
    const Vec3 half(0.05 + 0.1 * u(rng), 0.05 + 0.1 * u(rng), 0.02 + 0.05 * u(rng));
    const ConvexPolyhedron b = ConvexPolyhedron::box(-half, half);
    put_body(m, s, b.transformed(random_rotation(rng), Vec3(L * u(rng), L * u(rng), 0.1 + L * u(rng))), 930.0,
             BodyKind::dynamic, BodyRole::ice);
  }
  m.structures.push_back(Structure{"plate", StructureType::wall, {}, 1.0});
  const int p = put_body(m, s, ConvexPolyhedron::box(Vec3(-1, -1, -0.5), Vec3(L + 1, L + 1, 0.12)), 0.0,
                         BodyKind::fixed, BodyRole::structure, 0);
  m.structures[0].bodies.push_back(p);
  m.dt = 1e-5;
}

std::set<std::pair<int, int>> brute_force_touching(const Model& m, const State& s) {
  std::vector<ConvexPolyhedron> world;
  for (int i = 0; i < m.body_count(); ++i)
    world.push_back(m.shape[i].transformed(s.orientation[i].toRotationMatrix(), s.position[i]));
  std::set<std::pair<int, int>> out;
  for (int a = 0; a < m.body_count(); ++a)
    for (int b = a + 1; b < m.body_count(); ++b) {
      if (m.kind[a] == BodyKind::fixed && m.kind[b] == BodyKind::fixed) continue;
      const Overlap o = intersect(world[a], world[b]);
      if (!o.empty() && o.area > 0.0) out.insert({a, b});
    }
  return out;
}

std::set<std::pair<int, int>> found(const State& s) {
  std::set<std::pair<int, int>> out;
  for (const auto& p : s.contacts) out.insert({p.a, p.b});
  return out;
}

}  // namespace

TEST_CASE("broad + narrow phase find exactly the overlapping pairs, across skin rebuilds") {
  Model m;
  State s;
  random_pile(m, s, 300, 7);
  Workspace w;
  size_workspace(m, w);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  for (int i = 0; i < m.body_count(); ++i)
    if (m.kind[i] == BodyKind::dynamic) {
      s.velocity[i] = 0.5 * Vec3(g(rng), g(rng), g(rng));
      s.angular_velocity[i] = 2.0 * Vec3(g(rng), g(rng), g(rng));
    }
  const double dt = 2e-3;
  std::int64_t rebuilds_before = 0;
  for (int stepno = 0; stepno < 25; ++stepno) {
    broad_phase(m, s, w);
    contact_pipeline(m, s, w);
    const auto expected = brute_force_touching(m, s);
    REQUIRE(expected.size() > 20);
    CHECK(found(s) == expected);
    // Move the bodies kinematically (no forces): translation and rotation.
    for (int i = 0; i < m.body_count(); ++i) {
      if (m.kind[i] != BodyKind::dynamic) continue;
      s.position[i] += dt * s.velocity[i];
      const Vec3 th = dt * s.angular_velocity[i];
      s.orientation[i] = (Quat(Eigen::AngleAxisd(th.norm(), th.normalized())) * s.orientation[i]).normalized();
    }
    if (stepno == 0) rebuilds_before = w.contact.rebuilds;
  }
  // The skin did its work: fewer rebuilds than steps, but more than one.
  CHECK(w.contact.rebuilds > rebuilds_before);
  CHECK(w.contact.rebuilds < 25);
}

TEST_CASE("contact forces balance; the structure load is the reaction of the ice") {
  Model m;
  State s;
  random_pile(m, s, 120, 11);
  Workspace w;
  size_workspace(m, w);
  for (int i = 0; i < m.body_count(); ++i)
    if (m.kind[i] == BodyKind::dynamic) s.velocity[i] = Vec3(0.01 * i, -0.02, 0.003 * (i % 7));
  // Two steps so the tangential springs and viscous parts are non-zero.
  for (int k = 0; k < 2; ++k) {
    if (k > 0)
      for (int i = 0; i < m.body_count(); ++i) s.position[i] += m.dt * s.velocity[i];
    broad_phase(m, s, w);
    contact_pipeline(m, s, w);
  }
  size_workspace(m, w);
  gather_contacts(m, s, w);
  Vec3 f = Vec3::Zero(), mo = Vec3::Zero(), fice = Vec3::Zero(), mice = Vec3::Zero();
  double scale = 0.0;
  for (int i = 0; i < m.body_count(); ++i) {
    f += w.force[i];
    mo += s.position[i].cross(w.force[i]) + w.torque[i];
    scale += w.force[i].norm();
    if (m.role[i] == BodyRole::ice) {
      fice += w.force[i];
      mice += s.position[i].cross(w.force[i]) + w.torque[i];
    }
  }
  REQUIRE(scale > 1.0);
  CHECK(f.norm() < 1e-12 * scale);
  CHECK(mo.norm() < 1e-11 * scale);
  REQUIRE(s.structure_force.size() == 1);
  REQUIRE(s.structure_force[0].norm() > 1.0);
  CHECK((s.structure_force[0] + fice).norm() < 1e-9 * s.structure_force[0].norm());
  CHECK((s.structure_moment[0] + mice).norm() < 1e-9 * (s.structure_moment[0].norm() + scale));
}

TEST_CASE("bonded pairs do not contact until their beam breaks") {
  Model m;
  State s;
  put_body(m, s, ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(1, 1, 0.1)), 930, BodyKind::dynamic, BodyRole::ice);
  put_body(m, s, ConvexPolyhedron::box(Vec3(0.999, 0, 0), Vec3(2, 1, 0.1)), 930, BodyKind::dynamic, BodyRole::ice);
  Beam beam;
  beam.a = 0, beam.b = 1;
  m.beams.push_back(beam);
  m.body_beam_start = {0, 1, 2};
  m.body_beams = {0, 0};
  m.dt = 1e-5;
  // No dashpots: at rest the pair's push is the plastic cap alone (with
  // them, the mid-step velocity the push gives the two bodies would be
  // damped as well).
  m.contact.damping_ratio = 0.0;
  s.bond = {BondState::intact};
  Workspace w;
  size_workspace(m, w);
  broad_phase(m, s, w);
  contact_pipeline(m, s, w);
  CHECK(s.contacts.empty());
  s.bond[0] = BondState::cohesive;
  contact_pipeline(m, s, w);
  CHECK(s.contacts.empty());
  s.bond[0] = BondState::broken;
  contact_pipeline(m, s, w);
  REQUIRE(s.contacts.size() == 1);
  // (contact_pipeline leaves the contact forces in w.force)
  // Overlap 1 mm x 1 m x 0.1 m: k_n V = E/h x 1e-4 m^3 is far above the
  // plastic limit, so the push is sigma_p x 0.1 m^2 along x.
  CHECK(w.force[1].x() == Approx(40e3 * 0.1).epsilon(1e-9));
  CHECK(std::abs(w.force[1].y()) < 1e-9);
}

TEST_CASE("same bits for one, two and three threads") {
  // (three: more thread shares than this machine's cores, and an odd split;
  // with every overlap exact, and with overlaps updated between exact ones)
  const int refresh = GENERATE(1, 3);
  CAPTURE(refresh);
  auto run = [refresh](int threads) {
    omp_set_num_threads(threads);
    Model m;
    State s;
    random_pile(m, s, 200, 5);
    m.contact.overlap_refresh_steps = refresh;
    Workspace w;
    size_workspace(m, w);
    for (int i = 0; i < m.body_count(); ++i)
      if (m.kind[i] == BodyKind::dynamic) s.velocity[i] = Vec3(0.1 * std::sin(i), 0.1 * std::cos(i), -0.05);
    for (int k = 0; k < 3; ++k) {
      book_pending_contact_energy(m, s, w);  // the ledger, as step() books it before the broad phase
      broad_phase(m, s, w);
      contact_pipeline(m, s, w);
      for (int i = 0; i < m.body_count(); ++i) s.position[i] += m.dt * s.velocity[i];
    }
    size_workspace(m, w);
    gather_contacts(m, s, w);
    std::vector<double> out;
    for (int i = 0; i < m.body_count(); ++i)
      for (int k = 0; k < 3; ++k) out.push_back(w.force[i][k]), out.push_back(w.torque[i][k]);
    out.push_back(s.energy.contact_elastic);
    out.push_back(s.energy.friction);
    out.push_back(s.energy.contact_damping);
    out.push_back(s.energy.contact_plastic);
    CHECK((w.contact.predicted > 0) == (refresh > 1));
    return out;
  };
  const int saved = omp_get_max_threads();
  const auto one = run(1);
  const auto two = run(2);
  const auto three = run(3);
  omp_set_num_threads(saved);
  REQUIRE(one.size() == two.size());
  REQUIRE(one.size() == three.size());
  CHECK(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(one.data(), three.data(), one.size() * sizeof(double)) == 0);
}

TEST_CASE("time step limit is the chain bound of flat slab contacts, the normal dashpots not shortening it") {
  // A square slab h thick between two others: omega^2 = 4 k_n A / m =
  // 4 E / (rho h^2). The tangential springs (k_t = k_n h^2 2(1-nu)/(2-nu))
  // are softer: their limit, shortened by the damping ratio, is longer.
  Model m;
  State s;
  const double h = 0.045;
  put_body(m, s, ConvexPolyhedron::box(Vec3(0, 0, 0), Vec3(0.2, 0.2, h)), 930, BodyKind::dynamic, BodyRole::ice);
  m.contact.damping_ratio = 0.0;
  const double omega = std::sqrt(4.0 * 70e6 / h / (930 * h));
  CHECK(contact_time_step_limit(m) == Approx(2.0 / omega).epsilon(1e-12));
  m.contact.damping_ratio = 0.75;
  CHECK(contact_time_step_limit(m) == Approx(2.0 / omega).epsilon(1e-12));
  // A tangential spring as stiff as the normal one: its damped limit governs.
  m.contact.tangential_stiffness = 70e6 / h * 0.2 * 0.2;
  CHECK(contact_time_step_limit(m) == Approx(0.5 * 2.0 / omega).epsilon(1e-12));
}

TEST_CASE("crushing cuts the crushed body: irreversible, elastic unloading, apart while overlapping") {
  // A 0.2 x 0.2 x 0.05 m block pressed face down into a fixed floor by
  // prescribed positions.
  Model m;
  State s;
  const int floor = put_body(m, s, ConvexPolyhedron::box(Vec3(-1, -1, -0.5), Vec3(1, 1, 0)), 0.0, BodyKind::fixed,
                             BodyRole::structure, 0);
  m.structures.push_back(Structure{"floor", StructureType::wall, {floor}, 1.0});
  const int block = put_body(m, s, ConvexPolyhedron::box(Vec3(-0.1, -0.1, 0), Vec3(0.1, 0.1, 0.05)), 930,
                             BodyKind::driven, BodyRole::ice);  // its positions are prescribed
  m.dt = 1e-5;
  m.beam_material.youngs_modulus = 70e6;
  m.ice_thickness = 0.045;
  Workspace w;
  size_workspace(m, w);
  const ContactCoefficients c = contact_coefficients(m);
  const double A = 0.04, dy = c.plastic_limit / c.normal_stiffness;
  const double z0 = s.position[block].z();
  auto push_to = [&](double depth) {
    s.position[block].z() = z0 - depth;
    broad_phase(m, s, w);
    contact_pipeline(m, s, w);
    return s.structure_force[0].z() * -1.0;  // force on the floor, downwards
  };
  CHECK(push_to(0.5 * dy) == Approx(0.5 * c.plastic_limit * A).epsilon(1e-9));
  CHECK(push_to(3.0 * dy) == Approx(c.plastic_limit * A).epsilon(1e-9));  // yields: cut 2 dy off the block
  REQUIRE(s.contacts.size() == 1);
  CHECK(s.contacts[0].cut_body == 1);
  CHECK(s.contacts[0].plastic_volume == Approx(2.0 * dy * A).epsilon(1e-9));
  CHECK(push_to(3.0 * dy) == Approx(c.plastic_limit * A).epsilon(1e-9));  // same place: elastic at the cap
  CHECK_FALSE(w.contact.slot[0].result.yielded);
  CHECK(push_to(2.5 * dy) == Approx(0.5 * c.plastic_limit * A).epsilon(1e-6));  // elastic unloading
  CHECK(push_to(1.5 * dy) == 0.0);  // apart, still overlapping: history kept
  REQUIRE(s.contacts.size() == 1);
  CHECK(s.contacts[0].cut_body == 1);
  CHECK(push_to(2.75 * dy) == Approx(0.75 * c.plastic_limit * A).epsilon(1e-6));  // reloads elastically
  CHECK(push_to(-1e-3) == 0.0);  // separated: the cut is forgotten
  CHECK(s.contacts.empty());
  CHECK(push_to(0.5 * dy) == Approx(0.5 * c.plastic_limit * A).epsilon(1e-9));
}

namespace {

// Ice contact coefficients as in the validation case (E = 70 MPa, h = 0.045 m),
// then the broad phase and one contact call at the bodies' positions.
void first_contact_call(Model& m, State& s, Workspace& w) {
  m.dt = 1e-5;
  m.beam_material.youngs_modulus = 70e6;
  m.ice_thickness = 0.045;
  size_workspace(m, w);
  broad_phase(m, s, w);
  contact_pipeline(m, s, w);
}

}  // namespace

TEST_CASE("a crushing step leaves the elastic overlap at the cap, wherever the overlap starts") {
  // A long fixed beam (2 x 0.1 x 0.1 m, turned 45 degrees about its axis so
  // that an edge points down, then sloped by 5-15 degrees) pressed 2-10 mm
  // into the top of a 0.2 x 0.2 x 0.045 m ice block. The beam's lowest
  // point is far off the block, so along the cut's normal the overlap
  // starts well above where the two bodies' extents start to overlap.
  // After the call that crushes, the same positions again must find the
  // pair in contact at 90-100 % of its cap k_n V_e = sigma_p A_e, not
  // crushing: the cut went to the root of V_e - y A_e. (Regula falsi from
  // where the extents meet did not reach it in 8 probes: the cut removed
  // nothing and the pair crushed on every step without a record.)
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    Model m;
    State s;
    const ConvexPolyhedron block = ConvexPolyhedron::box(Vec3(-0.1, -0.1, -0.0225), Vec3(0.1, 0.1, 0.0225));
    put_body(m, s, block, 930, BodyKind::dynamic, BodyRole::ice);
    const double slope = (5.0 + 10.0 * u(rng)) * pi / 180.0, turn = 2.0 * pi * u(rng);
    const double depth = 0.002 + 0.008 * u(rng);
    const Mat3 R = (Eigen::AngleAxisd(turn, Vec3::UnitZ()) * Eigen::AngleAxisd(slope, Vec3::UnitY()) *
                    Eigen::AngleAxisd(pi / 4, Vec3::UnitX()))
                       .toRotationMatrix();
    // The beam's lower edge runs along x through the origin of its frame,
    // sloping down towards +x: it passes depth below the block's top at the
    // block's centre and leaves it far below at its far end.
    const double half = 0.1 / std::sqrt(2.0);
    const ConvexPolyhedron beam = ConvexPolyhedron::box(Vec3(-0.5, -0.05, -0.05), Vec3(1.5, 0.05, 0.05))
                                      .transformed(R, Vec3(0, 0, 0.0225 - depth) + R * Vec3(0, 0, half));
    m.structures.push_back(Structure{"beam", StructureType::wall, {}, 1.0});
    m.structures[0].bodies.push_back(put_body(m, s, beam, 0.0, BodyKind::fixed, BodyRole::structure, 0));
    Workspace w;
    first_contact_call(m, s, w);
    INFO("trial " << trial << ": slope " << slope << " rad, depth " << depth << " m");
    REQUIRE(s.contacts.size() == 1);
    REQUIRE(w.contact.slot[0].result.yielded);
    contact_pipeline(m, s, w);
    REQUIRE(s.contacts.size() == 1);
    const ContactCoefficients c = contact_coefficients(m);
    const ContactPair& h = s.contacts[0];
    CHECK(h.cut_body == 0);  // the ice block
    CHECK_FALSE(w.contact.slot[0].result.yielded);
    // The elastic overlap under the cut, recomputed (the pair's stored
    // volume is capped).
    Plane cut;
    cut.normal = s.orientation[0].toRotationMatrix() * h.cut_normal;
    cut.offset = h.cut_offset + cut.normal.dot(s.position[0]);
    const ConvexPolyhedron ice_block = m.shape[0].transformed(s.orientation[0].toRotationMatrix(), s.position[0]);
    const ConvexPolyhedron beam_now = m.shape[1].transformed(s.orientation[1].toRotationMatrix(), s.position[1]);
    const Overlap e = intersect_cut(ice_block, beam_now, cut, true);
    REQUIRE(e.area > 0.0);
    const double share = c.normal_stiffness * e.volume / (c.plastic_limit * e.area);
    CHECK(share >= 0.9 - 1e-9);
    CHECK(share <= 1.0 + 1e-6);
  }
}

TEST_CASE("a crushed flat is cut parallel to the face that presses on it") {
  // Two ice blocks stacked face on face, the upper one 0.05 m aside and
  // pressed 5 mm in: the overlap's normal leans off the vertical through
  // the lower block's side face inside the upper one, but the cut must be
  // exactly parallel to the pressing face (a tilt of 1e-3 rad over 0.2 m
  // is eight yield depths: a sliver would be left in contact).
  Model m;
  State s;
  const ConvexPolyhedron box = ConvexPolyhedron::box(Vec3(-0.1, -0.1, -0.0225), Vec3(0.1, 0.1, 0.0225));
  put_body(m, s, box, 930, BodyKind::dynamic, BodyRole::ice);
  put_body(m, s, box.transformed(Mat3::Identity(), Vec3(0.05, 0.0, 0.045 - 0.005)), 930, BodyKind::dynamic,
           BodyRole::ice);
  Workspace w;
  first_contact_call(m, s, w);
  REQUIRE(s.contacts.size() == 1);
  REQUIRE(w.contact.slot[0].result.yielded);
  const ContactPair& h = s.contacts[0];
  REQUIRE(h.cut_body >= 0);
  const int cb = h.cut_body == 0 ? h.a : h.b;
  const Vec3 normal = s.orientation[cb].toRotationMatrix() * h.cut_normal;
  const Overlap full = intersect(m.shape[0].transformed(Mat3::Identity(), s.position[0]),
                                 m.shape[1].transformed(Mat3::Identity(), s.position[1]));
  INFO("overlap normal " << (full.area_vector_a / full.area).transpose() << ", cut normal " << normal.transpose());
  CHECK(std::abs((full.area_vector_a / full.area).z()) < 1.0 - 1e-4);  // the overlap's normal does lean
  CHECK(std::abs(std::abs(normal.z()) - 1.0) < 1e-12);
  CHECK(std::abs(normal.x()) < 1e-12);
  CHECK(std::abs(normal.y()) < 1e-12);
}

namespace {

// A fixed floor (the box from (-1, -1, -0.5) m to floor_top, its top at
// z = 0) and a 0.2 x 0.2 x 0.045 m block turned by `tilt`, its lowest vertex
// at (x, y) and `depth` yield depths (sigma_p / k_n) into the floor, the
// validation case's contact coefficients; the block crushed by a cut
// `cut_depth` yield depths below the floor's top at (x, y), turned by
// `wedge` about x from the floor's face (the pair's history, as if it had
// crushed there). Returns the block's index; the floor is body 0.
int crushed_block_on_floor(Model& m, State& s, const Quat& tilt, const Vec3& floor_top, const Vec2& at,
                           double depth, double cut_depth, double wedge) {
  const int floor = put_body(m, s, ConvexPolyhedron::box(Vec3(-1, -1, -0.5), floor_top), 0.0, BodyKind::fixed,
                             BodyRole::structure, 0);
  m.structures.push_back(Structure{"floor", StructureType::wall, {floor}, 1.0});
  const int block = put_body(m, s, ConvexPolyhedron::box(Vec3(-0.1, -0.1, -0.0225), Vec3(0.1, 0.1, 0.0225)), 930,
                             BodyKind::driven, BodyRole::ice);  // its positions are prescribed
  m.dt = 1e-5;
  m.beam_material.youngs_modulus = 70e6;
  m.ice_thickness = 0.045;
  s.orientation[block] = tilt;
  const ConvexPolyhedron tilted = m.shape[block].transformed(tilt.toRotationMatrix(), Vec3::Zero());
  Vec3 lowest = tilted.vertices[0];
  for (const Vec3& v : tilted.vertices)
    if (v.z() < lowest.z()) lowest = v;
  const ContactCoefficients c = contact_coefficients(m);
  const double yield_depth = c.plastic_limit / c.normal_stiffness;
  s.position[block] = Vec3(at.x(), at.y(), -depth * yield_depth) - lowest;
  // The block keeps n . x <= e: what lies above the cut plane.
  const Vec3 n = Eigen::AngleAxisd(wedge, Vec3::UnitX()) * Vec3(0, 0, -1);
  const double e = n.dot(Vec3(at.x(), at.y(), -cut_depth * yield_depth));
  ContactPair h;
  h.a = floor, h.b = block;
  h.cut_body = 1;
  h.cut_normal = s.orientation[block].conjugate() * n;
  h.cut_offset = e - n.dot(s.position[block]);
  h.touching = true;
  s.contacts = {h};
  return block;
}

// Moves the block of crushed_block_on_floor by a turn about a point fixed
// in it and a shift at each step, with contact.overlap_refresh_steps = 4:
// the overlap is exact at steps 0, 4, 8 and updated from the last exact one
// in between. The update's error is second order: a small part of the
// volume's change since the exact step. The turn is about the block's
// centroid, or (about_overlap) about the first exact overlap's centroid.
// The updated normal is within max_angle [rad] of the exact one; the
// updated centroid's error is a small part of the exact centroid's move
// since the exact step (a thin layer's centre of pressure moves far as it
// turns: the rocking stiffness).
void check_overlap_updates(Model& m, State& s, int block, const Quat& turn, bool about_overlap, const Vec3& shift,
                           double max_angle) {
  m.contact.overlap_refresh_steps = 4;
  Workspace w;
  size_workspace(m, w);
  auto exact = [&] {
    const ConvexPolyhedron wa = m.shape[0].transformed(s.orientation[0].toRotationMatrix(), s.position[0]);
    const ConvexPolyhedron wb = m.shape[block].transformed(s.orientation[block].toRotationMatrix(), s.position[block]);
    const ContactPair& h = s.contacts.at(0);
    Plane cut;
    cut.normal = s.orientation[block] * h.cut_normal;
    cut.offset = h.cut_offset + cut.normal.dot(s.position[block]);
    return intersect_cut(wa, wb, cut, false);
  };
  double reference = 0.0;
  Vec3 reference_centroid = Vec3::Zero();
  Vec3 pivot = Vec3::Zero();  // in the block's frame
  for (int k = 0; k < 9; ++k) {
    CAPTURE(k);
    const Overlap o = exact();  // (with the cut as the step finds it)
    broad_phase(m, s, w);
    contact_pipeline(m, s, w);
    REQUIRE(w.contact.active_pairs.size() == 1);
    const ContactSlot& slot = w.contact.slot[w.contact.active_pairs[0]];
    REQUIRE_FALSE(slot.result.yielded);
    REQUIRE(s.contacts.at(0).cut_body == 1);
    if (k % 4 == 0) {
      CHECK(w.contact.predicted == 3 * (k / 4));
      CHECK(slot.overlap.volume == Approx(o.volume).epsilon(1e-12));
      reference = o.volume;
      reference_centroid = o.centroid;
      if (k == 0 && about_overlap) pivot = s.orientation[block].conjugate() * (o.centroid - s.position[block]);
    } else {
      CHECK(w.contact.predicted == 3 * (k / 4) + k % 4);
      const double change = o.volume - reference;
      INFO("exact " << o.volume << " updated " << slot.overlap.volume << " reference " << reference);
      CHECK(std::abs(change) > 0.002 * (k % 4) * reference);  // the motion matters ...
      CHECK(std::abs(slot.overlap.volume - o.volume) < 0.02 * std::abs(change));  // ... and is followed
      CHECK(slot.overlap.area == Approx(o.area).epsilon(0.05));
      const Vec3 n = slot.overlap.area_vector_a.normalized(), exact_n = o.area_vector_a.normalized();
      CHECK(std::atan2(n.cross(exact_n).norm(), n.dot(exact_n)) < max_angle);
      INFO("centroid moved " << (o.centroid - reference_centroid).norm() << " m, updated one off by "
                             << (slot.overlap.centroid - o.centroid).norm() << " m");
      CHECK((slot.overlap.centroid - o.centroid).norm() < 0.05 * (o.centroid - reference_centroid).norm());
    }
    const Vec3 p = s.position[block] + s.orientation[block] * pivot;
    s.position[block] = p + turn * (s.position[block] - p) + shift;
    s.orientation[block] = (turn * s.orientation[block]).normalized();
  }
}

}  // namespace

TEST_CASE("between exact overlaps a crushed pair's overlap follows the bodies' motion to first order") {
  // (docs/theory.md, "Overlaps between exact steps"; per step about 0.3 %
  // of the overlap, so that three steps stay within the update's 1 %)
  Model m;
  State s;
  SECTION("a cut corner next to the floor's edge, turned about the block's centroid and shifted: the area vector") {
    // (the floor's side face at x = 0 is part of the overlap's surface)
    const Quat tilt(Eigen::AngleAxisd(0.06, Vec3(1.0, 0.7, 0.2).normalized()));
    const int block = crushed_block_on_floor(m, s, tilt, Vec3(0, 1, 0), Vec2(-3e-4, 0.0), 4.0, 0.8, 0.0);
    check_overlap_updates(m, s, block, Quat(Eigen::AngleAxisd(1.3e-6, Vec3(0.3, -1.0, 0.5).normalized())), false,
                          Vec3(1.3e-7, -1e-7, -3e-8), 1e-4);
  }
  SECTION("a wedge-shaped layer under a flat cut face, turned about the overlap's centroid: the area moment") {
    // The block's bottom face 2 yield depths into the floor, its cut 0.8
    // yield depths deep at y = -0.1 m and 0.41 at y = 0.1 m: the layer's
    // volume centroid lies off its faces' centres, so a turn about it
    // changes the volume, by M . theta, and moves the centroid along the
    // layer, by -H theta / V.
    const int block = crushed_block_on_floor(m, s, Quat::Identity(), Vec3(1, 1, 0), Vec2(-0.1, -0.1), 2.0, 0.8, 5e-5);
    REQUIRE(s.position[block].head<2>().norm() < 1e-12);  // (the block centred on the floor)
    // (S_A is the floor's face: it stays vertical while the block turns,
    // 1.2e-5 rad in three steps)
    check_overlap_updates(m, s, block, Quat(Eigen::AngleAxisd(4e-6, Vec3(1.0, 0.2, 0.0).normalized())), true,
                          Vec3::Zero(), 1e-9);
  }
}

TEST_CASE("a crushed pair's overlap is exact again once its volume would change by over 1 %") {
  // The wedge-shaped layer of the test above pressed 0.4 um deeper at
  // every step, about 3 % of its volume: no step is updated.
  Model m;
  State s;
  const int block = crushed_block_on_floor(m, s, Quat::Identity(), Vec3(1, 1, 0), Vec2(-0.1, -0.1), 2.0, 0.8, 5e-5);
  m.contact.overlap_refresh_steps = 4;
  Workspace w;
  size_workspace(m, w);
  double last = 0.0;
  for (int k = 0; k < 6; ++k) {
    broad_phase(m, s, w);
    contact_pipeline(m, s, w);
    REQUIRE(w.contact.active_pairs.size() == 1);
    const double volume = w.contact.slot[w.contact.active_pairs[0]].overlap.volume;
    if (k > 0) CHECK(std::abs(volume - last) > 0.01 * last);
    last = volume;
    s.position[block].z() -= 4e-7;
  }
  CHECK(w.contact.predicted == 0);
}
