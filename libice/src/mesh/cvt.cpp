// make_sheet_mesh: random generators, Lloyd iterations to a centroidal
// Voronoi tessellation clipped to the outline, then the beam lattice.
#include <algorithm>
#include <cmath>
#include <random>

#include "ice/mesh.hpp"
#include "ice/util/memory.hpp"
#include "mesh/lattice.hpp"
#include "mesh/region.hpp"
#include "mesh/voronoi.hpp"

namespace ice {

namespace mesh_detail {
void check_predicate(const std::string& predicate);  // regions.cpp
}

using namespace mesh_detail;

namespace {

// Uniform double in [0, 1) from the top 53 bits: portable, unlike
// std::uniform_real_distribution.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Tessellation {
  std::vector<Vec2> generators;
  std::vector<std::vector<CellPolygon>> parts;
  int iterations = 0;
  double final_move = 0.0;
};

// Clip every Voronoi cell to the region (in parallel; errors are reported
// for the lowest cell index so the message does not depend on threads).
std::vector<std::vector<CellPolygon>> clip_all(const Region& region, const VoronoiDiagram& vd, int n) {
  std::vector<std::vector<CellPolygon>> parts(static_cast<size_t>(n));
  std::vector<std::string> errors(static_cast<size_t>(n));
#pragma omp parallel
  {
    CellPolygon cell;
#pragma omp for schedule(dynamic, 256)
    for (int i = 0; i < n; ++i) {
      try {
        vd.cell(i, cell);
        parts[static_cast<size_t>(i)] = region.clip_cell(cell);
      } catch (const std::exception& e) {
        errors[static_cast<size_t>(i)] = e.what();
      }
    }
  }
  for (const auto& e : errors)
    if (!e.empty()) throw Error(e);
  return parts;
}

// Jittered (stratified) random generators: the bounding box is cut into
// squares of side l, visited in a serpentine order; square k receives
// floor(c_k + u) - floor(c_{k-1} + u) generators, where c_k is the expected
// count so far (area inside the outline / l^2, scaled to sum to n) and u one
// random offset, so exactly n generators are drawn, each uniform in its
// square's part of the outline. Unlike plain uniform sampling this leaves no
// large-scale density fluctuations, which Lloyd's method would remove only
// diffusively (thousands of iterations at 36 709 cells).
std::vector<Vec2> stratified_generators(const Region& region, int n, double l, std::mt19937_64& rng) {
  const Box b = region.box();
  const int nx = std::max(1, static_cast<int>(std::ceil((b.hi.x() - b.lo.x()) / l)));
  const int ny = std::max(1, static_cast<int>(std::ceil((b.hi.y() - b.lo.y()) / l)));
  struct Square {
    Vec2 lo, hi;
    double area;
    Vec2 centroid;
  };
  std::vector<Square> squares;
  double total = 0.0;
  for (int ix = 0; ix < nx; ++ix)
    for (int k = 0; k < ny; ++k) {
      const int iy = ix % 2 == 0 ? k : ny - 1 - k;
      Square s;
      s.lo = Vec2(b.lo.x() + ix * l, b.lo.y() + iy * l);
      s.hi = Vec2(std::min(b.hi.x(), s.lo.x() + l), std::min(b.hi.y(), s.lo.y() + l));
      const AreaMoment m = region.overlap({s.lo, Vec2(s.hi.x(), s.lo.y()), s.hi, Vec2(s.lo.x(), s.hi.y())});
      if (!(m.area > 0)) continue;
      s.area = m.area;
      s.centroid = m.first / m.area;
      total += m.area;
      squares.push_back(s);
    }
  std::vector<Vec2> g;
  g.reserve(static_cast<size_t>(n));
  const double u = unit(rng);
  double cum = 0.0;
  long before = 0;
  for (size_t k = 0; k < squares.size(); ++k) {
    cum += squares[k].area;
    const double c = k + 1 == squares.size() ? n : cum / total * n;
    const long upto = static_cast<long>(std::floor(c + u));
    const auto& s = squares[k];
    for (long j = before; j < upto; ++j) {
      Vec2 p = s.centroid;
      for (int tries = 0; tries < 100000; ++tries) {
        const Vec2 q(s.lo.x() + unit(rng) * (s.hi.x() - s.lo.x()), s.lo.y() + unit(rng) * (s.hi.y() - s.lo.y()));
        if (region.contains(q)) {
          p = q;
          break;
        }
      }
      g.push_back(p);
    }
    before = std::max(before, upto);
  }
  return g;
}

// One evaluation of the CVT energy F = sum_i integral over cell i of
// |p - g_i|^2, its gradient dF/dg_i = 2 m_i (g_i - c_i) and the Lloyd
// displacements c_i - g_i.
struct Evaluation {
  std::vector<Vec2> lloyd;  // c_i - g_i
  std::vector<double> mass; // cell areas m_i
  double energy = 0.0;
  double max_move = 0.0;
};

struct Moments {
  double area = 0.0, second = 0.0;
  Vec2 first = Vec2::Zero();
  void add(const std::vector<Vec2>& v, const Vec2& g) {
    const AreaMoment m = area_moment(v);
    area += m.area;
    first += m.first;
    // Polar second moment about the generator.
    const size_t k = v.size();
    for (size_t a = 0; a < k; ++a) {
      const Vec2 u = v[a] - g, w = v[(a + 1) % k] - g;
      second += cross(u, w) * (u.squaredNorm() + u.dot(w) + w.squaredNorm()) / 12.0;
    }
  }
};

// Cells are built and reduced to their moments in place (no per-cell
// storage); only cells near the boundary are clipped.
Evaluation evaluate(const Region& region, VoronoiDiagram& vd, const std::vector<Vec2>& g) {
  vd.build(g);
  Evaluation e;
  const int n = static_cast<int>(g.size());
  e.lloyd.resize(static_cast<size_t>(n));
  e.mass.resize(static_cast<size_t>(n));
  std::vector<double> energy(static_cast<size_t>(n));
  std::vector<std::string> errors(static_cast<size_t>(n));
#pragma omp parallel
  {
    CellPolygon cell;
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      const Vec2 gi = g[static_cast<size_t>(i)];
      Moments m;
      try {
        vd.cell(i, cell);
        if (!region.near_boundary(box_of(cell.v))) m.add(cell.v, gi);
        else
          for (const auto& p : region.clip_cell(cell)) m.add(p.v, gi);
      } catch (const std::exception& ex) {
        errors[static_cast<size_t>(i)] = ex.what();
      }
      e.mass[static_cast<size_t>(i)] = m.area;
      e.lloyd[static_cast<size_t>(i)] = m.area > 0 ? Vec2(m.first / m.area - gi) : Vec2::Zero();
      energy[static_cast<size_t>(i)] = m.second;
    }
  }
  for (const auto& err : errors)
    if (!err.empty()) throw Error(err);
  for (int i = 0; i < n; ++i) {
    if (!(e.mass[static_cast<size_t>(i)] > 0))
      throw Error("an element generator left the outline (internal meshing failure)");
    e.energy += energy[static_cast<size_t>(i)];
    e.max_move = std::max(e.max_move, e.lloyd[static_cast<size_t>(i)].norm());
  }
  return e;
}

