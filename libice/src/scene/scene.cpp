// Scene assembly: ice prisms at the floating draft, the driven band, the
// static ice cover and the structures as fixed convex bodies.
#include "ice/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ice/time_step.hpp"
#include "ice/util/format.hpp"
#include "ice/util/memory.hpp"

namespace ice {

namespace {

struct Extent {
  double x_min = std::numeric_limits<double>::infinity(), x_max = -std::numeric_limits<double>::infinity();
  double y_min = std::numeric_limits<double>::infinity(), y_max = -std::numeric_limits<double>::infinity();
};

Extent extent_of(const SheetMesh& mesh) {
  Extent e;
  for (const auto& cell : mesh.cells)
    for (const auto& v : cell) {
      e.x_min = std::min(e.x_min, v.x()), e.x_max = std::max(e.x_max, v.x());
      e.y_min = std::min(e.y_min, v.y()), e.y_max = std::max(e.y_max, v.y());
    }
  return e;
}

double draft_of(const Case& c) { return c.ice_density / c.water.density * c.ice_thickness; }

// A box in a rotated frame: local x in [0, a], y in [-b/2, b/2], z in [-t, 0],
// world = R local + origin.
ConvexPolyhedron rotated_slab(const Mat3& R, const Vec3& origin, double a, double b, double t) {
  return ConvexPolyhedron::box(Vec3(0, -b / 2, -t), Vec3(a, b / 2, 0)).transformed(R, origin);
}

}  // namespace

std::vector<std::string> scene_warnings(const Case& c, const Model& m) {
  std::vector<std::string> warnings;
  if (m.structures.empty()) return warnings;
  const bool pushed = c.drive.enabled && c.drive.speed > 0.0;
  if (!pushed)
    warnings.push_back(std::string(c.drive.enabled ? "drive.speed = 0" : "drive.enabled = false") +
                       ": the sheet is not pushed, so the ice only reaches a structure by drifting");
  // Plan extents across and along the drive direction (horizontal part).
  Vec3 along(c.drive.direction.x(), c.drive.direction.y(), 0.0);
  if (along.norm() < 1e-12) along = Vec3(-1, 0, 0);
  along.normalize();
  const Vec3 across(along.y(), -along.x(), 0.0);  // (+y for the default drive in -x)
  struct Span {
    double lo = INFINITY, hi = -INFINITY;
    void add(double v) { lo = std::min(lo, v), hi = std::max(hi, v); }
  };
  Span sheet_across, sheet_along;
  const int n = m.body_count();
  for (int i = 0; i < n; ++i) {
    if (m.role[i] != BodyRole::ice) continue;
    for (const Vec3& v : m.shape[i].vertices) {  // (every body starts unrotated)
      const Vec3 x = v + m.initial_position[i];
      sheet_across.add(x.dot(across));
      sheet_along.add(x.dot(along));
    }
  }
  for (const Structure& st : m.structures) {
    // (the ice cover stands beside the strip by design)
    if (!st.bodies.empty() && m.role[st.bodies.front()] == BodyRole::ice_cover) continue;
    Span across_s;
    double along_sum = 0.0;  // (the structure's middle along the drive: a plane's toe may reach under the sheet)
    std::size_t vertices = 0;
    std::int64_t inside = 0;
    for (int b : st.bodies) {
      const ConvexPolyhedron world = m.shape[b].transformed(Mat3::Identity(), m.initial_position[b]);
      for (const Vec3& x : world.vertices) across_s.add(x.dot(across)), along_sum += x.dot(along), ++vertices;
      for (int i = 0; i < n; ++i) {
        if (m.role[i] != BodyRole::ice) continue;
        bool in = true;
        for (const Plane& pl : world.planes) in = in && pl.signed_distance(m.initial_position[i]) < 0.0;
        inside += in;
      }
    }
    if (inside > 0)
      warnings.push_back(std::to_string(inside) + " ice elements start inside structure '" + st.name +
                         "' (their centroids are within it at t = 0): place it beside the sheet, "
                         "or cut the sheet round it");
    if (across_s.hi < sheet_across.lo || across_s.lo > sheet_across.hi)
      warnings.push_back("structure '" + st.name + "' is beside the path of the sheet (across the drive from " +
                         fmt(across_s.lo, 4) + " to " + fmt(across_s.hi, 4) + " m, the sheet from " +
                         fmt(sheet_across.lo, 4) + " to " + fmt(sheet_across.hi, 4) + " m): the ice will not reach it");
    else if (pushed && vertices > 0 && along_sum / static_cast<double>(vertices) < sheet_along.lo)
      warnings.push_back("structure '" + st.name + "' is behind the sheet: drive.direction pushes the ice away from it");
  }
  return warnings;
}

double run_memory_estimate(double elements) { return 32e6 + 12e3 * elements; }

namespace {
// Refuses a run the machine cannot hold, before any of it is made.
void require_run_memory(double elements) {
  const double need = run_memory_estimate(elements), have = physical_memory_bytes();
  if (have > 0.0 && need > have)
    throw Error("a run of " + fmt(elements) + " elements needs about " + bytes_text(need) + " of memory (" +
                bytes_text(run_memory_estimate(1) - run_memory_estimate(0)) +
                " per element), more than this machine's " + bytes_text(have) + ": use fewer elements");
}
}  // namespace

SheetMesh case_mesh(const Case& c) {
  SheetMesh mesh;
  if (!c.mesh.file.empty()) {
    mesh = read_mesh(c.mesh.file);
    if (std::abs(mesh.thickness - c.ice_thickness) > 1e-9 * c.ice_thickness)
      throw Error("mesh '" + c.mesh.file + "' has thickness " + fmt(mesh.thickness) + " m but the case's ice.thickness is " +
                  fmt(c.ice_thickness) + " m");
    return mesh;
  }
  const Outline outline = c.mesh.shape == "rect"   ? rect_outline(c.mesh.width, c.mesh.length)
                          : c.mesh.shape == "disc" ? disc_outline(c.mesh.radius)
                                                   : ring_outline(c.mesh.inner_radius, c.mesh.radius);
  // (before meshing, which would take long for a run too large anyway)
  const double pi = 3.141592653589793;
  const double r = c.mesh.radius, ri = c.mesh.inner_radius;
  const double area = c.mesh.shape == "rect"   ? c.mesh.width * c.mesh.length
                      : c.mesh.shape == "disc" ? pi * r * r
                                               : pi * (r * r - ri * ri);
  const double size = c.mesh.options.element_size;
  const double elements = c.mesh.options.elements > 0 ? c.mesh.options.elements
                          : size > 0                  ? std::round(area / (size * size))
                                                      : 0.0;
  require_run_memory(elements);
  return make_sheet_mesh(outline, c.mesh.options);
}

namespace {
// A mesh region by name, or else a select_cells predicate.
std::vector<int> region_cells(const SheetMesh& mesh, const std::string& region, const char* key) {
  const auto it = mesh.regions.find(region);
  if (it != mesh.regions.end()) return it->second;
  try {
    return select_cells(mesh, region);
  } catch (const Error& e) {
    std::string names;
    for (const auto& [name, cells] : mesh.regions) names += (names.empty() ? "" : ", ") + name;
    throw Error(std::string("key '") + key + "' = '" + region + "' is neither a mesh region (" +
                (names.empty() ? "the mesh has none" : names) + ") nor a cell predicate: " + e.what());
  }
}
}  // namespace

std::vector<int> driven_cells(const Case& c, const SheetMesh& mesh) {
  std::vector<int> out;
  if (!c.drive.enabled) return out;
  if (!c.drive.region.empty()) {
    out = region_cells(mesh, c.drive.region, "drive.region");
  } else {
    const Extent e = extent_of(mesh);
    const double tol = 1e-9 * std::max(1.0, e.x_max - e.x_min);
    for (int i = 0; i < mesh.cell_count(); ++i) {
      const auto& cell = mesh.cells[static_cast<size_t>(i)];
      bool take = false;
      if (c.drive.band > 0) {
        take = mesh.cell_centroid(i).x() >= e.x_max - c.drive.band;
      } else {
        for (const auto& v : cell) take = take || v.x() >= e.x_max - tol;
      }
      if (take) out.push_back(i);
    }
  }
  std::sort(out.begin(), out.end());
  if (out.empty()) throw Error("the drive selects no cells (drive.band / drive.region); set drive.enabled = false to push nothing");
  for (int i : out)
    if (i < 0 || i >= mesh.cell_count()) throw Error("drive region has cell " + std::to_string(i) + " outside the mesh");
  return out;
}

Model build_model(const Case& c, const SheetMesh& mesh, SceneSummary* summary) {
  require_run_memory(static_cast<double>(mesh.cells.size()));
  if (mesh.cells.empty()) throw Error("the mesh has no cells");
  if (std::abs(mesh.thickness - c.ice_thickness) > 1e-9 * c.ice_thickness)
    throw Error("the mesh has thickness " + fmt(mesh.thickness) + " m but the case's ice.thickness is " +
                fmt(c.ice_thickness) + " m");
  Model m;
  m.ice_density = c.ice_density;
  m.ice_thickness = c.ice_thickness;
  m.gravity = c.gravity;
  m.drive_velocity = c.drive.enabled ? Vec3(c.drive.speed * c.drive.direction) : Vec3::Zero();
  m.dt = c.dt;
  m.beam_material = c.beams;
  m.contact = c.contact;
  m.water = c.water;
  m.switches.gravity = c.gravity > 0;
  m.switches.water = c.water.enabled;
  m.switches.fracture = c.fracture;
  m.switches.contact = c.contact_enabled;

  const double h = c.ice_thickness, draft = draft_of(c);
  // The floating position; the moving sheet may start raised by initial_heave.
  const double z_bottom = c.water.surface_z - draft, z_sheet = z_bottom + c.initial_heave;
  const Extent e = extent_of(mesh);

  // Ice elements: body i = cell i.
  const std::vector<int> driven = driven_cells(c, mesh);
  std::vector<char> is_driven(mesh.cells.size(), 0);
  for (int i : driven) is_driven[static_cast<size_t>(i)] = 1;
  std::vector<char> is_held(mesh.cells.size(), 0);
  if (!c.hold_region.empty())
    for (int i : region_cells(mesh, c.hold_region, "hold.region")) {
      if (is_driven[static_cast<size_t>(i)]) throw Error("cell " + std::to_string(i) + " is both driven and held (drive / hold.region)");
      is_held[static_cast<size_t>(i)] = 1;
    }
  for (size_t i = 0; i < mesh.cells.size(); ++i)
    add_body(m, ConvexPolyhedron::prism(mesh.cells[i], z_sheet, z_sheet + h), c.ice_density,
             is_driven[i] ? BodyKind::driven : is_held[i] ? BodyKind::fixed : BodyKind::dynamic, BodyRole::ice);
  for (int k = 0; k < mesh.beam_count(); ++k)
    add_beam(m, mesh.beam_cells[static_cast<size_t>(k)][0], mesh.beam_cells[static_cast<size_t>(k)][1], mesh.beam_section(k));

  auto add_structure = [&](const std::string& name, StructureType type, double width,
                           const std::vector<ConvexPolyhedron>& parts, BodyRole role) {
    Structure s;
    s.name = name;
    s.type = type;
    s.width = width;
    const int index = static_cast<int>(m.structures.size());
    for (const auto& p : parts) {
      const int id = add_body(m, p, c.ice_density, BodyKind::fixed, role);
      m.structure_of[static_cast<size_t>(id)] = index;
      s.bodies.push_back(id);
    }
    m.structures.push_back(std::move(s));
  };

  // Structures at the x_min end. Each is placed so that its surface is
  // `gap` in front of the ice edge at the depth of the ice bottom.
  const double sheet_width = e.y_max - e.y_min;
  for (const StructureSpec& st : c.structures) {
    const double top = c.water.surface_z + st.top, bottom = c.water.surface_z + st.bottom;
    const double width = st.width > 0 ? st.width : sheet_width;
    if (st.type == StructureType::inclined_plane) {
      const double a = st.angle_deg * pi / 180, ta = std::tan(a);
      // Surface: x(z) = x_edge - gap - (z - z_bottom) / tan(a), rising towards -x.
      const double x_top = e.x_min - st.gap - (top - z_bottom) / ta;
      const Vec3 down(std::cos(a), 0, -std::sin(a)), across(0, 1, 0), normal(std::sin(a), 0, std::cos(a));
      Mat3 R;
      R.col(0) = down, R.col(1) = across, R.col(2) = normal;
      const double slope_length = (top - bottom) / std::sin(a);
      add_structure(st.name, st.type, width, {rotated_slab(R, Vec3(x_top, st.y, top), slope_length, width, st.thickness)},
                    BodyRole::structure);
    } else if (st.type == StructureType::wall) {
      const double face = e.x_min - st.gap;
      add_structure(st.name, st.type, width,
                    {ConvexPolyhedron::box(Vec3(face - st.thickness, st.y - width / 2, bottom), Vec3(face, st.y + width / 2, top))},
                    BodyRole::structure);
    } else {  // cone: upward-breaking (radius shrinks upwards), a faceted frustum
      const double a = st.angle_deg * pi / 180, ta = std::tan(a);
      auto radius = [&](double z) { return st.waterline_radius - (z - c.water.surface_z) / ta; };
      // Facets tangent to the true cone; one facet faces +x, towards the sheet.
      const double x_axis = st.centred ? st.x : e.x_min - st.gap - radius(z_bottom);
      const double stretch = 1.0 / std::cos(pi / st.segments);
      std::vector<Vec3> pts;
      for (int k = 0; k < st.segments; ++k) {
        const double t = 2 * pi * (k + 0.5) / st.segments;
        for (double z : {bottom, top})
          pts.emplace_back(x_axis + stretch * radius(z) * std::cos(t), st.y + stretch * radius(z) * std::sin(t), z);
      }
      add_structure(st.name, st.type, 2 * st.waterline_radius, {ConvexPolyhedron::from_points(pts)}, BodyRole::structure);
    }
  }

  // Static ice cover beside the moving strip (fixed boxes at the same draft),
  // from `ahead` past the sheet's edge (beside the structures) to its far end.
  if (c.ice_cover.enabled) {
    const double gap = c.ice_cover.gap > 0 ? c.ice_cover.gap : h;
    const double x0 = e.x_min - c.ice_cover.ahead;
    const double length = e.x_max - x0, piece = length / c.ice_cover.blocks;
    for (int side = 0; side < 2; ++side) {
      const double y0 = side == 0 ? e.y_max + gap : e.y_min - gap - c.ice_cover.width;
      std::vector<ConvexPolyhedron> parts;
      for (int k = 0; k < c.ice_cover.blocks; ++k)
        parts.push_back(ConvexPolyhedron::box(Vec3(x0 + k * piece, y0, z_bottom),
                                              Vec3(x0 + (k + 1) * piece, y0 + c.ice_cover.width, z_bottom + h)));
      add_structure(side == 0 ? "ice_cover_left" : "ice_cover_right", StructureType::ice_cover, length, parts,
                    BodyRole::ice_cover);
    }
  }

  finalize(m);

  if (summary) {
    *summary = SceneSummary{};
    summary->ice_bodies = mesh.cell_count();
    summary->driven_bodies = static_cast<int>(driven.size());
    for (auto r : m.role) {
      if (r == BodyRole::ice_cover) ++summary->cover_bodies;
      if (r == BodyRole::structure) ++summary->structure_bodies;
    }
    summary->beams = m.beam_count();
    summary->element_size = mesh.element_size();
    summary->draft = draft;
    summary->sheet_x_min = e.x_min, summary->sheet_x_max = e.x_max;
    summary->sheet_y_min = e.y_min, summary->sheet_y_max = e.y_max;
  }
  return m;
}

std::vector<Vec3> external_forces(const Case& c, const SheetMesh& mesh, const Model& m) {
  std::vector<Vec3> f;
  if (c.loads.empty()) return f;
  f.assign(static_cast<size_t>(m.body_count()), Vec3::Zero());
  for (size_t k = 0; k < c.loads.size(); ++k) {
    const std::string key = "loads." + std::to_string(k) + ".region";
    const auto cells = region_cells(mesh, c.loads[k].region, key.c_str());
    if (cells.empty()) throw Error("key '" + key + "' = '" + c.loads[k].region + "' selects no cells");
    for (int i : cells) f[static_cast<size_t>(i)] += c.loads[k].force / static_cast<double>(cells.size());
  }
  return f;
}

TimeStepChoice choose_time_step(const Case& c, Model& m, bool force) {
  TimeStepChoice t;
  t.limit = stable_time_step(m);
  if (!(t.limit > 0) || !std::isfinite(t.limit)) {
    // Nothing limits the step (no beams, no contact): use the case's dt or a frame interval fraction.
    t.limit = std::numeric_limits<double>::infinity();
    if (c.dt > 0) {
      t.dt = c.dt;
    } else {
      throw Error("no stable time step limit (no beams or contacts): set time.dt explicitly");
    }
  } else if (c.dt > 0) {
    t.dt = c.dt;
    if (t.dt > t.limit && !force)
      throw Error("time.dt = " + fmt(c.dt) + " s is above the stable limit " + fmt(t.limit) + " s (estimate, " +
                  fmt(c.dt / t.limit) + " x the limit); use a smaller dt, \"auto\" (" + fmt(c.safety_factor) +
                  " x the limit) or --force");
  } else {
    t.automatic = true;
    t.dt = c.safety_factor * t.limit;
  }
  m.dt = t.dt;
  return t;
}

}  // namespace ice
