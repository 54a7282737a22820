#include "mesh/region.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Partition_traits_2.h>
#include <CGAL/partition_2.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>

namespace ice::mesh_detail {

std::vector<std::vector<Vec2>> convex_partition(const std::vector<Vec2>& ccw) {
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Traits = CGAL::Partition_traits_2<K>;
  using Polygon = Traits::Polygon_2;
  Polygon poly;
  for (const auto& p : ccw) poly.push_back(Traits::Point_2(p.x(), p.y()));
  std::list<Polygon> parts;
  // The optimal partition is O(n^4); Hertel-Mehlhorn (at most 4x optimal) beyond that.
  if (ccw.size() <= 40)
    CGAL::optimal_convex_partition_2(poly.vertices_begin(), poly.vertices_end(), std::back_inserter(parts));
  else
    CGAL::approx_convex_partition_2(poly.vertices_begin(), poly.vertices_end(), std::back_inserter(parts));
  std::vector<std::vector<Vec2>> out;
  for (const auto& part : parts) {
    std::vector<Vec2> v;
    for (auto it = part.vertices_begin(); it != part.vertices_end(); ++it) v.emplace_back(it->x(), it->y());
    if (signed_area(v) < 0) std::reverse(v.begin(), v.end());
    out.push_back(std::move(v));
  }
  // A fixed order independent of CGAL's list order: by lowest vertex.
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    const Vec2 ma = *std::min_element(a.begin(), a.end(), lex_less);
    const Vec2 mb = *std::min_element(b.begin(), b.end(), lex_less);
    return lex_less(ma, mb);
  });
  return out;
}

namespace {
struct LexKey {
  bool operator()(const Vec2& a, const Vec2& b) const { return lex_less(a, b); }
};
}  // namespace

Region::Region(const Outline& outline) : outer_(outline.outer) {
  const int n = static_cast<int>(outer_.size());
  std::map<Vec2, int, LexKey> index;
  for (int k = 0; k < n; ++k) index[outer_[k]] = k;

  std::vector<std::vector<Vec2>> parts;
  if (is_convex_ccw(outer_, 1e-12)) parts.push_back(outer_);
  else parts = convex_partition(outer_);

  std::map<std::pair<int, int>, int> diagonals;
  for (const auto& part : parts) {
    ConvexPiece piece;
    piece.v = part;
    piece.box = box_of(part);
    const size_t m = part.size();
    for (size_t k = 0; k < m; ++k) {
      const Vec2& p = part[k];
      const Vec2& q = part[(k + 1) % m];
      int lab = label::outline;
      const auto ip = index.find(p), iq = index.find(q);
      const bool on_outline = ip != index.end() && iq != index.end() && (ip->second + 1) % n == iq->second;
      if (!on_outline) {
        const int a = ip == index.end() ? -1 : ip->second, b = iq == index.end() ? -1 : iq->second;
        const auto key = std::minmax(a, b);
        auto it = diagonals.find(key);
        if (it == diagonals.end()) it = diagonals.emplace(key, static_cast<int>(diagonals.size())).first;
        lab = label::diagonal(it->second);
      }
      piece.lines.push_back(ClipLine::through(p, q, lab, true));
    }
    pieces_.push_back(std::move(piece));
  }

  area_ = signed_area(outer_);
  for (size_t j = 0; j < outline.holes.size(); ++j) {
    HoleShape h;
    h.ccw = outline.holes[j];
    if (signed_area(h.ccw) < 0) std::reverse(h.ccw.begin(), h.ccw.end());
    h.box = box_of(h.ccw);
    const size_t m = h.ccw.size();
    for (size_t k = 0; k < m; ++k)
      h.lines.push_back(ClipLine::through(h.ccw[k], h.ccw[(k + 1) % m], label::hole(static_cast<int>(j)), true));
    area_ -= signed_area(h.ccw);
    holes_.push_back(std::move(h));
  }

  // Boundary segments and their bucket grid.
  box_ = box_of(outer_);
  for (int p = 0; p < static_cast<int>(pieces_.size()); ++p)
    for (int l = 0; l < static_cast<int>(pieces_[p].lines.size()); ++l) {
      Segment s;
      s.box.add(pieces_[p].v[l]);
      s.box.add(pieces_[p].v[(l + 1) % pieces_[p].v.size()]);
      s.piece = p, s.line = l;
      segments_.push_back(s);
    }
  for (int h = 0; h < static_cast<int>(holes_.size()); ++h)
    for (size_t l = 0; l < holes_[h].ccw.size(); ++l) {
      Segment s;
      s.box.add(holes_[h].ccw[l]);
      s.box.add(holes_[h].ccw[(l + 1) % holes_[h].ccw.size()]);
      s.hole = h, s.line = static_cast<int>(l);
      segments_.push_back(s);
    }
  grid_ = std::clamp(static_cast<int>(std::ceil(std::sqrt(static_cast<double>(segments_.size())))), 1, 256);
  cell_size_ = (box_.hi - box_.lo) / grid_;
  buckets_.assign(static_cast<size_t>(grid_ * grid_), {});
  auto clampi = [&](double t) { return std::clamp(static_cast<int>(std::floor(t)), 0, grid_ - 1); };
  for (int s = 0; s < static_cast<int>(segments_.size()); ++s) {
    const Box& b = segments_[s].box;
    const int x0 = clampi((b.lo.x() - box_.lo.x()) / cell_size_.x()), x1 = clampi((b.hi.x() - box_.lo.x()) / cell_size_.x());
    const int y0 = clampi((b.lo.y() - box_.lo.y()) / cell_size_.y()), y1 = clampi((b.hi.y() - box_.lo.y()) / cell_size_.y());
    for (int i = x0; i <= x1; ++i)
      for (int j = y0; j <= y1; ++j) buckets_[static_cast<size_t>(i * grid_ + j)].push_back(s);
  }
}

