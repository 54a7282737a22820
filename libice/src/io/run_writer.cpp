// RunWriter: the run file as the run goes (layout in docs/file-formats.md).
#include <algorithm>
#include <cmath>

#include "ice/contact.hpp"
#include "ice/run_file.hpp"
#include "ice/util/h5.hpp"
#include "ice/version.hpp"

namespace ice {

namespace {

const char* const frame_sets[] = {"/frames/time", "/frames/pushed_length", "/frames/step", "/frames/position",
                                  "/frames/orientation", "/frames/velocity", "/frames/angular_velocity",
                                  "/frames/beam_damage", "/frames/vertex_position", "/frames/triangle_speed",
                                  "/frames/triangle_damage"};

}  // namespace

std::vector<std::pair<std::string, double>> energy_terms(const EnergyLedger& e) {
  return {{"kinetic", e.kinetic},
          {"gravity_potential", e.gravity_potential},
          {"buoyancy_potential", e.buoyancy_potential},
          {"beam_elastic", e.beam_elastic},
          {"cohesive_elastic", e.cohesive_elastic},
          {"contact_elastic", e.contact_elastic},
          {"beam_damping", e.beam_damping},
          {"fracture", e.fracture},
          {"drag", e.drag},
          {"contact_damping", e.contact_damping},
          {"contact_plastic", e.contact_plastic},
          {"friction", e.friction},
          {"driven_work", e.driven_work},
          {"external_work", e.external_work},
          {"residual", e.residual}};
}

BodyTriangles body_triangles(const std::vector<ConvexPolyhedron>& shapes) {
  BodyTriangles t;
  t.vertex_start.push_back(0);
  for (size_t i = 0; i < shapes.size(); ++i) {
    const std::int32_t base = t.vertex_start.back();
    for (const auto& f : shapes[i].faces)
      for (size_t k = 1; k + 1 < f.size(); ++k) {
        t.triangles.push_back({base + f[0], base + f[k], base + f[k + 1]});
        t.triangle_body.push_back(static_cast<std::int32_t>(i));
      }
    t.vertex_start.push_back(base + static_cast<std::int32_t>(shapes[i].vertices.size()));
  }
  return t;
}

struct RunWriter::Appenders {
  h5::Appender<double> f_time, f_pushed;
  h5::Appender<std::int64_t> f_step;
  h5::Appender<float> f_position, f_orientation, f_velocity, f_angular, f_damage, f_vertices, f_speed, f_tdamage;
  h5::Appender<double> l_time, l_pushed, l_force, l_moment, l_weight, l_ride_up;
  h5::Appender<std::int64_t> l_step, l_broken, l_escaped;
  std::vector<h5::Appender<double>> energy;
  // Vertex positions need the shapes and the per-triangle body.
  std::vector<ConvexPolyhedron> shapes;
  std::vector<std::int32_t> triangle_body;
  std::vector<std::vector<std::int32_t>> body_beams;
};

RunWriter::RunWriter(const std::string& path, const Model& m, const std::string& case_json, RunWriterOptions options)
    : path_(path), options_(options) {
  file_ = std::make_unique<h5::File>(h5::File::create(path));
  h5::File& f = *file_;
  f.set_attribute("/", "format", run_format);
  f.set_attribute("/", "format_version", std::to_string(run_schema_version));
  f.set_attribute("/", "schema_version", std::to_string(run_schema_version));
  f.set_attribute("/", "code_version", code_version());
  f.set_attribute("/", "code_commit", code_commit());
  f.set_attribute("/", "status", "running");
  f.write_string("/case", case_json);

  bodies_ = m.body_count();
  beams_ = m.beam_count();
  structures_ = static_cast<int>(m.structures.size());

  // /model
  const BodyTriangles tri = body_triangles(m.shape);
  std::vector<double> vertices;
  std::vector<std::int32_t> face_start{0}, face_vertex_start{0}, face_vertices;
  for (const auto& s : m.shape) {
    for (const auto& v : s.vertices) vertices.insert(vertices.end(), {v.x(), v.y(), v.z()});
    for (const auto& face : s.faces) {
      face_vertices.insert(face_vertices.end(), face.begin(), face.end());
      face_vertex_start.push_back(static_cast<std::int32_t>(face_vertices.size()));
    }
    face_start.push_back(static_cast<std::int32_t>(face_vertex_start.size() - 1));
  }
  vertices_ = tri.vertex_start.back();
  triangles_ = static_cast<int>(tri.triangles.size());
  const auto n = static_cast<hsize_t>(bodies_);
  f.write("/model/vertex_start", tri.vertex_start);
  f.write("/model/vertices", vertices, {static_cast<hsize_t>(vertices_), 3});
  f.write("/model/face_start", face_start);
  f.write("/model/face_vertex_start", face_vertex_start);
  f.write("/model/face_vertices", face_vertices);
  std::vector<std::int32_t> triangles;
  for (const auto& t : tri.triangles) triangles.insert(triangles.end(), t.begin(), t.end());
  f.write("/model/triangles", triangles, {static_cast<hsize_t>(triangles_), 3});
  f.write("/model/triangle_body", tri.triangle_body);
  f.write("/model/mass", m.mass);
  f.write("/model/volume", m.volume);
  std::vector<double> inertia, position;
  for (const auto& I : m.inertia)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) inertia.push_back(I(r, c));
  for (const auto& p : m.initial_position) position.insert(position.end(), {p.x(), p.y(), p.z()});
  f.write("/model/inertia", inertia, {n, 3, 3});
  f.write("/model/initial_position", position, {n, 3});
  std::vector<std::uint8_t> kind, role, tri_role, tri_kind;
  for (auto k : m.kind) kind.push_back(static_cast<std::uint8_t>(k));
  for (auto r : m.role) role.push_back(static_cast<std::uint8_t>(r));
  for (auto b : tri.triangle_body) {
    tri_role.push_back(role[static_cast<size_t>(b)]);
    tri_kind.push_back(kind[static_cast<size_t>(b)]);
  }
  f.write("/model/kind", kind);
  f.write("/model/role", role);
  f.write("/model/triangle_role", tri_role);
  f.write("/model/triangle_kind", tri_kind);
  f.write("/model/structure_of", m.structure_of);
  std::vector<std::int32_t> beams;
  std::vector<double> beam_length;
  for (const auto& b : m.beams) {
    beams.insert(beams.end(), {b.a, b.b});
    beam_length.push_back(b.section.length);
  }
  f.write("/model/beams", beams, {static_cast<hsize_t>(beams_), 2});
  f.write("/model/beam_length", beam_length);
  std::string names = "[";
  std::vector<double> widths;
  std::vector<std::uint8_t> types;
  for (size_t i = 0; i < m.structures.size(); ++i) {
    names += (i ? ", \"" : "\"") + m.structures[i].name + "\"";
    widths.push_back(m.structures[i].width);
    types.push_back(static_cast<std::uint8_t>(m.structures[i].type));
  }
  names += "]";
  f.write_string("/model/structure_names", names);
  f.write("/model/structure_width", widths);
  f.write("/model/structure_type", types);
  f.write("/model/ice_thickness", std::vector<double>{m.ice_thickness});
  f.write("/model/ice_density", std::vector<double>{m.ice_density});
  f.write("/model/dt", std::vector<double>{m.dt});
  f.set_attribute("/model", "vertex_positions", options_.vertex_positions ? "1" : "0");

