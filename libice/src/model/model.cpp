// Model assembly: bodies with exact mass properties, beams, and the derived
// data finalize() computes (docs/theory.md, "Rigid bodies and time
// integration", "Beams").
#include <algorithm>
#include <limits>
#include <cmath>
#include <string>

#include "ice/model.hpp"
#include "ice/state.hpp"
#include "model/water_line.hpp"

namespace ice {

namespace {

// The prism data of p, or sides = 0 when p is not a right prism in
// ConvexPolyhedron::prism's layout (checked to 1e-12 of its size).
PrismShape prism_shape_of(const ConvexPolyhedron& p) {
  PrismShape r;
  const int nv = static_cast<int>(p.vertices.size()), n = nv / 2;
  if (n < 3 || nv != 2 * n || p.faces.size() != static_cast<std::size_t>(n + 2) || p.planes.size() != p.faces.size())
    return r;
  for (int k = 0; k < n; ++k) {
    const int k1 = (k + 1) % n;
    if (p.faces[0].size() != static_cast<std::size_t>(n) || p.faces[1].size() != static_cast<std::size_t>(n) ||
        p.faces[0][k] != n - 1 - k || p.faces[1][k] != n + k ||
        p.faces[2 + k] != std::vector<int>{k, k1, n + k1, n + k})
      return r;
  }
  const Vec3 e = p.planes[1].normal;
  double scale = 0.0;
  for (const Vec3& v : p.vertices) scale = std::max(scale, v.norm());
  const double tol = 1e-12 * scale;
  const double H = (p.vertices[n] - p.vertices[0]).dot(e);
  if (!(H > tol) || (p.planes[0].normal + e).norm() > 1e-12) return r;
  for (int k = 0; k < n; ++k) {
    if ((p.vertices[n + k] - p.vertices[k] - H * e).norm() > tol) return r;
    if (std::abs(p.planes[2 + k].normal.dot(e)) > 1e-12) return r;
  }
  // Bottom cap: area, centroid and second moment by a fan of triangles
  // (for a triangle, integral x x^T dA = A/12 (sum p_i p_i^T + s s^T), s the
  // sum of its corners).
  double area = 0.0;
  Vec3 first = Vec3::Zero();
  const Vec3& o = p.vertices[0];
  for (int k = 1; k + 1 < n; ++k) {
    const double a = 0.5 * (p.vertices[k] - o).cross(p.vertices[k + 1] - o).dot(e);
    area += a;
    first += a * (o + p.vertices[k] + p.vertices[k + 1]) / 3.0;
  }
  if (!(area > 0.0)) return r;
  const Vec3 c = first / area;
  Mat3 J = Mat3::Zero();
  for (int k = 1; k + 1 < n; ++k) {
    const Vec3 q0 = o - c, q1 = p.vertices[k] - c, q2 = p.vertices[k + 1] - c;
    const double a = 0.5 * (q1 - q0).cross(q2 - q0).dot(e);
    const Vec3 s = q0 + q1 + q2;
    J += (a / 12.0) * (q0 * q0.transpose() + q1 * q1.transpose() + q2 * q2.transpose() + s * s.transpose());
  }
  r.sides = n;
  r.axis = e;
  r.height = H;
  r.base_area = area;
  r.base_centroid = c;
  r.base_second_moment = J;
  return r;
}

}  // namespace

int add_body(Model& m, const ConvexPolyhedron& world_shape, double density, BodyKind kind, BodyRole role) {
  if (world_shape.vertices.empty()) throw Error("add_body: empty shape");
  if (!(density > 0.0) && kind != BodyKind::fixed) throw Error("add_body: density must be > 0, got " + std::to_string(density));
  const MassProperties mp = mass_properties(world_shape);
  if (!(mp.volume > 0.0)) throw Error("add_body: shape has zero volume");
  const int id = m.body_count();
  ConvexPolyhedron local = world_shape.transformed(Mat3::Identity(), -mp.centroid);
  double r = 0.0;
  for (const Vec3& v : local.vertices) r = std::max(r, v.norm());
  const bool dynamic = kind == BodyKind::dynamic;
  const double mass = kind == BodyKind::fixed ? 0.0 : density * mp.volume;
  const Mat3 inertia = kind == BodyKind::fixed ? Mat3::Zero() : Mat3(density * mp.inertia);
  m.shape.push_back(std::move(local));
  m.mass.push_back(mass);
  m.inv_mass.push_back(dynamic ? 1.0 / mass : 0.0);
  m.inertia.push_back(inertia);
  m.inv_inertia.push_back(dynamic ? Mat3(inertia.inverse()) : Mat3::Zero());
  m.volume.push_back(mp.volume);
  m.radius.push_back(r);
  m.initial_position.push_back(mp.centroid);
  m.kind.push_back(kind);
  m.role.push_back(role);
  m.structure_of.push_back(-1);
  return id;
}

int add_beam(Model& m, int a, int b, const BeamSection& section) {
  const int n = m.body_count();
  if (a < 0 || b < 0 || a >= n || b >= n || a == b)
    throw Error("add_beam: bad body pair (" + std::to_string(a) + ", " + std::to_string(b) + ")");
  if (a > b) std::swap(a, b);
  if (!(section.area > 0.0) || !(section.i_out > 0.0) || !(section.i_in > 0.0) || !(section.torsion_j > 0.0))
    throw Error("add_beam: beam " + std::to_string(m.beam_count()) + " has a non-positive section constant");
  Beam beam;
  beam.a = a;
  beam.b = b;
  beam.section = section;
  const Vec3 chord = m.initial_position[b] - m.initial_position[a];
  const double L = chord.norm();
  if (!(L > 0.0)) throw Error("add_beam: bodies " + std::to_string(a) + " and " + std::to_string(b) + " share a centroid");
  if (!(beam.section.length > 0.0)) beam.section.length = L;
  const Vec3 e1 = chord / L;
  // Reference for the in-plane normal: vertical unless the chord is nearly vertical.
  const Vec3 ref = std::abs(e1.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  const Vec3 e2 = ref.cross(e1).normalized();
  const Vec3 e3 = e1.cross(e2);
  beam.frame.col(0) = e1;
  beam.frame.col(1) = e2;
  beam.frame.col(2) = e3;
  m.beams.push_back(beam);
  return m.beam_count() - 1;
}

namespace {

// Affine (uniform curvature) estimate of the lattice's bending stiffness per
// unit width for cylindrical bending about y (curvature kappa_xx, all other
// curvatures zero), with unit moduli scale: sum over beams of
// (E I_out L c_x^4 + G J L c_x^2 c_y^2) / plan area.
double lattice_bending_stiffness_x(const Model& m, double E, double G) {
  double sum = 0.0;
  for (const Beam& b : m.beams) {
    const Vec3 e1 = b.frame.col(0);
    const double cx = e1.x(), cy = e1.y();
    const double L = b.section.length;
    sum += E * b.section.i_out * L * cx * cx * cx * cx + G * b.section.torsion_j * L * cx * cx * cy * cy;
  }
  std::vector<char> used(m.body_count(), 0);
  for (const Beam& b : m.beams) used[b.a] = used[b.b] = 1;
  double area = 0.0;
  for (int i = 0; i < m.body_count(); ++i)
    if (used[i]) area += m.volume[i] / m.ice_thickness;
  return area > 0.0 ? sum / area : 0.0;
}

}  // namespace

void finalize(Model& m) {
  const int n = m.body_count();
  const int nb = m.beam_count();
  const BeamMaterial& mat = m.beam_material;
  if (!(mat.youngs_modulus > 0.0)) throw Error("beam material: youngs_modulus must be > 0");
  if (!(mat.poisson_ratio > -1.0 && mat.poisson_ratio < 0.5)) throw Error("beam material: poisson_ratio must be in (-1, 0.5)");
  if (mat.damping_ratio < 0.0) throw Error("beam material: damping_ratio must be >= 0");
  if (!(mat.tensile_strength > 0.0) || !(mat.shear_strength > 0.0)) throw Error("beam material: strengths must be > 0");
  if (!(mat.fracture_energy > 0.0)) throw Error("beam material: fracture_energy must be > 0");

  m.driven_count = static_cast<int>(std::count(m.kind.begin(), m.kind.end(), BodyKind::driven));

  // Beam adjacency (CSR), beams of each body in increasing beam index.
  m.body_beam_start.assign(n + 1, 0);
  for (const Beam& b : m.beams) ++m.body_beam_start[b.a + 1], ++m.body_beam_start[b.b + 1];
  for (int i = 0; i < n; ++i) m.body_beam_start[i + 1] += m.body_beam_start[i];
  m.body_beams.assign(m.body_beam_start[n], -1);
  {
    std::vector<std::int32_t> fill(m.body_beam_start.begin(), m.body_beam_start.end() - 1);
    for (int k = 0; k < nb; ++k) {
      m.body_beams[fill[m.beams[k].a]++] = k;
      m.body_beams[fill[m.beams[k].b]++] = k;
    }
  }

  m.beam_ends.resize(nb);
  for (int k = 0; k < nb; ++k) m.beam_ends[k] = {m.beams[k].a, m.beams[k].b};

  // Faces in the body frame (drag), and the shapes flat (water).
  m.face_start.assign(n + 1, 0);
  m.face_area.clear(), m.face_centroid.clear(), m.face_normal.clear();
  m.vertex_start.assign(n + 1, 0);
  m.vertex.clear(), m.face_loop.clear();
  m.face_loop_start.assign(1, 0);
  for (int i = 0; i < n; ++i) {
    const ConvexPolyhedron& p = m.shape[i];
    m.vertex.insert(m.vertex.end(), p.vertices.begin(), p.vertices.end());
    m.vertex_start[i + 1] = static_cast<int>(m.vertex.size());
    for (std::size_t f = 0; f < p.faces.size(); ++f) {
      const auto& loop = p.faces[f];
      m.face_loop.insert(m.face_loop.end(), loop.begin(), loop.end());
      m.face_loop_start.push_back(static_cast<int>(m.face_loop.size()));
      Vec3 area_vec = Vec3::Zero(), moment = Vec3::Zero();
      const Vec3& o = p.vertices[loop[0]];
      for (std::size_t k = 1; k + 1 < loop.size(); ++k) {
        const Vec3& v1 = p.vertices[loop[k]];
        const Vec3& v2 = p.vertices[loop[k + 1]];
        const Vec3 t = 0.5 * (v1 - o).cross(v2 - o);
        area_vec += t;
        moment += t.norm() * (o + v1 + v2) / 3.0;
      }
      const double A = area_vec.norm();
      m.face_area.push_back(A);
      m.face_centroid.push_back(A > 0.0 ? Vec3(moment / A) : o);
      m.face_normal.push_back(p.planes[f].normal);
    }
    m.face_start[i + 1] = static_cast<int>(m.face_area.size());
  }
  m.prism.resize(n);
  for (int i = 0; i < n; ++i) m.prism[i] = prism_shape_of(m.shape[i]);

  // The tank: the plan extent of every body at t = 0.
  m.tank_min = Vec2::Constant(std::numeric_limits<double>::infinity());
  m.tank_max = -m.tank_min;
  for (int i = 0; i < n; ++i)
    for (const Vec3& v : m.shape[i].vertices) {
      const Vec2 p = (v + m.initial_position[i]).head<2>();
      m.tank_min = m.tank_min.cwiseMin(p);
      m.tank_max = m.tank_max.cwiseMax(p);
    }

  // Beam moduli, optionally calibrated (docs/theory.md, "Beams").
  const double E0 = mat.youngs_modulus;
  const double G0 = E0 / (2.0 * (1.0 + mat.poisson_ratio));
  m.beam_modulus_scale = 1.0;
  if (mat.calibrate && nb > 0) {
    const double h = m.ice_thickness;
    const double D = E0 * h * h * h / (12.0 * (1.0 - mat.poisson_ratio * mat.poisson_ratio));
    const double Dl = lattice_bending_stiffness_x(m, E0, G0);
    if (!(Dl > 0.0)) throw Error("beam material: calibrate needs beams with a component along x");
    m.beam_modulus_scale = D / Dl;
  }
  const double E = E0 * m.beam_modulus_scale, G = G0 * m.beam_modulus_scale;

  m.beam_coef.assign(nb, BeamCoefficients{});
  for (int k = 0; k < nb; ++k) {
    Beam& beam = m.beams[k];
    const BeamSection& s = beam.section;
    BeamCoefficients& c = m.beam_coef[k];
    beam.youngs_modulus = E;
    beam.shear_modulus = G;
    const double L = s.length;
    c.frame0 = beam.frame;
    c.rest_length = (m.initial_position[beam.b] - m.initial_position[beam.a]).norm();
    c.axial = E * s.area / L;
    c.torsion = G * s.torsion_j / L;
    auto bending = [&](double I, double& k1, double& k2) {
      const double phi = 12.0 * E * I / (s.kappa * G * s.area * L * L);
      k1 = E * I * (4.0 + phi) / (L * (1.0 + phi));
      k2 = E * I * (2.0 - phi) / (L * (1.0 + phi));
    };
    bending(s.i_out, c.bend_out1, c.bend_out2);
    bending(s.i_in, c.bend_in1, c.bend_in2);
    // Damping: c = 2 zeta sqrt(k_axial m_red) on the axial mode with the
    // pair's reduced mass; the same ratio beta = c / k_axial multiplies the
    // whole stiffness (stiffness-proportional damping).
    const double inv = m.inv_mass[beam.a] + m.inv_mass[beam.b];
    double m_red = 0.0;
    if (inv > 0.0) {
      m_red = 1.0 / inv;
    } else if (m.mass[beam.a] + m.mass[beam.b] > 0.0) {
      m_red = m.mass[beam.a] * m.mass[beam.b] / (m.mass[beam.a] + m.mass[beam.b]);
    }
    beam.damping_coefficient = 2.0 * mat.damping_ratio * std::sqrt(c.axial * m_red);
    c.damping_time = beam.damping_coefficient / c.axial;
    c.area = s.area;
    c.modulus_out = s.i_out / (0.5 * s.height);
    c.modulus_in = s.i_in / (0.5 * s.width);
    c.torsion_modulus = s.torsion_j / std::min(s.width, s.height);
    c.fracture_energy = mat.fracture_energy * s.width * s.height;
  }

  // Buoyancy potential at t = 0, so the ledger's potential starts at 0.
  m.initial_buoyancy_potential = 0.0;
  if (m.switches.water && m.water.enabled) {
    for (int i = 0; i < n; ++i) {
      if (m.kind[i] != BodyKind::dynamic) continue;
      const Submerged sub = submerged_part(m, i, Mat3::Identity(), m.initial_position[i], [](int, double, const Vec3&, const Vec3&) {});
      m.initial_buoyancy_potential += buoyancy_potential_of(m, sub, Mat3::Identity(), m.initial_position[i]);
    }
  }
}

State initial_state(const Model& m) {
  State s;
  const int n = m.body_count();
  s.position = m.initial_position;
  s.orientation.assign(n, Quat::Identity());
  s.velocity.assign(n, Vec3::Zero());
  s.angular_velocity.assign(n, Vec3::Zero());
  s.bond.assign(m.beam_count(), BondState::intact);
  s.damage.assign(m.beam_count(), 0.0);
  s.cohesive.assign(m.beam_count(), std::array<double, 6>{});
  s.structure_force.assign(m.structures.size(), Vec3::Zero());
  s.structure_moment.assign(m.structures.size(), Vec3::Zero());
  return s;
}

}  // namespace ice

namespace ice {

int escaped_bodies(const Model& m, const State& s) {
  int escaped = 0;
  for (int i = 0; i < m.body_count(); ++i) {
    if (m.kind[i] != BodyKind::dynamic) continue;
    const Vec2 p = s.position[i].head<2>();
    escaped += (p.array() < m.tank_min.array()).any() || (p.array() > m.tank_max.array()).any();
  }
  return escaped;
}

}  // namespace ice