template <class Visit>
bool Region::for_each_segment_near(const Box& b, Visit&& visit) const {
  auto clampi = [&](double t) { return std::clamp(static_cast<int>(std::floor(t)), 0, grid_ - 1); };
  const int x0 = clampi((b.lo.x() - box_.lo.x()) / cell_size_.x()), x1 = clampi((b.hi.x() - box_.lo.x()) / cell_size_.x());
  const int y0 = clampi((b.lo.y() - box_.lo.y()) / cell_size_.y()), y1 = clampi((b.hi.y() - box_.lo.y()) / cell_size_.y());
  for (int i = x0; i <= x1; ++i)
    for (int j = y0; j <= y1; ++j)
      for (int s : buckets_[static_cast<size_t>(i * grid_ + j)])
        if (segments_[s].box.overlaps(b) && !visit(s)) return false;
  return true;
}

std::vector<int> Region::candidates(const Box& b) const {
  std::vector<int> out;
  for_each_segment_near(b, [&](int s) {
    out.push_back(s);
    return true;
  });
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool Region::near_boundary(const Box& b) const {
  return !for_each_segment_near(b, [](int) { return false; });  // stops at the first
}

bool Region::contains(const Vec2& p) const {
  auto inside = [&](const std::vector<Vec2>& v) {
    bool in = false;
    for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
      if ((v[i].y() > p.y()) != (v[j].y() > p.y()) &&
          p.x() < (v[j].x() - v[i].x()) * (p.y() - v[i].y()) / (v[j].y() - v[i].y()) + v[i].x())
        in = !in;
    }
    return in;
  };
  if (!inside(outer_)) return false;
  for (const auto& h : holes_)
    if (inside(h.ccw)) return false;
  return true;
}

std::vector<CellPolygon> Region::clip_cell(const CellPolygon& cell) const {
  const Box cb = box_of(cell.v);
  const std::vector<int> cand = candidates(cb);
  if (cand.empty()) return {cell};
  bool piece_segments = false;
  std::vector<int> holes;
  for (int s : cand) {
    if (segments_[s].piece >= 0) piece_segments = true;
    else holes.push_back(segments_[s].hole);
  }
  holes.erase(std::unique(holes.begin(), holes.end()), holes.end());

  std::vector<CellPolygon> parts;
  if (!piece_segments) {
    parts.push_back(cell);
  } else if (pieces_.size() == 1) {
    // Convex outline: only the edges near the cell can cut it (the cell holds
    // its generator, which lies inside the outline).
    CellPolygon p = cell;
    for (int s : cand) {
      if (segments_[s].piece != 0) continue;
      p = clip(p, pieces_[0].lines[segments_[s].line]);
      if (p.empty()) break;
    }
    if (!p.empty()) parts.push_back(std::move(p));
  } else {
    for (const auto& piece : pieces_) {
      if (!piece.box.overlaps(cb)) continue;
      CellPolygon p = cell;
      for (const auto& line : piece.lines) {
        p = clip(p, line);
        if (p.empty()) break;
      }
      if (!p.empty() && signed_area(p.v) > 0) parts.push_back(std::move(p));
    }
  }
  for (int h : holes)
    for (auto& p : parts) cut_by_hole(p, h);
  parts.erase(std::remove_if(parts.begin(), parts.end(), [](const CellPolygon& p) { return p.empty(); }), parts.end());
  return parts;
}

