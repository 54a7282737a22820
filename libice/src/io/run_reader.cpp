// RunReader: reads run.h5 (layout in docs/file-formats.md).
#include <nlohmann/json.hpp>

#include <algorithm>

#include "ice/run_file.hpp"
#include "ice/util/h5.hpp"

namespace ice {

namespace {

int rows_of(const h5::File& f, const std::string& path) {
  if (!f.exists(path)) return 0;
  const auto dims = f.shape(path);
  return dims.empty() ? 1 : static_cast<int>(dims[0]);
}

// Rows [k, k+1) of a dataset [F x ...]: read whole is wasteful for big
// runs, so select a hyperslab.
template <class T>
std::vector<T> read_row(const h5::File& f, const std::string& path, int k) {
  const auto dims = f.shape(path);
  h5::Handle ds(H5Dopen2(f.id(), path.c_str(), H5P_DEFAULT));
  if (!ds.valid()) throw Error("cannot open dataset '" + path + "' in '" + f.path() + "'");
  std::vector<hsize_t> start(dims.size(), 0), count = dims;
  start[0] = static_cast<hsize_t>(k);
  count[0] = 1;
  size_t n = 1;
  for (size_t i = 1; i < dims.size(); ++i) n *= dims[i];
  std::vector<T> out(n);
  if (n == 0) return out;
  h5::Handle file_space(H5Dget_space(ds.id()));
  H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  h5::Handle mem_space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
  if (H5Dread(ds.id(), h5::native_type<T>(), mem_space.id(), file_space.id(), H5P_DEFAULT, out.data()) < 0)
    throw Error("cannot read frame " + std::to_string(k) + " of '" + path + "' in '" + f.path() + "' (truncated file?)");
  return out;
}

std::vector<Vec3> to_vec3(const std::vector<float>& v) {
  std::vector<Vec3> out(v.size() / 3);
  for (size_t i = 0; i < out.size(); ++i) out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return out;
}

}  // namespace

RunReader::RunReader(const std::string& path) : path_(path) {
  file_ = std::make_unique<h5::File>(h5::File::open_read(path));
  const h5::File& f = *file_;
  if (f.attribute("/", "format") != run_format)
    throw Error("'" + path + "' is not an icesim run file (format attribute '" + f.attribute("/", "format") + "')");
  for (const char* need : {"/case", "/model/mass", "/model/vertex_start", "/model/beams", "/frames/time", "/loads/time"})
    if (!f.exists(need)) throw Error("'" + path + "' is not a complete run file: '" + need + "' is missing");
  bodies_ = rows_of(f, "/model/mass");
  beams_ = rows_of(f, "/model/beams");
  structures_ = rows_of(f, "/model/structure_width");
  if (f.exists("/model/structure_width") && f.shape("/model/structure_width").empty()) structures_ = 1;
  // A killed run may have some frame datasets one row longer than others:
  // count the frames every dataset holds.
  frames_ = rows_of(f, "/frames/time");
  for (const char* p : {"/frames/pushed_length", "/frames/position", "/frames/orientation", "/frames/velocity",
                        "/frames/beam_damage", "/frames/vertex_position", "/frames/triangle_speed",
                        "/frames/triangle_damage", "/frames/angular_velocity", "/frames/step"})
    if (f.exists(p) && !(beams_ == 0 && std::string(p) == "/frames/beam_damage")) frames_ = std::min(frames_, rows_of(f, p));
  samples_ = rows_of(f, "/loads/time");
  for (const char* p : {"/loads/pushed_length", "/loads/broken_beams", "/loads/step"})
    if (f.exists(p)) samples_ = std::min(samples_, rows_of(f, p));
  if (structures_ > 0)
    for (const char* p : {"/loads/force", "/loads/moment"}) samples_ = std::min(samples_, rows_of(f, p));
  for (const auto& [name, v] : energy_terms(EnergyLedger{}))
    if (f.exists("/energy/" + name)) samples_ = std::min(samples_, rows_of(f, "/energy/" + name));
}

RunReader::~RunReader() = default;
RunReader::RunReader(RunReader&&) noexcept = default;
RunReader& RunReader::operator=(RunReader&&) noexcept = default;

std::string RunReader::case_json() const { return file_->read_string("/case"); }
std::string RunReader::status() const { return file_->attribute("/", "status"); }
int RunReader::body_count() const { return bodies_; }

std::vector<ConvexPolyhedron> RunReader::shapes() const {
  const h5::File& f = *file_;
  const auto vstart = f.read<std::int32_t>("/model/vertex_start");
  const auto verts = f.read<double>("/model/vertices");
  const auto fstart = f.read<std::int32_t>("/model/face_start");
  const auto fvstart = f.read<std::int32_t>("/model/face_vertex_start");
  const auto fverts = f.read<std::int32_t>("/model/face_vertices");
  if (vstart.size() != static_cast<size_t>(bodies_) + 1 || fstart.size() != static_cast<size_t>(bodies_) + 1 ||
      verts.size() != 3 * static_cast<size_t>(vstart.back()) || fvstart.back() != static_cast<int>(fverts.size()))
    throw Error("'" + path_ + "': /model shape arrays are inconsistent");
  std::vector<ConvexPolyhedron> out(static_cast<size_t>(bodies_));
  for (int i = 0; i < bodies_; ++i) {
    ConvexPolyhedron& p = out[static_cast<size_t>(i)];
    for (int v = vstart[static_cast<size_t>(i)]; v < vstart[static_cast<size_t>(i) + 1]; ++v)
      p.vertices.emplace_back(verts[3 * static_cast<size_t>(v)], verts[3 * static_cast<size_t>(v) + 1], verts[3 * static_cast<size_t>(v) + 2]);
    for (int fi = fstart[static_cast<size_t>(i)]; fi < fstart[static_cast<size_t>(i) + 1]; ++fi) {
      std::vector<int> loop(fverts.begin() + fvstart[static_cast<size_t>(fi)], fverts.begin() + fvstart[static_cast<size_t>(fi) + 1]);
      // Plane from Newell's normal (robust for any planar loop).
      Vec3 normal = Vec3::Zero(), centre = Vec3::Zero();
      for (size_t k = 0; k < loop.size(); ++k) {
        const Vec3& a = p.vertices.at(static_cast<size_t>(loop[k]));
        const Vec3& b = p.vertices.at(static_cast<size_t>(loop[(k + 1) % loop.size()]));
        normal += a.cross(b);
        centre += a;
      }
      centre /= static_cast<double>(std::max<size_t>(1, loop.size()));
      const double len = normal.norm();
      if (len > 0) normal /= len;
      p.planes.push_back(Plane{normal, normal.dot(centre)});
      p.faces.push_back(std::move(loop));
    }
  }
  return out;
}

std::vector<BodyKind> RunReader::kinds() const {
  std::vector<BodyKind> out;
  for (auto k : file_->read<std::uint8_t>("/model/kind")) out.push_back(static_cast<BodyKind>(k));
  return out;
}
std::vector<BodyRole> RunReader::roles() const {
  std::vector<BodyRole> out;
  for (auto r : file_->read<std::uint8_t>("/model/role")) out.push_back(static_cast<BodyRole>(r));
  return out;
}
std::vector<std::int32_t> RunReader::structure_of() const { return file_->read<std::int32_t>("/model/structure_of"); }
std::vector<double> RunReader::masses() const { return file_->read<double>("/model/mass"); }
std::vector<Vec3> RunReader::initial_positions() const {
  const auto v = file_->read<double>("/model/initial_position");
  std::vector<Vec3> out(v.size() / 3);
  for (size_t i = 0; i < out.size(); ++i) out[i] = Vec3(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
  return out;
}
std::vector<std::array<int, 2>> RunReader::beams() const {
  const auto v = file_->read<std::int32_t>("/model/beams");
  std::vector<std::array<int, 2>> out(v.size() / 2);
  for (size_t i = 0; i < out.size(); ++i) out[i] = {v[2 * i], v[2 * i + 1]};
  return out;
}
std::vector<std::string> RunReader::structure_names() const {
  try {
    return nlohmann::json::parse(file_->read_string("/model/structure_names")).get<std::vector<std::string>>();
  } catch (const nlohmann::json::exception&) {
    throw Error("'" + path_ + "': /model/structure_names is not a JSON array of names");
  }
}
std::vector<double> RunReader::structure_widths() const { return file_->read<double>("/model/structure_width"); }

int RunReader::frame_count() const { return frames_; }
std::vector<double> RunReader::frame_times() const {
  auto t = file_->read<double>("/frames/time");
  t.resize(static_cast<size_t>(frames_));
  return t;
}

RunFrame RunReader::frame(int k) const {
  if (k < 0 || k >= frames_)
    throw Error("'" + path_ + "' has no frame " + std::to_string(k) + " (it has " + std::to_string(frames_) + ")");
  const h5::File& f = *file_;
  RunFrame fr;
  fr.time = read_row<double>(f, "/frames/time", k).at(0);
  fr.pushed_length = read_row<double>(f, "/frames/pushed_length", k).at(0);
  if (bodies_ > 0) {
    fr.position = to_vec3(read_row<float>(f, "/frames/position", k));
    fr.velocity = to_vec3(read_row<float>(f, "/frames/velocity", k));
    const auto q = read_row<float>(f, "/frames/orientation", k);
    for (size_t i = 0; i + 3 < q.size(); i += 4) fr.orientation.emplace_back(q[i], q[i + 1], q[i + 2], q[i + 3]);
  }
  if (beams_ > 0) fr.beam_damage = read_row<float>(f, "/frames/beam_damage", k);
  return fr;
}

LoadRecord RunReader::loads() const {
  const h5::File& f = *file_;
  LoadRecord r;
  const auto S = static_cast<size_t>(samples_);
  r.time = f.read<double>("/loads/time");
  r.pushed_length = f.read<double>("/loads/pushed_length");
  r.broken_beams = f.read<std::int64_t>("/loads/broken_beams");
  r.time.resize(S);
  r.pushed_length.resize(S);
  r.broken_beams.resize(S);
  if (f.exists("/loads/escaped_bodies")) {
    r.escaped_bodies = f.read<std::int64_t>("/loads/escaped_bodies");
    r.escaped_bodies.resize(S);
  }
  r.force.assign(S, {});
  r.moment.assign(S, {});
  if (structures_ > 0) {
    const auto F = f.read<double>("/loads/force");
    const auto M = f.read<double>("/loads/moment");
    const auto ns = static_cast<size_t>(structures_);
    for (size_t s = 0; s < S; ++s)
      for (size_t k = 0; k < ns; ++k) {
        const size_t o = 3 * (s * ns + k);
        r.force[s].emplace_back(F.at(o), F.at(o + 1), F.at(o + 2));
        r.moment[s].emplace_back(M.at(o), M.at(o + 1), M.at(o + 2));
      }
  }
  return r;
}

std::map<std::string, std::vector<double>> RunReader::energy() const {
  std::map<std::string, std::vector<double>> out;
  for (const auto& [name, v] : energy_terms(EnergyLedger{})) {
    const std::string p = "/energy/" + name;
    if (!file_->exists(p)) continue;
    auto data = file_->read<double>(p);
    data.resize(static_cast<size_t>(samples_));
    out[name] = std::move(data);
  }
  return out;
}

}  // namespace ice
