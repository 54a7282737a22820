// What a run split across R MPI ranks would exchange (docs/scaling.md): a
// checkpoint's state cut into R slabs along the drive direction x, each slab
// holding the same number of moving bodies (sorted by x), counted for each
// cut and each rank.
//
//   bench_halo CHECKPOINT [R ...]     (default R = 4 16 64)
//
// One step is taken first, so the contact candidates, their live (may touch)
// and touching flags come from libice's own contact stages on that state.
// The halo width is the reach of a pair, 2 r_max + skin (r_max: largest
// bounding radius of an ice element; skin: the broad phase's Verlet skin):
// no two bodies farther apart in x can become candidates before the next
// rebuild. Fixed bodies (structures, ice cover) never move: every rank holds
// a copy and nothing about them is sent. Prints one JSON object per R (rank
// 0 holds the lowest x: the end at the structure).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numeric>
#include <string>
#include <vector>

#include "checkpoint_scene.hpp"
#include "ice/step.hpp"
#include "ice/workspace.hpp"

using namespace ice;

namespace {

// Bytes per body or interaction per step (doubles; ids as 4-byte ints, pair ids 8 bytes):
//   state of a halo body: id, position 3, orientation 4, velocity 3, angular velocity 3
//   its mid-step velocity estimate (contact damping needs it): id, 6
//   a crossing pair's force and torque on the other rank's body, twice per
//   step (provisional, then final after the damping): pair id, 6
//   a crossing beam's force and torque on its far end: id, 6
constexpr double state_bytes = 4 + 13 * 8, mid_velocity_bytes = 4 + 6 * 8, pair_force_bytes = 2 * (8 + 6 * 8),
                 beam_force_bytes = 4 + 6 * 8;

struct Cut {
  double x = 0;
  long halo_left = 0, halo_right = 0;  // moving bodies within the halo width on each side
  long beams = 0, candidates = 0, live = 0, touching = 0;  // interactions crossing the cut
  double bytes = 0;                                        // both directions
};

struct Stats {
  double mean = 0, max = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  for (double x : v) s.mean += x, s.max = std::max(s.max, x);
  if (!v.empty()) s.mean /= static_cast<double>(v.size());
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench_halo CHECKPOINT [R ...]\n";
    return 2;
  }
  const std::string path = argv[1];
  std::vector<int> ranks;
  for (int k = 2; k < argc; ++k) ranks.push_back(std::stoi(argv[k]));
  if (ranks.empty()) ranks = {4, 16, 64};
  try {
    auto [m, s] = bench::load_checkpoint_scene(path);
    Workspace w;
    w.resize(m);
    step(m, s, w);
    const ContactWorkspace& cw = w.contact;
    const int n = m.body_count();

    double r_max = 0;
    std::vector<int> moving;
    for (int i = 0; i < n; ++i) {
      if (m.role[i] == BodyRole::ice) r_max = std::max(r_max, m.radius[i]);
      if (m.kind[i] != BodyKind::fixed) moving.push_back(i);
    }
    const double halo = 2 * r_max + cw.coeff.skin;
    std::sort(moving.begin(), moving.end(), [&](int a, int b) {
      return s.position[a].x() != s.position[b].x() ? s.position[a].x() < s.position[b].x() : a < b;
    });
    long intact = 0;
    for (auto b : s.bond) intact += b != BondState::broken;
    long live_total = 0, touching_total = 0;
    for (std::size_t k = 0; k < cw.candidates.size(); ++k) {
      live_total += cw.live[k] != 0;
      touching_total += cw.slot_active[k] && cw.slot[k].active;
    }
    std::printf("{\"checkpoint\": \"%s\", \"t_s\": %.3f, \"L_m\": %.3f, \"bodies\": %d, \"moving\": %zu, "
                "\"intact_beams\": %ld, \"candidates\": %zu, \"live\": %ld, \"touching\": %ld, \"r_max_m\": %.4f, "
                "\"skin_m\": %.4f, \"halo_m\": %.4f}\n",
                path.c_str(), s.time, s.pushed_length, n, moving.size(), intact, cw.candidates.size(), live_total,
                touching_total, r_max, cw.coeff.skin, halo);

    for (int R : ranks) {
      const std::size_t nm = moving.size();
      std::vector<int> rank(static_cast<std::size_t>(n), -1);  // -1: fixed, on every rank
      for (std::size_t q = 0; q < nm; ++q) rank[moving[q]] = static_cast<int>(q * R / nm);
      std::vector<Cut> cuts(static_cast<std::size_t>(R - 1));
      for (int c = 0; c + 1 < R; ++c) {
        const std::size_t first_right = (static_cast<std::size_t>(c + 1) * nm + R - 1) / R;
        cuts[c].x = 0.5 * (s.position[moving[first_right - 1]].x() + s.position[moving[first_right]].x());
      }
      // Per rank: what it owns (a pair or beam belongs to the rank of its
      // lower moving body) and the other ranks' bodies it must hold.
      std::vector<double> own_bodies(R, 0), own_beams(R, 0), own_live(R, 0), own_touching(R, 0), ghosts(R, 0),
          sent(R, 0);
      for (int i : moving) own_bodies[rank[i]] += 1;
      long beyond_neighbour = 0;  // interactions between ranks that are not neighbours
      auto crossing = [&](int a, int b, auto&& add) {
        const int ra = rank[a], rb = rank[b];
        if (ra < 0 || rb < 0 || ra == rb) return;
        if (std::abs(ra - rb) > 1) ++beyond_neighbour;
        for (int c = std::min(ra, rb); c < std::max(ra, rb); ++c) add(cuts[c]);
      };
      auto owner = [&](int a, int b) { return rank[a] >= 0 ? rank[a] : rank[b]; };
      for (int k = 0; k < m.beam_count(); ++k) {
        if (s.bond[k] == BondState::broken) continue;
        const int a = m.beams[k].a, b = m.beams[k].b;
        if (owner(a, b) >= 0) own_beams[owner(a, b)] += 1;
        crossing(a, b, [](Cut& cut) { ++cut.beams; });
      }
      for (std::size_t k = 0; k < cw.candidates.size(); ++k) {
        const int a = cw.candidates[k].a, b = cw.candidates[k].b;
        const bool live = cw.live[k] != 0, touching = cw.slot_active[k] && cw.slot[k].active;
        if (owner(a, b) >= 0) {
          own_live[owner(a, b)] += live;
          own_touching[owner(a, b)] += touching;
        }
        crossing(a, b, [&](Cut& cut) {
          ++cut.candidates;
          cut.live += live;
          cut.touching += touching;
        });
      }
      // The halo: moving bodies within the halo width of a cut, sent to the
      // rank across it (a body near two cuts, in a thin slab, goes both ways).
      for (int i : moving) {
        const double x = s.position[i].x();
        for (int c = 0; c + 1 < R; ++c) {
          if (std::abs(x - cuts[c].x) > halo) continue;
          const bool left = rank[i] <= c;
          (left ? cuts[c].halo_left : cuts[c].halo_right) += 1;
          ghosts[left ? c + 1 : c] += 1;
          sent[rank[i]] += state_bytes + mid_velocity_bytes;
        }
      }
      for (int c = 0; c + 1 < R; ++c) {
        Cut& cut = cuts[c];
        const double forces = cut.touching * pair_force_bytes + cut.beams * beam_force_bytes;
        cut.bytes = (cut.halo_left + cut.halo_right) * (state_bytes + mid_velocity_bytes) + forces;
        sent[c] += 0.5 * forces;  // forces go back to whichever side does not own the interaction
        sent[c + 1] += 0.5 * forces;
      }
      std::vector<double> halo_bodies, beams, candidates, live, touching, bytes;
      for (const Cut& cut : cuts) {
        halo_bodies.push_back(static_cast<double>(cut.halo_left + cut.halo_right));
        beams.push_back(static_cast<double>(cut.beams));
        candidates.push_back(static_cast<double>(cut.candidates));
        live.push_back(static_cast<double>(cut.live));
        touching.push_back(static_cast<double>(cut.touching));
        bytes.push_back(cut.bytes);
      }
      const double slab_width = (s.position[moving.back()].x() - s.position[moving.front()].x()) / R;
      auto pr = [](const char* name, const Stats& st, bool last = false) {
        std::printf("\"%s\": [%.1f, %.0f]%s", name, st.mean, st.max, last ? "" : ", ");
      };
      auto share = [&](const std::vector<double>& v) {  // the largest rank's share of the total
        const double total = std::accumulate(v.begin(), v.end(), 0.0);
        return total > 0 ? *std::max_element(v.begin(), v.end()) / total : 0.0;
      };
      std::printf("{\"R\": %d, \"slab_width_m\": %.3f, \"per_cut_mean_max\": {", R, slab_width);
      pr("halo_bodies", stats(halo_bodies));
      pr("beams", stats(beams));
      pr("candidates", stats(candidates));
      pr("live", stats(live));
      pr("touching", stats(touching));
      pr("bytes", stats(bytes), true);
      std::printf("}, \"beyond_neighbour\": %ld, \"per_rank_mean_max\": {", beyond_neighbour);
      pr("ghosts", stats(ghosts));
      pr("bytes_sent", stats(sent), true);
      auto busiest = [](const std::vector<double>& v) { return std::max_element(v.begin(), v.end()) - v.begin(); };
      std::printf("}, \"largest_share\": {\"bodies\": %.4f, \"beams\": %.4f, \"live\": %.4f, \"touching\": %.4f, "
                  "\"ghosts_per_owned\": %.4f}, \"busiest_rank\": {\"live\": %td, \"touching\": %td}}\n",
                  share(own_bodies), share(own_beams), share(own_live), share(own_touching),
                  stats(ghosts).max / (static_cast<double>(nm) / R), busiest(own_live), busiest(own_touching));
    }
  } catch (const std::exception& e) {
    std::cerr << "bench_halo: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