AreaMoment Region::overlap(const std::vector<Vec2>& convex_ccw) const {
  AreaMoment total;
  CellPolygon poly;
  poly.v = convex_ccw;
  poly.label.assign(convex_ccw.size(), label::unknown);
  const Box b = box_of(convex_ccw);
  auto add = [&](const std::vector<ClipLine>& lines, const Box& box, double sign) {
    if (!box.overlaps(b)) return;
    CellPolygon p = poly;
    for (const auto& l : lines) {
      p = clip(p, l);
      if (p.empty()) return;
    }
    const AreaMoment m = area_moment(p.v);
    total.area += sign * m.area;
    total.first += sign * m.first;
  };
  for (const auto& piece : pieces_) add(piece.lines, piece.box, 1.0);
  for (const auto& h : holes_) add(h.lines, h.box, -1.0);
  return total;
}

bool Region::cut_by_hole(CellPolygon& poly, int j) const {
  const HoleShape& H = holes_[j];
  if (poly.empty() || !box_of(poly.v).overlaps(H.box)) return false;
  const int n = static_cast<int>(poly.v.size());
  auto in_hole = [&](const Vec2& p) {
    for (const auto& l : H.lines)
      if (!(l.side(p) > 0)) return false;
    return true;
  };
  std::vector<char> in(n);
  int count = 0;
  for (int k = 0; k < n; ++k) count += (in[k] = in_hole(poly.v[k]));
  if (count == 0) {
    // The hole may still poke into the cell across one edge (the cut then
    // runs along that edge: nothing to do) or lie wholly inside it.
    bool all = true;
    for (const auto& q : H.ccw) {
      bool inside = true;
      for (int k = 0; k < n && inside; ++k) inside = cross(poly.v[(k + 1) % n] - poly.v[k], q - poly.v[k]) > 0;
      all = all && inside;
    }
    if (all) throw Error("hole " + std::to_string(j) + " is smaller than an element; use smaller elements");
    return false;
  }
  if (count == n) throw Error("an element lies inside hole " + std::to_string(j) + "; use smaller elements");
  int runs = 0, first = -1;
  for (int k = 0; k < n; ++k)
    if (in[k] && !in[(k + n - 1) % n]) ++runs, first = k;
  if (runs != 1)
    throw Error("an element meets hole " + std::to_string(j) + " more than once; use smaller elements");
  int last = first;
  while (in[(last + 1) % n]) last = (last + 1) % n;

  auto crossing = [&](const Vec2& a, const Vec2& b) {
    for (const auto& l : H.lines) {
      const double sa = l.raw(a), sb = l.raw(b);
      if ((sa > 0 && sb > 0) || (sa < 0 && sb < 0) || sa == sb) continue;
      const Vec2 x = intersect(l, a, b);
      const Vec2 d = l.b - l.a;
      const double u = (x - l.a).dot(d) / d.squaredNorm();
      if (u >= -1e-12 && u <= 1 + 1e-12) return x;
    }
    return Vec2(intersect(H.lines[0], a, b));  // unreachable for a convex hole
  };
  const int before = (first + n - 1) % n, after = (last + 1) % n;
  const Vec2 p_in = crossing(poly.v[before], poly.v[first]);
  const Vec2 p_out = crossing(poly.v[last], poly.v[after]);
  CellPolygon out;
  out.v.push_back(p_out);
  out.label.push_back(poly.label[last]);
  for (int k = after; k != first; k = (k + 1) % n) {
    out.v.push_back(poly.v[k]);
    out.label.push_back(poly.label[k]);
  }
  // The vertex before `first` carries the entry edge's label up to p_in.
  out.v.push_back(p_in);
  out.label.push_back(label::hole(j));
  remove_duplicate_vertices(out);
  poly = std::move(out);
  return true;
}

}  // namespace ice::mesh_detail