  open_appenders(true);
  app_->shapes = m.shape;
  app_->triangle_body = tri.triangle_body;
  app_->body_beams.resize(n);
  for (int b = 0; b < beams_; ++b) {
    app_->body_beams[static_cast<size_t>(m.beams[static_cast<size_t>(b)].a)].push_back(b);
    app_->body_beams[static_cast<size_t>(m.beams[static_cast<size_t>(b)].b)].push_back(b);
  }
  f.flush();
}

void RunWriter::open_appenders(bool create) {
  h5::File& f = *file_;
  app_ = std::make_unique<Appenders>();
  Appenders& a = *app_;
  const auto n = static_cast<hsize_t>(bodies_), nb = static_cast<hsize_t>(beams_);
  const auto ns = static_cast<hsize_t>(structures_);
  // A row with a zero extent cannot be chunked: such datasets are written
  // as empty fixed arrays instead.
  auto make = [&](auto& app, const std::string& path, std::vector<hsize_t> row, hsize_t chunk) {
    using A = std::decay_t<decltype(app)>;
    const bool empty = std::any_of(row.begin(), row.end(), [](hsize_t r) { return r == 0; });
    if (empty) return;
    app = create ? A(f, path, row, chunk) : A::open(f, path);
  };
  // Frames are large: chunk one frame at a time. Samples are small: many rows per chunk.
  make(a.f_time, "/frames/time", {}, 64);
  make(a.f_pushed, "/frames/pushed_length", {}, 64);
  make(a.f_step, "/frames/step", {}, 64);
  make(a.f_position, "/frames/position", {n, 3}, 1);
  make(a.f_orientation, "/frames/orientation", {n, 4}, 1);
  make(a.f_velocity, "/frames/velocity", {n, 3}, 1);
  make(a.f_angular, "/frames/angular_velocity", {n, 3}, 1);
  make(a.f_damage, "/frames/beam_damage", {nb}, 1);
  if (options_.vertex_positions) {
    make(a.f_vertices, "/frames/vertex_position", {static_cast<hsize_t>(vertices_), 3}, 1);
    make(a.f_speed, "/frames/triangle_speed", {static_cast<hsize_t>(triangles_)}, 1);
    make(a.f_tdamage, "/frames/triangle_damage", {static_cast<hsize_t>(triangles_)}, 1);
  }
  make(a.l_time, "/loads/time", {}, 1024);
  make(a.l_pushed, "/loads/pushed_length", {}, 1024);
  make(a.l_step, "/loads/step", {}, 1024);
  make(a.l_force, "/loads/force", {ns, 3}, 1024);
  make(a.l_moment, "/loads/moment", {ns, 3}, 1024);
  make(a.l_weight, "/loads/supported_weight", {ns}, 1024);
  if (!create && !f.exists("/loads/ride_up_height"))
    throw Error("'" + path_ + "' was written by an older icesim (no /loads/ride_up_height): start the run again, or resume "
                "its checkpoint alone in another folder (a new run file from the checkpoint on)");
  make(a.l_ride_up, "/loads/ride_up_height", {ns}, 1024);
  make(a.l_broken, "/loads/broken_beams", {}, 1024);
  if (!create && !f.exists("/loads/escaped_bodies"))
    throw Error("'" + path_ + "' was written by an older icesim (no /loads/escaped_bodies): start the run again");
  make(a.l_escaped, "/loads/escaped_bodies", {}, 1024);
  energy_names_.clear();
  for (const auto& [name, value] : energy_terms(EnergyLedger{})) {
    energy_names_.push_back(name);
    a.energy.emplace_back();
    make(a.energy.back(), "/energy/" + name, {}, 1024);
  }
  if (create) {
    // Empty placeholders for zero-extent datasets, so readers find every name.
    if (ns == 0) {
      f.write<double>("/loads/force", {}, {0, 0, 3});
      f.write<double>("/loads/moment", {}, {0, 0, 3});
      f.write<double>("/loads/supported_weight", {}, {0, 0});
      f.write<double>("/loads/ride_up_height", {}, {0, 0});
    }
    if (nb == 0) f.write<float>("/frames/beam_damage", {}, {0, 0});
  }
}

