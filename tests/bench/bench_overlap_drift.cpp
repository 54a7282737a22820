// How much a touching pair's overlap changes from step to step in a real
// rubble pile, and how well the last steps predict the next ones: the
// measure of whether the narrow phase could compute a pair's exact overlap
// only every few steps and extrapolate between (docs/performance.md, "What
// is left to gain: the overlaps from step to step"). Not a timing.
//
//   bench_overlap_drift CHECKPOINT [WARMUP] [STEPS]      (defaults 20, 200)
//
// Steps the scene WARMUP steps, then STEPS more, keeping every touching
// pair's elastic overlap volume V and contact area A after each step (the
// pair's history, s.contacts). For the pairs touching at consecutive steps,
// prints one JSON object: per kind (crushed: the pair carries a crushing
// cut; uncut) the relative change per step |X(n+1) - X(n)| / X(n+1) and, for
// k steps ahead, the error of holding X(n) and of extrapolating linearly
// from X(n-1) and X(n), both relative to X(n+k): the 50th, 90th and 99th
// percentiles, and the total error over the total of X (sum |error| /
// sum X(n+k), which weighs each pair by its size, as its force does).
// Steps where the pair's cut moved (it crushed) are counted apart: there
// the overlap would have to be computed anyway.
//
// It also tries an update that follows the bodies' motion instead of time:
// from the exact overlap at step n (volume V, centroid c, area vector S from
// a into b), the volume k steps later is V - S . d, with d the displacement
// of c carried by body b minus that carried by body a (first order in the
// relative motion at the contact), and the contact normal is S turned with
// the crushed body (or with a, for an uncut pair). Its errors (motion_V
// relative to the exact volume; motion_n, the angle to the exact normal
// [rad], its total the mean angle) count the reference steps n at which the
// pair did not yield and its cut did not move up to n + k, as a scheme
// would have to. The centroid's displacement misses the turn of the faces
// about it; face_V is the first-order update that has it: the overlap
// polyhedron built at step n, each face moved by the body whose surface it
// lies on, V + sum over faces of area x normal . displacement of the face's
// centroid (exact for rigid motions to first order in the faces' sweep).
// moment_V is the same to first order from two vectors a pair could keep:
// with S_b = -S and M_b the moment about c of the area vectors of the
// faces on b's surface, V + S_b . d + M_b . theta, theta the rotation of b
// relative to a since step n (axis x angle). centroid_mid and
// centroid_first are the errors of the updated centroid [m] relative to
// the exact centroid's move from x_0 carried by a: the midpoint of x_0
// carried by each body, and the first-order update with the
// OverlapMoments G_A and H_A (x_0 carried by a + R_a [(V I - G_A) d_0 -
// H_A theta_0] / V, d_0 and theta_0 the relative motion in a's frame at
// step n), where the update would be used (its volume within 1 % of the
// reference's, as the narrow phase asks).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "checkpoint_scene.hpp"
#include "ice/step.hpp"
#include "ice/workspace.hpp"

using namespace ice;