double dot(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double s = 0.0;
  for (size_t i = 0; i < a.size(); ++i) s += a[i].dot(b[i]);
  return s;
}

// Lloyd's fixed point g = c found by L-BFGS on the CVT energy (Liu et al.
// 2009), preconditioned by the Lloyd step (H0 = diag 1 / (2 m_i), so the
// first step and every fallback step are plain Lloyd steps). Backtracking
// (Armijo) keeps the energy decreasing and every generator inside the
// outline. Stops when every generator is within tol * l of its centroid.
Tessellation tessellate(const Region& region, int count, const MeshOptions& opt, double l) {
  Tessellation t;
  std::mt19937_64 rng(opt.seed);
  std::vector<Vec2> x = stratified_generators(region, count, l, rng);
  const size_t n = x.size();
  const double stop = opt.lloyd_tolerance * l;
  constexpr int memory = 8;
  std::vector<std::vector<Vec2>> S, Y;
  std::vector<double> rho;
  VoronoiDiagram vd(region.box());
  Evaluation e = evaluate(region, vd, x);
  auto gradient = [&](const Evaluation& ev) {
    std::vector<Vec2> g(n);
    for (size_t i = 0; i < n; ++i) g[i] = -2.0 * ev.mass[i] * ev.lloyd[i];
    return g;
  };
  std::vector<Vec2> grad = gradient(e);
  int it = 0;
  while (e.max_move >= stop && it < opt.lloyd_max_iterations) {
    // Two-loop recursion.
    std::vector<Vec2> q = grad;
    std::vector<double> alpha(S.size());
    for (int k = static_cast<int>(S.size()) - 1; k >= 0; --k) {
      alpha[k] = rho[k] * dot(S[k], q);
      for (size_t i = 0; i < n; ++i) q[i] -= alpha[k] * Y[k][i];
    }
    for (size_t i = 0; i < n; ++i) q[i] /= 2.0 * e.mass[i];
    for (size_t k = 0; k < S.size(); ++k) {
      const double beta = rho[k] * dot(Y[k], q);
      for (size_t i = 0; i < n; ++i) q[i] += (alpha[k] - beta) * S[k][i];
    }
    std::vector<Vec2> d(n);
    for (size_t i = 0; i < n; ++i) d[i] = -q[i];
    double slope = dot(grad, d);
    if (!(slope < 0)) {  // not a descent direction: restart from the Lloyd step
      S.clear(), Y.clear(), rho.clear();
      d = e.lloyd;
      slope = dot(grad, d);
    }
    // Backtracking line search.
    double step = 1.0;
    bool accepted = false;
    std::vector<Vec2> xn(n);
    Evaluation en;
    for (int tries = 0; tries < 12 && !accepted; ++tries, step *= 0.5) {
      bool inside = true;
      for (size_t i = 0; i < n && inside; ++i) {
        xn[i] = x[i] + step * d[i];
        inside = region.contains(xn[i]);
      }
      if (!inside) continue;
      try {
        en = evaluate(region, vd, xn);
      } catch (const Error&) {
        continue;
      }
      accepted = en.energy <= e.energy + 1e-4 * step * slope;
    }
    if (!accepted) {  // fall back to a plain Lloyd step (always inside for convex cells)
      S.clear(), Y.clear(), rho.clear();
      for (size_t i = 0; i < n; ++i) xn[i] = x[i] + e.lloyd[i];
      en = evaluate(region, vd, xn);
    }
    std::vector<Vec2> gn = gradient(en);
    std::vector<Vec2> s(n), y(n);
    for (size_t i = 0; i < n; ++i) s[i] = xn[i] - x[i], y[i] = gn[i] - grad[i];
    const double sy = dot(s, y);
    if (sy > 1e-12 * std::sqrt(dot(s, s) * dot(y, y))) {
      S.push_back(std::move(s)), Y.push_back(std::move(y)), rho.push_back(1.0 / sy);
      if (static_cast<int>(S.size()) > memory) S.erase(S.begin()), Y.erase(Y.begin()), rho.erase(rho.begin());
    }
    x = std::move(xn);
    e = std::move(en);
    grad = std::move(gn);
    ++it;
  }
  vd.build(x);
  t.parts = clip_all(region, vd, static_cast<int>(n));
  t.generators = std::move(x);
  t.iterations = it;
  t.final_move = e.max_move;
  return t;
}

}  // namespace