std::unique_ptr<RunWriter> RunWriter::reopen(const std::string& path, const Model& m, std::int64_t frames,
                                             std::int64_t samples, RunWriterOptions options) {
  std::unique_ptr<RunWriter> w(new RunWriter());
  w->path_ = path;
  {
    // Check it is a run file of this model before writing to it.
    h5::File probe = h5::File::open_read(path);
    if (probe.attribute("/", "format") != run_format)
      throw Error("'" + path + "' is not an icesim run file");
    if (!probe.exists("/model/mass") || probe.shape("/model/mass") != std::vector<hsize_t>{hsize_t(m.body_count())})
      throw Error("'" + path + "' was written for a different model (body count differs)");
    options.vertex_positions = probe.attribute("/model", "vertex_positions") == "1";
  }
  w->options_ = options;
  w->file_ = std::make_unique<h5::File>(h5::File::open_write(path));
  w->bodies_ = m.body_count();
  w->beams_ = m.beam_count();
  w->structures_ = static_cast<int>(m.structures.size());
  const BodyTriangles tri = body_triangles(m.shape);
  w->vertices_ = tri.vertex_start.back();
  w->triangles_ = static_cast<int>(tri.triangles.size());
  w->open_appenders(false);
  Appenders& a = *w->app_;
  a.shapes = m.shape;
  a.triangle_body = tri.triangle_body;
  a.body_beams.resize(static_cast<size_t>(w->bodies_));
  for (int b = 0; b < w->beams_; ++b) {
    a.body_beams[static_cast<size_t>(m.beams[static_cast<size_t>(b)].a)].push_back(b);
    a.body_beams[static_cast<size_t>(m.beams[static_cast<size_t>(b)].b)].push_back(b);
  }
  if (static_cast<std::int64_t>(a.f_time.rows()) < frames || static_cast<std::int64_t>(a.l_time.rows()) < samples)
    throw Error("'" + path + "' holds fewer frames or samples than the checkpoint expects");
  auto cut = [](auto& app, std::int64_t rows) { app.resize(static_cast<hsize_t>(rows)); };
  // Datasets that were not created (zero extent) have no handle: skip them.
  auto cut_if = [&](auto& app, std::int64_t rows, bool present) {
    if (present) cut(app, rows);
  };
  const bool bodies = w->bodies_ > 0, beams = w->beams_ > 0, structures = w->structures_ > 0;
  cut(a.f_time, frames);
  cut(a.f_pushed, frames);
  cut(a.f_step, frames);
  cut_if(a.f_position, frames, bodies);
  cut_if(a.f_orientation, frames, bodies);
  cut_if(a.f_velocity, frames, bodies);
  cut_if(a.f_angular, frames, bodies);
  cut_if(a.f_damage, frames, beams);
  if (options.vertex_positions) {
    cut_if(a.f_vertices, frames, bodies);
    cut_if(a.f_speed, frames, bodies);
    cut_if(a.f_tdamage, frames, bodies);
  }
  cut(a.l_time, samples);
  cut(a.l_pushed, samples);
  cut(a.l_step, samples);
  cut_if(a.l_force, samples, structures);
  cut_if(a.l_moment, samples, structures);
  cut_if(a.l_weight, samples, structures);
  cut_if(a.l_ride_up, samples, structures);
  cut(a.l_broken, samples);
  cut(a.l_escaped, samples);
  for (auto& e : a.energy) cut(e, samples);
  w->frames_ = frames;
  w->samples_ = samples;
  w->set_status("running");
  w->flush();
  return w;
}

