// Checkpoint file: every State field at full precision.
#include "ice/checkpoint.hpp"

#include "ice/run_file.hpp"
#include "ice/util/atomic_file.hpp"
#include "ice/util/h5.hpp"
#include "ice/version.hpp"

namespace ice {

namespace {

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const auto& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}
std::vector<Vec3> vec3s(const std::vector<double>& v) {
  std::vector<Vec3> out(v.size() / 3);
  for (size_t i = 0; i < out.size(); ++i) out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return out;
}
hsize_t rows(size_t n) { return static_cast<hsize_t>(n); }

// Values per contact pair in /state/contact_reference (write_checkpoint).
constexpr size_t reference_columns = 39;

}  // namespace

void write_checkpoint(const std::string& path, const State& s, const CheckpointInfo& info) {
  AtomicPath out(path);
  {
    h5::File f = h5::File::create(out.temporary());
    f.set_attribute("/", "format", checkpoint_format);
    f.set_attribute("/", "format_version", "1");
    f.set_attribute("/", "code_version", code_version());
    f.set_attribute("/", "code_commit", code_commit());
    f.set_attribute("/", "run_path", info.run_path);
    f.set_attribute("/", "output_path", info.output_path);
    f.write("/run/dt", std::vector<double>{info.dt});
    f.write_string("/case", info.case_json);
    f.write("/run/frames", std::vector<std::int64_t>{info.run_frames});
    f.write("/run/samples", std::vector<std::int64_t>{info.run_samples});

    f.write("/state/time", std::vector<double>{s.time});
    f.write("/state/step", std::vector<std::int64_t>{s.step});
    f.write("/state/position", flat(s.position), {rows(s.position.size()), 3});
    std::vector<double> q;
    for (const auto& o : s.orientation) q.insert(q.end(), {o.w(), o.x(), o.y(), o.z()});
    f.write("/state/orientation", q, {rows(s.orientation.size()), 4});
    f.write("/state/velocity", flat(s.velocity), {rows(s.velocity.size()), 3});
    f.write("/state/angular_velocity", flat(s.angular_velocity), {rows(s.angular_velocity.size()), 3});
    std::vector<std::uint8_t> bond;
    for (auto b : s.bond) bond.push_back(static_cast<std::uint8_t>(b));
    f.write("/state/bond", bond, {rows(bond.size())});
    f.write("/state/damage", s.damage, {rows(s.damage.size())});
    std::vector<double> coh;
    for (const auto& c : s.cohesive) coh.insert(coh.end(), c.begin(), c.end());
    f.write("/state/cohesive", coh, {rows(s.cohesive.size()), 6});
    f.write("/state/broken_beams", std::vector<std::int64_t>{s.broken_beams});
    std::vector<std::int32_t> pairs;
    std::vector<double> spring, pdata;
    std::vector<std::uint8_t> touching;
    std::vector<std::int32_t> cut_body;
    std::vector<double> cut;
    for (const auto& c : s.contacts) {
      pairs.insert(pairs.end(), {c.a, c.b});
      spring.insert(spring.end(), {c.tangential_spring.x(), c.tangential_spring.y(), c.tangential_spring.z()});
      pdata.insert(pdata.end(), {c.plastic_volume, c.previous_volume, c.previous_area, c.elastic_energy});
      touching.push_back(c.touching ? 1 : 0);
      cut_body.push_back(c.cut_body);
      cut.insert(cut.end(), {c.cut_normal.x(), c.cut_normal.y(), c.cut_normal.z(), c.cut_offset});
    }
    const hsize_t nc = rows(s.contacts.size());
    f.write("/state/contact_pairs", pairs, {nc, 2});
    f.write("/state/contact_tangential_spring", spring, {nc, 3});
    // plastic_volume, previous_volume, previous_area, elastic_energy
    f.write("/state/contact_data", pdata, {nc, 4});
    f.write("/state/contact_touching", touching, {nc});
    f.write("/state/contact_cut_body", cut_body, {nc});
    // cut_normal x, y, z, cut_offset
    f.write("/state/contact_cut", cut, {nc, 4});
    // The pairs' last exact overlaps, written only when a run keeps them
    // (contact.overlap_refresh_steps > 1).
    if (!s.contact_references.empty()) {
      std::vector<std::int32_t> steps;
      std::vector<double> ref;
      for (const ContactReference& r : s.contact_references) {
        steps.push_back(r.steps_since_exact);
        ref.push_back(r.volume);
        for (const Vec3* v : {&r.area_vector, &r.area_moment, &r.point_a, &r.point_b})
          ref.insert(ref.end(), {v->x(), v->y(), v->z()});
        for (const Quat* q : {&r.orientation_a, &r.orientation_b}) ref.insert(ref.end(), {q->w(), q->x(), q->y(), q->z()});
        for (const Mat3* g : {&r.translation_moment, &r.rotation_moment})
          for (int i = 0; i < 3; ++i) ref.insert(ref.end(), {(*g)(i, 0), (*g)(i, 1), (*g)(i, 2)});
      }
      const hsize_t nr = rows(s.contact_references.size());
      f.write("/state/contact_reference_steps", steps, {nr});
      // volume, area vector, area moment, centroid in a and in b (x, y, z each),
      // orientation of a and of b (w, x, y, z each), G_A and H_A (row by row)
      f.write("/state/contact_reference", ref, {nr, reference_columns});
    }
    f.write("/state/external_force", flat(s.external_force), {rows(s.external_force.size()), 3});
    f.write("/state/external_torque", flat(s.external_torque), {rows(s.external_torque.size()), 3});
    f.write("/state/structure_force", flat(s.structure_force), {rows(s.structure_force.size()), 3});
    f.write("/state/structure_moment", flat(s.structure_moment), {rows(s.structure_moment.size()), 3});
    f.write("/state/pushed_length", std::vector<double>{s.pushed_length});
    for (const auto& [name, value] : energy_terms(s.energy)) f.write("/state/energy/" + name, std::vector<double>{value});
    f.flush();
  }
  out.commit();
}