double mesh_memory_estimate(double elements) { return 16e6 + 1.6e3 * elements; }

SheetMesh make_sheet_mesh(const Outline& outline, const MeshOptions& opt) {
  validate_outline(outline);
  if (!(opt.thickness > 0) || !std::isfinite(opt.thickness))
    throw Error("thickness must be positive (got " + num(opt.thickness) + " m)");
  if (!(opt.lloyd_tolerance > 0)) throw Error("Lloyd tolerance must be positive");
  if (opt.lloyd_max_iterations < 0) throw Error("Lloyd iteration limit must not be negative");
  for (const auto& [name, predicate] : opt.regions) {
    if (name.empty()) throw Error("a region needs a name");
    check_predicate(predicate);
  }
  const Region region(outline);
  const double area = region.area();
  const Vec2 extent = region.box().hi - region.box().lo;
  if (opt.thickness >= std::min(extent.x(), extent.y()))
    throw Error("thickness " + num(opt.thickness) + " m is not smaller than the sheet (" +
                num(std::min(extent.x(), extent.y())) + " m across)");

  int n = 0;
  if (opt.elements != 0) {
    if (opt.elements < 2) throw Error("at least 2 elements are needed (got " + std::to_string(opt.elements) + ")");
    n = opt.elements;
  } else if (opt.element_size != 0) {
    if (!(opt.element_size > 0) || !std::isfinite(opt.element_size))
      throw Error("element size must be positive (got " + num(opt.element_size) + " m)");
    const double nn = std::round(area / (opt.element_size * opt.element_size));
    if (nn < 2) throw Error("element size " + num(opt.element_size) + " m gives fewer than 2 elements");
    if (nn > 1e8) throw Error("element size " + num(opt.element_size) + " m gives more than 1e8 elements");
    n = static_cast<int>(nn);
  } else {
    throw Error("give either the number of elements or the element size");
  }
  const double need = mesh_memory_estimate(n), have = physical_memory_bytes();
  if (have > 0.0 && need > have)
    throw Error(std::to_string(n) + " elements need about " + bytes_text(need) + " of memory to mesh (" +
                bytes_text(mesh_memory_estimate(1) - mesh_memory_estimate(0)) + " per element), more than this machine's " +
                bytes_text(have) + ": use fewer elements");

  // Split cells (non-convex outlines only) add elements: lower the
  // generator count until the element count is n.
  int generators = n;
  Tessellation t;
  Lattice lat;
  const double l = std::sqrt(area / n);
  for (int attempt = 0;; ++attempt) {
    t = tessellate(region, generators, opt, std::sqrt(area / generators));
    lat = build_lattice(t.parts, 1e-6 * l, static_cast<int>(outline.holes.size()));
    const int got = static_cast<int>(lat.cells.size());
    if (got == n) break;
    if (attempt >= 8 && opt.elements == 0) break;  // --element-size: n is a target, not a promise
    if (attempt >= 8)
      throw Error("could not split this non-convex outline into exactly " + std::to_string(n) +
                  " convex elements (got " + std::to_string(got) + "); try another count or --element-size");
    generators += n - got;
    if (generators < 2) throw Error("too few elements for this non-convex outline");
  }

  SheetMesh m;
  m.thickness = opt.thickness;
  m.outline = outline;
  for (size_t j = 0; j < outline.holes.size(); ++j) {
    // Fewer than 6 cells around a hole would mesh it as a triangle or so.
    if (lat.holes[j].size() < 6)
      throw Error("hole " + std::to_string(j) + " is met by only " + std::to_string(lat.holes[j].size()) +
                  " cell edges; use smaller elements (at least 6 around the hole)");
    m.outline.holes[j] = lat.holes[j];
  }
  m.cells = std::move(lat.cells);
  m.generators = std::move(t.generators);
  m.on_boundary = std::move(lat.on_boundary);
  m.beam_cells = std::move(lat.beam_cells);
  m.beam_edges = std::move(lat.beam_edges);
  m.cell_generator = std::move(lat.cell_generator);
  m.seed = opt.seed;
  m.lloyd_iterations = t.iterations;
  m.lloyd_final_move = t.final_move;
  for (const auto& [name, predicate] : opt.regions) m.regions[name] = select_cells(m, predicate);
  return m;
}

}  // namespace ice
