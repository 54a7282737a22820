// Checkpoint: every State field survives the round trip bit for bit.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "ice/checkpoint.hpp"
#include "unit/io/tiny_model.hpp"

using namespace ice;

namespace {
template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}
bool same_vec(const Vec3& a, const Vec3& b) { return same_bits(a.x(), b.x()) && same_bits(a.y(), b.y()) && same_bits(a.z(), b.z()); }
}  // namespace

TEST_CASE("checkpoint: full-precision round trip of every State field", "[io][checkpoint]") {
  // A field added to these structs must be added to checkpoint.cpp (and here).
  CHECK(sizeof(EnergyLedger) == 15 * sizeof(double));
  CHECK(sizeof(ContactPair) == 112);
  CHECK(sizeof(ContactReference) == 320);
  CHECK(sizeof(State) == 8 + 8 + 13 * sizeof(std::vector<int>) + 8 + 8 + sizeof(EnergyLedger));

  const Model m = test::tiny_model();
  State s = test::tiny_state(m, 3);
  s.contacts[0].cut_body = 1;
  s.contacts[0].cut_normal = Vec3(0.6, 0.0, 0.8);
  s.contacts[0].cut_offset = -1.0 / 3.0;
  s.contacts[0].previous_area = 1.0 / 7.0;
  s.contacts[0].elastic_energy = 1e-7 / 3.0;
  ContactReference reference;  // (a second checkpoint below)
  reference.steps_since_exact = 2;
  reference.volume = 1e-6 / 3.0;
  reference.translation_moment << 1e-6 / 3, 2e-6 / 7, 0, -1e-7 / 9, 1e-6 / 11, 3e-6 / 13, 0, 1e-8 / 3, 1e-6 / 17;
  reference.rotation_moment << 1e-8 / 3, -2e-8 / 7, 1e-9 / 3, 1e-9 / 7, 0, -1e-8 / 11, 5e-9 / 13, 1e-8 / 19, 0;
  reference.area_vector = Vec3(1.0 / 3, -2.0 / 7, 1e-3 / 9);
  reference.area_moment = Vec3(-1e-4 / 3, 1e-5 / 7, 1e-6 / 11);
  reference.point_a = Vec3(0.1 / 3, 0.2 / 3, -0.1 / 7);
  reference.point_b = Vec3(-0.3 / 7, 0.1 / 9, 0.05 / 3);
  reference.orientation_a = Quat(Eigen::AngleAxisd(0.1, Vec3(1, 2, 3).normalized()));
  reference.orientation_b = Quat(Eigen::AngleAxisd(-0.3, Vec3(-1, 0, 3).normalized()));
  s.external_force = {Vec3(1.0 / 3, 0, 0), Vec3::Zero(), Vec3(0, 0, -1.0 / 9)};
  s.external_torque = {Vec3(0, 1.0 / 13, 0), Vec3::Zero(), Vec3::Zero()};
  s.energy.external_work = 1.0 / 11.0;
  s.energy.contact_plastic = 2.0 / 3.0;
  const std::string path =
      (std::filesystem::temp_directory_path() / ("ice_ckpt_" + std::to_string(getpid()) + ".h5")).string();
  CheckpointInfo info;
  info.case_json = "{\"x\": 1}";
  info.run_path = "/tmp/run.h5.partial";
  info.output_path = "/tmp/run.h5";
  info.run_frames = 7;
  info.run_samples = 70;
  info.dt = 1.0 / 3.0 * 1e-4;
  write_checkpoint(path, s, info);

  const CheckpointInfo i2 = read_checkpoint_info(path);
  CHECK(i2.case_json == info.case_json);
  CHECK(i2.run_path == info.run_path);
  CHECK(i2.output_path == info.output_path);
  CHECK(i2.run_frames == 7);
  CHECK(i2.run_samples == 70);
  CHECK(same_bits(i2.dt, info.dt));

  const State r = read_checkpoint(path, m);
  CHECK(same_bits(r.time, s.time));
  CHECK(r.step == s.step);
  REQUIRE(r.position.size() == s.position.size());
  for (size_t i = 0; i < s.position.size(); ++i) {
    CHECK(same_vec(r.position[i], s.position[i]));
    CHECK(same_vec(r.velocity[i], s.velocity[i]));
    CHECK(same_vec(r.angular_velocity[i], s.angular_velocity[i]));
    CHECK(same_bits(r.orientation[i].w(), s.orientation[i].w()));
    CHECK(same_vec(r.orientation[i].vec(), s.orientation[i].vec()));
    CHECK(same_vec(r.external_force[i], s.external_force[i]));
    CHECK(same_vec(r.external_torque[i], s.external_torque[i]));
  }
  CHECK(r.bond == s.bond);
  CHECK(r.damage == s.damage);
  CHECK(r.cohesive == s.cohesive);
  CHECK(r.broken_beams == s.broken_beams);
  REQUIRE(r.contacts.size() == 1);
  const ContactPair &a = r.contacts[0], &b = s.contacts[0];
  CHECK((a.a == b.a && a.b == b.b && a.touching == b.touching && a.cut_body == b.cut_body));
  CHECK(same_vec(a.tangential_spring, b.tangential_spring));
  CHECK(same_vec(a.cut_normal, b.cut_normal));
  CHECK((same_bits(a.plastic_volume, b.plastic_volume) && same_bits(a.previous_volume, b.previous_volume) &&
         same_bits(a.previous_area, b.previous_area) && same_bits(a.elastic_energy, b.elastic_energy) &&
         same_bits(a.cut_offset, b.cut_offset)));
  CHECK(r.contact_references.empty());  // none kept: none written
  CHECK(same_vec(r.structure_force[0], s.structure_force[0]));
  CHECK(same_vec(r.structure_moment[0], s.structure_moment[0]));
  CHECK(same_bits(r.pushed_length, s.pushed_length));
  CHECK(same_bits(r.energy, s.energy));

  // A pair's last exact overlap (contact.overlap_refresh_steps > 1).
  {
    State kept = s;
    kept.contact_references = {reference};
    write_checkpoint(path + ".ref", kept, info);
    const State read = read_checkpoint(path + ".ref", m);
    REQUIRE(read.contact_references.size() == 1);
    const ContactReference &x = read.contact_references[0], &y = reference;
    CHECK(x.steps_since_exact == 2);
    CHECK(same_bits(x.volume, y.volume));
    CHECK(same_vec(x.area_vector, y.area_vector));
    CHECK(same_vec(x.area_moment, y.area_moment));
    CHECK(same_vec(x.point_a, y.point_a));
    CHECK(same_vec(x.point_b, y.point_b));
    CHECK(same_bits(x.orientation_a.coeffs(), y.orientation_a.coeffs()));
    CHECK(same_bits(x.orientation_b.coeffs(), y.orientation_b.coeffs()));
    CHECK(same_bits(x.translation_moment, y.translation_moment));
    CHECK(same_bits(x.rotation_moment, y.rotation_moment));
    // References that are not one per pair are refused.
    kept.contact_references.push_back(reference);
    write_checkpoint(path + ".ref", kept, info);
    CHECK_THROWS_WITH(read_checkpoint(path + ".ref", m), Catch::Contains("contact references"));
    std::filesystem::remove(path + ".ref");
  }

  // A checkpoint of another model is refused with the counts.
  Model other = m;
  other.mass.push_back(1.0);
  other.shape.push_back(other.shape[0]);
  CHECK_THROWS_WITH(read_checkpoint(path, other), Catch::Contains("bodies"));
  // Contact pairs that are not the model's are refused, naming the pair.
  for (const auto& [body_a, body_b, cut] : {std::tuple{0, 1, 2}, std::tuple{0, 1, -2}, std::tuple{1, 1, 0},
                                            std::tuple{0, 3, -1}}) {
    State bad = s;
    bad.contacts[0].a = body_a;
    bad.contacts[0].b = body_b;
    bad.contacts[0].cut_body = static_cast<std::int8_t>(cut);
    write_checkpoint(path + ".pair", bad, info);
    CHECK_THROWS_WITH(read_checkpoint(path + ".pair", m), Catch::Contains("contact pair 0"));
  }
  std::filesystem::remove(path + ".pair");
  // Not a checkpoint.
  std::ofstream(path + ".bad") << "junk";
  CHECK_THROWS_AS(read_checkpoint_info(path + ".bad"), Error);
  std::filesystem::remove(path);
  std::filesystem::remove(path + ".bad");
}