namespace {
h5::File open_checkpoint(const std::string& path) {
  h5::File f = h5::File::open_read(path);
  if (f.attribute("/", "format") != checkpoint_format)
    throw Error("'" + path + "' is not an icesim checkpoint (format attribute '" + f.attribute("/", "format") + "')");
  return f;
}
}  // namespace

CheckpointInfo read_checkpoint_info(const std::string& path) {
  h5::File f = open_checkpoint(path);
  CheckpointInfo info;
  info.case_json = f.read_string("/case");
  info.run_path = f.attribute("/", "run_path");
  info.output_path = f.attribute("/", "output_path");
  info.dt = f.read<double>("/run/dt").at(0);
  info.run_frames = f.read<std::int64_t>("/run/frames").at(0);
  info.run_samples = f.read<std::int64_t>("/run/samples").at(0);
  return info;
}

State read_checkpoint(const std::string& path, const Model& m) {
  h5::File f = open_checkpoint(path);
  State s;
  s.time = f.read<double>("/state/time").at(0);
  s.step = f.read<std::int64_t>("/state/step").at(0);
  s.position = vec3s(f.read<double>("/state/position"));
  const auto q = f.read<double>("/state/orientation");
  for (size_t i = 0; i + 3 < q.size(); i += 4) s.orientation.emplace_back(q[i], q[i + 1], q[i + 2], q[i + 3]);
  s.velocity = vec3s(f.read<double>("/state/velocity"));
  s.angular_velocity = vec3s(f.read<double>("/state/angular_velocity"));
  for (auto b : f.read<std::uint8_t>("/state/bond")) s.bond.push_back(static_cast<BondState>(b));
  s.damage = f.read<double>("/state/damage");
  const auto coh = f.read<double>("/state/cohesive");
  for (size_t i = 0; i + 5 < coh.size(); i += 6) s.cohesive.push_back({coh[i], coh[i + 1], coh[i + 2], coh[i + 3], coh[i + 4], coh[i + 5]});
  s.broken_beams = f.read<std::int64_t>("/state/broken_beams").at(0);
  const auto pairs = f.read<std::int32_t>("/state/contact_pairs");
  const auto spring = f.read<double>("/state/contact_tangential_spring");
  const auto pdata = f.read<double>("/state/contact_data");
  const auto touching = f.read<std::uint8_t>("/state/contact_touching");
  const auto cut_body = f.read<std::int32_t>("/state/contact_cut_body");
  const auto cut = f.read<double>("/state/contact_cut");
  for (size_t k = 0; k < touching.size(); ++k) {
    ContactPair c;
    c.a = pairs.at(2 * k);
    c.b = pairs.at(2 * k + 1);
    c.tangential_spring = Vec3(spring.at(3 * k), spring.at(3 * k + 1), spring.at(3 * k + 2));
    c.plastic_volume = pdata.at(4 * k);
    c.previous_volume = pdata.at(4 * k + 1);
    c.previous_area = pdata.at(4 * k + 2);
    c.elastic_energy = pdata.at(4 * k + 3);
    c.touching = touching[k] != 0;
    c.cut_body = static_cast<std::int8_t>(cut_body.at(k));
    c.cut_normal = Vec3(cut.at(4 * k), cut.at(4 * k + 1), cut.at(4 * k + 2));
    c.cut_offset = cut.at(4 * k + 3);
    s.contacts.push_back(c);
  }
  if (f.exists("/state/contact_reference_steps")) {
    const auto steps = f.read<std::int32_t>("/state/contact_reference_steps");
    const auto ref = f.read<double>("/state/contact_reference");
    if (steps.size() != s.contacts.size() || ref.size() != steps.size() * reference_columns)
      throw Error("checkpoint '" + path + "': the contact references do not match its " +
                  std::to_string(s.contacts.size()) + " contact pairs");
    for (size_t k = 0; k < steps.size(); ++k) {
      const double* v = &ref[k * reference_columns];
      ContactReference r;
      r.steps_since_exact = steps[k];
      r.volume = v[0];
      r.area_vector = Vec3(v[1], v[2], v[3]);
      r.area_moment = Vec3(v[4], v[5], v[6]);
      r.point_a = Vec3(v[7], v[8], v[9]);
      r.point_b = Vec3(v[10], v[11], v[12]);
      r.orientation_a = Quat(v[13], v[14], v[15], v[16]);
      r.orientation_b = Quat(v[17], v[18], v[19], v[20]);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          r.translation_moment(i, j) = v[21 + 3 * i + j];
          r.rotation_moment(i, j) = v[30 + 3 * i + j];
        }
      s.contact_references.push_back(r);
    }
  }
  s.structure_force = vec3s(f.read<double>("/state/structure_force"));
  s.structure_moment = vec3s(f.read<double>("/state/structure_moment"));
  s.external_force = vec3s(f.read<double>("/state/external_force"));
  s.external_torque = vec3s(f.read<double>("/state/external_torque"));
  s.pushed_length = f.read<double>("/state/pushed_length").at(0);
  EnergyLedger& e = s.energy;
  double* fields[] = {&e.kinetic, &e.gravity_potential, &e.buoyancy_potential, &e.beam_elastic, &e.cohesive_elastic,
                      &e.contact_elastic, &e.beam_damping, &e.fracture, &e.drag, &e.contact_damping,
                      &e.contact_plastic, &e.friction, &e.driven_work, &e.external_work, &e.residual};
  const auto terms = energy_terms(EnergyLedger{});
  // Every ledger field must be listed here and in energy_terms (run_writer.cpp).
  static_assert(sizeof(EnergyLedger) == sizeof(fields) / sizeof(fields[0]) * sizeof(double));
  if (terms.size() != sizeof(fields) / sizeof(fields[0])) throw Error("internal: energy ledger terms changed; update checkpoint.cpp");
  for (size_t k = 0; k < terms.size(); ++k) *fields[k] = f.read<double>("/state/energy/" + terms[k].first).at(0);

  const size_t n = static_cast<size_t>(m.body_count()), nb = static_cast<size_t>(m.beam_count());
  if (s.position.size() != n || s.orientation.size() != n || s.velocity.size() != n || s.angular_velocity.size() != n)
    throw Error("checkpoint '" + path + "' has " + std::to_string(s.position.size()) + " bodies, the model " +
                std::to_string(n));
  if (s.bond.size() != nb || s.damage.size() != nb || s.cohesive.size() != nb)
    throw Error("checkpoint '" + path + "' has " + std::to_string(s.bond.size()) + " beams, the model " + std::to_string(nb));
  if (s.structure_force.size() != m.structures.size())
    throw Error("checkpoint '" + path + "' has loads for " + std::to_string(s.structure_force.size()) +
                " structures, the model " + std::to_string(m.structures.size()));
  for (size_t k = 0; k < s.contacts.size(); ++k) {
    const ContactPair& c = s.contacts[k];
    if (c.a < 0 || c.b <= c.a || static_cast<size_t>(c.b) >= n || cut_body[k] < -1 || cut_body[k] > 1)
      throw Error("checkpoint '" + path + "': contact pair " + std::to_string(k) + " (bodies " + std::to_string(c.a) +
                  ", " + std::to_string(c.b) + ", crushed body " + std::to_string(cut_body[k]) +
                  ") is not one of the model: it needs bodies a < b below " + std::to_string(n) +
                  " and a crushed body of -1 (none), 0 (a) or 1 (b)");
  }
  return s;
}

}  // namespace ice
