// assign_thread_shares (thread_shares.hpp).
#include "contact/thread_shares.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include <omp.h>

namespace ice {

namespace {
// Steps between two assignments of the thread shares.
constexpr int share_refresh_steps = 64;
}  // namespace

void assign_thread_shares(const Model& m, const State& s, ContactWorkspace& cw) {
  const int n = m.body_count();
  const int shares = std::clamp(omp_get_max_threads(), 1, 255);
  if (shares == cw.shares && cw.body_share.size() == static_cast<std::size_t>(n) &&
      ++cw.share_age < share_refresh_steps)
    return;
  cw.shares = shares;
  cw.share_age = 0;
  cw.body_share.assign(n, 0);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (int i = 0; i < n; ++i)
    if (cw.need_world[i] && m.kind[i] != BodyKind::fixed) {
      lo = lo.cwiseMin(s.position[i]);
      hi = hi.cwiseMax(s.position[i]);
    }
  if (shares > 1 && (hi - lo).maxCoeff() > 0.0) {
    // Slab boundaries from a histogram of the live pairs by body a's
    // position; a pair that touched at the last step counts ten (a clip),
    // a new one one (most are rejected by a separating plane).
    int axis;
    (hi - lo).maxCoeff(&axis);
    constexpr int bins = 256;
    const double x0 = lo[axis], scale = bins / (hi[axis] - lo[axis]);
    auto bin_of = [&](int i) { return std::clamp(static_cast<int>((s.position[i][axis] - x0) * scale), 0, bins - 1); };
    std::array<std::int64_t, bins> weight{};
    const std::int64_t ncand = static_cast<std::int64_t>(cw.candidates.size());
    for (std::int64_t k = 0; k < ncand; ++k)
      if (cw.live[k]) weight[bin_of(cw.candidates[k].a)] += cw.history_of[k] >= 0 ? 10 : 1;
    std::int64_t total = 0;
    for (const std::int64_t wgt : weight) total += wgt;
    std::array<std::uint8_t, bins> share_of_bin{};
    for (std::int64_t b = 0, before = 0; b < bins; ++b) {
      share_of_bin[b] = static_cast<std::uint8_t>(
          total > 0 ? std::min<std::int64_t>(shares - 1, (2 * before + weight[b]) * shares / (2 * total)) : 0);
      before += weight[b];
    }
    for (int i = 0; i < n; ++i) cw.body_share[i] = share_of_bin[bin_of(i)];
  }
  cw.share_body_start.assign(shares + 1, 0);
  for (int i = 0; i < n; ++i) ++cw.share_body_start[cw.body_share[i] + 1];
  for (int t = 0; t < shares; ++t) cw.share_body_start[t + 1] += cw.share_body_start[t];
  cw.share_bodies.resize(n);
  std::vector<std::int32_t> fill(cw.share_body_start.begin(), cw.share_body_start.end() - 1);
  for (int i = 0; i < n; ++i) cw.share_bodies[fill[cw.body_share[i]]++] = i;
}

}  // namespace ice