RunWriter::~RunWriter() {
  try {
    if (file_) file_->flush();
  } catch (...) {
  }
}

void RunWriter::write_frame(const Model& m, const State& s) {
  if (!file_) throw Error("internal: run file '" + path_ + "' is closed");
  Appenders& a = *app_;
  const size_t n = static_cast<size_t>(bodies_);
  a.f_time.append(&s.time);
  a.f_pushed.append(&s.pushed_length);
  a.f_step.append(&s.step);
  if (n > 0) {
    std::vector<float> buf(n * 4);
    auto put3 = [&](const std::vector<Vec3>& v, h5::Appender<float>& app) {
      for (size_t i = 0; i < n; ++i)
        for (int c = 0; c < 3; ++c) buf[3 * i + static_cast<size_t>(c)] = static_cast<float>(v[i][c]);
      app.append(buf.data());
    };
    put3(s.position, a.f_position);
    for (size_t i = 0; i < n; ++i) {
      const Quat& q = s.orientation[i];
      buf[4 * i + 0] = static_cast<float>(q.w());
      buf[4 * i + 1] = static_cast<float>(q.x());
      buf[4 * i + 2] = static_cast<float>(q.y());
      buf[4 * i + 3] = static_cast<float>(q.z());
    }
    a.f_orientation.append(buf.data());
    put3(s.velocity, a.f_velocity);
    put3(s.angular_velocity, a.f_angular);
  }
  if (beams_ > 0) {
    std::vector<float> d(static_cast<size_t>(beams_));
    for (size_t b = 0; b < d.size(); ++b) d[b] = static_cast<float>(s.damage[b]);
    a.f_damage.append(d.data());
  }
  if (options_.vertex_positions && n > 0) {
    std::vector<float> v(static_cast<size_t>(vertices_) * 3);
    size_t k = 0;
    for (size_t i = 0; i < n; ++i) {
      const Mat3 R = s.orientation[i].toRotationMatrix();
      for (const auto& p : a.shapes[i].vertices) {
        const Vec3 w = R * p + s.position[i];
        for (int c = 0; c < 3; ++c) v[k++] = static_cast<float>(w[c]);
      }
    }
    a.f_vertices.append(v.data());
    // Per-body fields on the body's triangles: speed and the largest damage of its beams.
    std::vector<float> body_damage(n, 0.0f);
    for (size_t i = 0; i < n; ++i)
      for (auto b : a.body_beams[i]) body_damage[i] = std::max(body_damage[i], static_cast<float>(s.damage[static_cast<size_t>(b)]));
    std::vector<float> speed(a.triangle_body.size()), damage(a.triangle_body.size());
    for (size_t t = 0; t < speed.size(); ++t) {
      const auto b = static_cast<size_t>(a.triangle_body[t]);
      speed[t] = static_cast<float>(s.velocity[b].norm());
      damage[t] = body_damage[b];
    }
    a.f_speed.append(speed.data());
    a.f_tdamage.append(damage.data());
  }
  ++frames_;
}

