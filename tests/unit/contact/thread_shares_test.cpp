// assign_thread_shares: every body in exactly one share, the shares slabs of
// space balanced by their pairs' expected cost, kept for a while and
// assigned again when the thread count changes; the share loops' look-ahead.
#include <catch2/catch.hpp>
#include <omp.h>

#include <algorithm>
#include <vector>

#include "contact/thread_shares.hpp"
#include "scene.hpp"

using namespace ice;
using ice::test::put_body;

namespace {

// n unit cubes in a row along x (spacing 1.5 m), a fixed one far off, and
// one live candidate per neighbouring pair (i, i + 1); the pairs of bodies
// with index >= touching_from had a history (touched at the last step).
struct Row {
  Model m;
  State s;
  ContactWorkspace cw;
  Row(int n, int touching_from) {
    for (int i = 0; i < n; ++i)
      put_body(m, s, ConvexPolyhedron::box(Vec3(1.5 * i, 0, 0), Vec3(1.5 * i + 1, 1, 1)), 900.0, BodyKind::dynamic,
               BodyRole::ice);
    put_body(m, s, ConvexPolyhedron::box(Vec3(-100, 0, 0), Vec3(-99, 1, 1)), 0.0, BodyKind::fixed,
             BodyRole::structure);
    cw.need_world.assign(m.body_count(), 0);
    for (int i = 0; i + 1 < n; ++i) {
      cw.candidates.push_back({i, i + 1, -1});
      cw.live.push_back(1);
      cw.history_of.push_back(i >= touching_from ? 0 : -1);
      cw.need_world[i] = cw.need_world[i + 1] = 1;
    }
  }
  // The expected cost of each share's pairs (by body a), as the assignment weighs them.
  std::vector<int> share_cost() const {
    std::vector<int> cost(cw.shares, 0);
    for (std::size_t k = 0; k < cw.candidates.size(); ++k)
      cost[cw.body_share[cw.candidates[k].a]] += cw.history_of[k] >= 0 ? 10 : 1;
    return cost;
  }
};

// The bodies of each share listed once, ascending, and matching body_share.
void check_partition(const Model& m, const ContactWorkspace& cw) {
  REQUIRE(static_cast<int>(cw.share_body_start.size()) == cw.shares + 1);
  CHECK(cw.share_body_start.front() == 0);
  CHECK(cw.share_body_start.back() == m.body_count());
  std::vector<int> seen(m.body_count(), 0);
  for (int t = 0; t < cw.shares; ++t)
    for (int e = cw.share_body_start[t]; e < cw.share_body_start[t + 1]; ++e) {
      const int i = cw.share_bodies[e];
      ++seen[i];
      CHECK(cw.body_share[i] == t);
      if (e > cw.share_body_start[t]) CHECK(cw.share_bodies[e - 1] < i);
    }
  CHECK(std::all_of(seen.begin(), seen.end(), [](int c) { return c == 1; }));
}

struct Threads {
  int saved = omp_get_max_threads();
  explicit Threads(int n) { omp_set_num_threads(n); }
  ~Threads() { omp_set_num_threads(saved); }
};

}  // namespace

TEST_CASE("thread shares: one share on one thread holds every body") {
  const Threads threads(1);
  Row row(40, 40);
  assign_thread_shares(row.m, row.s, row.cw);
  CHECK(row.cw.shares == 1);
  check_partition(row.m, row.cw);
}

TEST_CASE("thread shares: slabs along the row with equal cost") {
  const Threads threads(2);
  SECTION("all pairs new: the row is cut in the middle") {
    Row row(40, 40);  // 39 pairs of cost 1
    assign_thread_shares(row.m, row.s, row.cw);
    REQUIRE(row.cw.shares == 2);
    check_partition(row.m, row.cw);
    // slabs: every body of share 0 lies before every body of share 1
    for (int i = 0; i + 1 < 40; ++i) CHECK(row.cw.body_share[i] <= row.cw.body_share[i + 1]);
    const std::vector<int> cost = row.share_cost();
    CHECK(std::abs(cost[0] - cost[1]) <= 1);
  }
  SECTION("the far half touching: its pairs weigh ten, the cut moves towards it") {
    Row row(40, 20);  // pairs 0..19 cost 1 (20), 20..38 cost 10 (190)
    assign_thread_shares(row.m, row.s, row.cw);
    check_partition(row.m, row.cw);
    const std::vector<int> cost = row.share_cost();
    CHECK(std::abs(cost[0] - cost[1]) <= 10);  // within one pair of cost 10
    CHECK(row.cw.body_share[25] == 0);          // past the middle of the row
  }
}

TEST_CASE("thread shares: kept for a while, assigned again for a new thread count") {
  Row row(40, 40);
  {
    const Threads threads(2);
    assign_thread_shares(row.m, row.s, row.cw);
    REQUIRE(row.cw.shares == 2);
    const std::vector<std::uint8_t> before = row.cw.body_share;
    // All bodies moved to one end: the shares stand until they are due.
    for (int i = 0; i < 40; ++i) row.s.position[i].x() = i < 39 ? 0.0 : 58.5;
    assign_thread_shares(row.m, row.s, row.cw);
    CHECK(row.cw.body_share == before);
    CHECK(row.cw.share_age == 1);
  }
  const Threads threads(3);
  assign_thread_shares(row.m, row.s, row.cw);
  CHECK(row.cw.shares == 3);
  CHECK(row.cw.share_age == 0);
  check_partition(row.m, row.cw);
}

TEST_CASE("thread shares: the look-ahead names the pair live_lookahead later in the same share") {
  const Threads threads(2);
  ContactWorkspace cw;
  cw.shares = 2;
  cw.share_live_start = {0, 20, 39};  // 20 and 19 live pairs
  for (int i = 0; i < 39; ++i) cw.live_order.push_back(1000 + 7 * i % 39);
  // Per share, the calls in order: +k for f(k), -k for ahead(k).
  std::vector<std::vector<std::int64_t>> calls(cw.shares);
  std::vector<int> share_of_pair(2000, -1);
  for (int t = 0; t < cw.shares; ++t)
    for (std::int64_t i = cw.share_live_start[t]; i < cw.share_live_start[t + 1]; ++i) share_of_pair[cw.live_order[i]] = t;
  for_each_live_by_share_ahead(
      cw, true, [&](std::int64_t k) { calls[share_of_pair[k]].push_back(-k); },
      [&](int share, std::int64_t k) { calls[share].push_back(k); });
  for (int t = 0; t < cw.shares; ++t) {
    const std::int64_t begin = cw.share_live_start[t], end = cw.share_live_start[t + 1];
    std::vector<std::int64_t> expected;
    for (std::int64_t i = begin; i < end; ++i) {
      if (i + live_lookahead < end) expected.push_back(-cw.live_order[i + live_lookahead]);
      expected.push_back(cw.live_order[i]);
    }
    CHECK(calls[t] == expected);
    CHECK(static_cast<std::int64_t>(calls[t].size()) == 2 * (end - begin) - live_lookahead);
  }
}