namespace {

struct Sample {
  long step;
  double volume, area;
  bool crushed, cut_moved;
};

// Errors of one quantity for one kind of pair.
struct Errors {
  std::vector<double> relative;  // |error| / X
  double sum_error = 0.0, sum_value = 0.0;
  void add(double error, double value) {
    relative.push_back(std::abs(error) / value);
    sum_error += std::abs(error);
    sum_value += value;
  }
  double percentile(double p) {
    if (relative.empty()) return NAN;
    std::sort(relative.begin(), relative.end());
    const std::size_t i = std::min(relative.size() - 1, static_cast<std::size_t>(p * relative.size()));
    return relative[i];
  }
  std::string json() {
    char buf[256];
    std::snprintf(buf, sizeof buf, "{\"n\": %zu, \"p50\": %.3g, \"p90\": %.3g, \"p99\": %.3g, \"total\": %.3g}",
                  relative.size(), percentile(0.5), percentile(0.9), percentile(0.99),
                  sum_value > 0.0 ? sum_error / sum_value : NAN);
    return buf;
  }
};

constexpr int horizons[] = {1, 2, 4, 8, 16};
constexpr int nh = static_cast<int>(sizeof(horizons) / sizeof(horizons[0]));

struct KindErrors {
  Errors change_v, change_a;
  Errors hold_v[nh], hold_a[nh], linear_v[nh], linear_a[nh];
  Errors motion_v[nh], motion_n[nh], face_v[nh], moment_v[nh], centroid_mid[nh], centroid_first[nh];
  long steps = 0, cut_moved = 0;
};

// Body poses at the start of one step (where the narrow phase sees them).
struct Poses {
  std::vector<Vec3> position;
  std::vector<Quat> orientation;
};

// Where the point c, carried by body i from poses p0 to p1, is.
Vec3 carried(const Poses& p0, const Poses& p1, int i, const Vec3& c) {
  return p1.position[i] + p1.orientation[i] * (p0.orientation[i].conjugate() * (c - p0.position[i]));
}

// One face of an overlap polyhedron: its area vector (outward), area
// centroid and the body whose surface it lies on.
struct OverlapFace {
  Vec3 area_vector, centroid;
  int body;
};

// The faces of wa n wb (with the crushed body's cut, if any) and the body
// each lies on: the overlap built by clipping wa with b's planes, a face
// counted as b's when its plane is one of b's (or b's cut).
std::vector<OverlapFace> overlap_faces(const ConvexPolyhedron& wa, const ConvexPolyhedron& wb, int a, int b,
                                       int cut_body, const Plane& cut) {
  std::vector<Plane> b_planes = wb.planes;
  if (cut_body == 1) b_planes.push_back(cut);
  ConvexPolyhedron o = cut_body == 0 ? clip(wa, cut) : wa;
  for (const Plane& p : b_planes) {
    if (o.empty()) break;
    o = clip(o, p);
  }
  std::vector<OverlapFace> faces;
  if (o.empty()) return faces;
  const double scale = std::max(1.0, (o.vertices[0]).cwiseAbs().maxCoeff());
  for (std::size_t f = 0; f < o.faces.size(); ++f) {
    const std::vector<int>& loop = o.faces[f];
    const Vec3& v0 = o.vertices[loop[0]];
    Vec3 area = Vec3::Zero(), moment = Vec3::Zero();
    for (std::size_t j = 1; j + 1 < loop.size(); ++j) {
      const Vec3 &v1 = o.vertices[loop[j]], &v2 = o.vertices[loop[j + 1]];
      const Vec3 tri = 0.5 * (v1 - v0).cross(v2 - v0);
      const double w = tri.dot(o.planes[f].normal);
      area += tri;
      moment += w * (v0 + v1 + v2) / 3.0;
    }
    const double total = area.dot(o.planes[f].normal);
    if (!(total > 0.0)) continue;
    bool on_b = false;
    for (const Plane& p : b_planes)
      on_b = on_b || (p.normal.dot(o.planes[f].normal) > 1.0 - 1e-9 && std::abs(p.offset - o.planes[f].offset) < 1e-9 * scale);
    faces.push_back({area, moment / total, on_b ? b : a});
  }
  return faces;
}

// A touching pair's exact overlap at one step, from its slot.
struct Exact {
  long step;
  int a, b, cut_body;
  double volume;
  Vec3 centroid, area_vector, area_moment;
  bool yielded;
  std::vector<OverlapFace> faces;
  OverlapMoments moments;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 4) {
    std::cerr << "usage: bench_overlap_drift CHECKPOINT [WARMUP] [STEPS]\n";
    return 2;
  }
  try {
    const long warmup = argc > 2 ? std::stol(argv[2]) : 20;
    const long steps = argc > 3 ? std::stol(argv[3]) : 200;
    auto [m, s] = bench::load_checkpoint_scene(argv[1]);
    Workspace w;
    w.resize(m);
    for (long k = 0; k < warmup; ++k) step(m, s, w);
    std::map<std::uint64_t, std::vector<Sample>> pairs;
    std::map<std::uint64_t, std::vector<Exact>> exact;
    std::vector<Poses> poses;
    for (long n = 0; n < steps; ++n) {
      poses.push_back({s.position, s.orientation});
      step(m, s, w);
      for (std::int64_t k : w.contact.active_pairs) {
        const ContactSlot& slot = w.contact.slot[k];
        if (slot.overlap.empty() || !(slot.overlap.area > 0.0)) continue;  // crushed only
        const ContactCandidate& cd = w.contact.candidates[k];
        const std::uint64_t key = (static_cast<std::uint64_t>(cd.a) << 32) | static_cast<std::uint32_t>(cd.b);
        const ContactPair& h = slot.history;
        Plane cut;
        if (h.cut_body >= 0) {
          const int cb = h.cut_body == 0 ? cd.a : cd.b;
          cut.normal = poses.back().orientation[cb] * h.cut_normal;
          cut.offset = h.cut_offset + cut.normal.dot(poses.back().position[cb]);
        }
        const ConvexPolyhedron &wa = w.contact.world[cd.a], &wb = w.contact.world[cd.b];
        OverlapMoments moments;
        if (!slot.result.yielded) {
          UncutOverlap uncut;
          if (h.cut_body >= 0)
            intersect_cut(wa, wb, cut, h.cut_body == 0, bounding_sphere(wa), bounding_sphere(wb), uncut, &moments);
          else
            intersect(wa, wb, moments);
        }
        exact[key].push_back({n, cd.a, cd.b, h.cut_body, slot.overlap.volume, slot.overlap.centroid,
                              slot.overlap.area_vector_a, slot.overlap.area_moment_a, slot.result.yielded,
                              slot.result.yielded ? std::vector<OverlapFace>{}
                                                  : overlap_faces(wa, wb, cd.a, cd.b, h.cut_body, cut),
                              moments});
      }
      for (const ContactPair& h : s.contacts) {
        if (!h.touching || !(h.previous_volume > 0.0) || !(h.previous_area > 0.0)) continue;
        const std::uint64_t key = (static_cast<std::uint64_t>(h.a) << 32) | static_cast<std::uint32_t>(h.b);
        pairs[key].push_back({n, h.previous_volume, h.previous_area, h.cut_body >= 0, h.cut_moved});
      }
    }
    KindErrors kinds[2];  // [0] uncut, [1] crushed
    for (auto& [key, series] : pairs) {
      for (std::size_t i = 0; i + 1 < series.size(); ++i) {
        const Sample &x0 = series[i], &x1 = series[i + 1];
        if (x1.step != x0.step + 1) continue;
        KindErrors& e = kinds[x1.crushed ? 1 : 0];
        ++e.steps;
        if (x1.cut_moved) {
          ++e.cut_moved;
          continue;
        }
        e.change_v.add(x1.volume - x0.volume, x1.volume);
        e.change_a.add(x1.area - x0.area, x1.area);
      }
      // k ahead of sample i, from samples i - 1 and i, with no step missing
      // and no crushing step in between.
      for (std::size_t i = 1; i < series.size(); ++i) {
        const Sample &prev = series[i - 1], &now = series[i];
        if (now.step != prev.step + 1) continue;
        for (int h = 0; h < nh; ++h) {
          const int k = horizons[h];
          if (i + k >= series.size() || series[i + k].step != now.step + k) continue;
          bool clean = true;
          for (int j = 1; j <= k; ++j) clean = clean && !series[i + j].cut_moved;
          if (!clean) continue;
          const Sample& later = series[i + k];
          KindErrors& e = kinds[later.crushed ? 1 : 0];
          e.hold_v[h].add(now.volume - later.volume, later.volume);
          e.hold_a[h].add(now.area - later.area, later.area);
          e.linear_v[h].add(now.volume + k * (now.volume - prev.volume) - later.volume, later.volume);
          e.linear_a[h].add(now.area + k * (now.area - prev.area) - later.area, later.area);
        }
      }
    }
    for (auto& [key, series] : exact) {
      for (std::size_t i = 0; i < series.size(); ++i) {
        const Exact& x0 = series[i];
        for (int h = 0; h < nh; ++h) {
          const int k = horizons[h];
          if (i + k >= series.size() || series[i + k].step != x0.step + k) continue;
          bool clean = true;  // no yield (so no cut moved) from n to n + k - 1
          for (int j = 0; j < k; ++j) clean = clean && !series[i + j].yielded;
          if (!clean || series[i + k].cut_body != x0.cut_body) continue;
          const Exact& later = series[i + k];
          const Poses &p0 = poses[x0.step], &p1 = poses[later.step];
          const Vec3 d = carried(p0, p1, x0.b, x0.centroid) - carried(p0, p1, x0.a, x0.centroid);
          const int turner = x0.cut_body == 1 ? x0.b : x0.a;
          const Vec3 n = p1.orientation[turner] * (p0.orientation[turner].conjugate() * x0.area_vector.normalized());
          KindErrors& e = kinds[x0.cut_body >= 0 ? 1 : 0];
          e.motion_v[h].add(x0.volume - x0.area_vector.dot(d) - later.volume, later.volume);
          double v = x0.volume;
          for (const OverlapFace& f : x0.faces) v += f.area_vector.dot(carried(p0, p1, f.body, f.centroid) - f.centroid);
          e.face_v[h].add(v - later.volume, later.volume);
          Vec3 moment_b = Vec3::Zero();
          for (const OverlapFace& f : x0.faces)
            if (f.body == x0.b) moment_b += (f.centroid - x0.centroid).cross(f.area_vector);
          const Eigen::AngleAxisd turn(p1.orientation[x0.b] * p0.orientation[x0.b].conjugate() *
                                       (p1.orientation[x0.a] * p0.orientation[x0.a].conjugate()).conjugate());
          e.moment_v[h].add(x0.volume - x0.area_vector.dot(d) + moment_b.dot(turn.angle() * turn.axis()) - later.volume,
                            later.volume);
          const Vec3 ca = carried(p0, p1, x0.a, x0.centroid), cb = carried(p0, p1, x0.b, x0.centroid);
          const Quat back = p0.orientation[x0.a] * p1.orientation[x0.a].conjugate();  // a's turn undone
          const Vec3 d0 = back * (cb - ca), theta0 = back * (turn.angle() * turn.axis());
          const double v1 = x0.volume - x0.area_vector.dot(d0) - x0.area_moment.dot(theta0);
          const Vec3 first =
              ca + back.conjugate() *
                       (x0.volume * d0 - x0.moments.translation * d0 - x0.moments.rotation * theta0) / v1;
          const double moved = (later.centroid - ca).norm();
          if (moved > 0.0 && std::abs(v1 - x0.volume) <= 0.01 * x0.volume) {
            e.centroid_mid[h].add((0.5 * (ca + cb) - later.centroid).norm(), moved);
            e.centroid_first[h].add((first - later.centroid).norm(), moved);
          }
          const double cosine = std::clamp(n.dot(later.area_vector.normalized()), -1.0, 1.0);
          e.motion_n[h].add(std::acos(cosine), 1.0);  // (total: the mean angle)
        }
      }
    }
    std::printf("{\"checkpoint\": \"%s\", \"t_s\": %.4f, \"dt_s\": %g, \"warmup\": %ld, \"steps\": %ld, \"pairs\": %zu",
                argv[1], s.time, m.dt, warmup, steps, pairs.size());
    const char* names[2] = {"uncut", "crushed"};
    for (int kind = 0; kind < 2; ++kind) {
      KindErrors& e = kinds[kind];
      std::printf(",\n \"%s\": {\"pair_steps\": %ld, \"cut_moved\": %ld,\n  \"change_per_step\": {\"V\": %s, \"A\": %s}",
                  names[kind], e.steps, e.cut_moved, e.change_v.json().c_str(), e.change_a.json().c_str());
      for (int h = 0; h < nh; ++h)
        std::printf(",\n  \"ahead_%d\": {\"hold_V\": %s, \"hold_A\": %s,\n             \"linear_V\": %s, \"linear_A\": %s,"
                    "\n             \"motion_V\": %s, \"motion_n\": %s, \"face_V\": %s, \"moment_V\": %s,"
                    "\n             \"centroid_mid\": %s, \"centroid_first\": %s}",
                    horizons[h], e.hold_v[h].json().c_str(), e.hold_a[h].json().c_str(), e.linear_v[h].json().c_str(),
                    e.linear_a[h].json().c_str(), e.motion_v[h].json().c_str(), e.motion_n[h].json().c_str(),
                    e.face_v[h].json().c_str(), e.moment_v[h].json().c_str(), e.centroid_mid[h].json().c_str(),
                    e.centroid_first[h].json().c_str());
      std::printf("}");
    }
    std::printf("}\n");
  } catch (const std::exception& e) {
    std::cerr << "bench_overlap_drift: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