void RunWriter::write_sample(const Model& m, const State& s) {
  if (!file_) throw Error("internal: run file '" + path_ + "' is closed");
  Appenders& a = *app_;
  a.l_time.append(&s.time);
  a.l_pushed.append(&s.pushed_length);
  a.l_step.append(&s.step);
  if (structures_ > 0) {
    std::vector<double> fbuf, mbuf;
    for (int k = 0; k < structures_; ++k) {
      const Vec3 F = static_cast<size_t>(k) < s.structure_force.size() ? s.structure_force[static_cast<size_t>(k)] : Vec3::Zero();
      const Vec3 M = static_cast<size_t>(k) < s.structure_moment.size() ? s.structure_moment[static_cast<size_t>(k)] : Vec3::Zero();
      fbuf.insert(fbuf.end(), {F.x(), F.y(), F.z()});
      mbuf.insert(mbuf.end(), {M.x(), M.y(), M.z()});
    }
    a.l_force.append(fbuf.data());
    a.l_moment.append(mbuf.data());
    std::vector<double> weight = supported_weight(m, s);
    weight.resize(static_cast<size_t>(structures_), 0.0);
    a.l_weight.append(weight.data());
    std::vector<double> ride_up = ride_up_height(m, s);
    ride_up.resize(static_cast<size_t>(structures_), 0.0);
    a.l_ride_up.append(ride_up.data());
  }
  a.l_broken.append(&s.broken_beams);
  const std::int64_t escaped = escaped_bodies(m, s);
  a.l_escaped.append(&escaped);
  const auto terms = energy_terms(s.energy);
  for (size_t k = 0; k < terms.size(); ++k) a.energy[k].append(&terms[k].second);
  ++samples_;
}

void RunWriter::flush() {
  if (file_) file_->flush();
}

void RunWriter::set_status(const std::string& status) {
  if (!file_) throw Error("internal: run file '" + path_ + "' is closed");
  file_->set_attribute("/", "status", status);
}

void RunWriter::close() {
  if (!file_) return;
  file_->flush();
  app_.reset();
  file_.reset();
}

}  // namespace ice
