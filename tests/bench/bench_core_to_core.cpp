// What it costs one core to read a cache line the other core has just
// written: two threads, pinned to CPUs 0 and 1, pass a counter back and
// forth through one atomic (each waits for the other's value, then writes
// the next). A round trip is two line transfers. This is the figure behind
// the contact stages' thread shares (libice/src/contact/thread_shares.hpp).
//
//   bench_core_to_core [ROUND_TRIPS]      (default 2 000 000)
//
// Prints one JSON object: the round trip and the one-way transfer in ns,
// and, for comparison, a dependent load that misses every cache (a random
// cycle through 256 MiB) in ns. Needs two CPUs; run with the machine idle.
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

bool pin_to_cpu(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

// The counter, alone on its cache line.
struct alignas(64) Line {
  std::atomic<std::int64_t> value{0};
};

double round_trip_ns(std::int64_t round_trips) {
  Line line;
  bool pinned = true;
  std::thread other([&] {
    pinned = pin_to_cpu(1) && pinned;
    for (std::int64_t i = 0; i < round_trips; ++i) {
      while (line.value.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      line.value.store(2 * i + 2, std::memory_order_release);
    }
  });
  pinned = pin_to_cpu(0) && pinned;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::int64_t i = 0; i < round_trips; ++i) {
    line.value.store(2 * i + 1, std::memory_order_release);
    while (line.value.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  other.join();
  if (!pinned) std::fprintf(stderr, "bench_core_to_core: warning: could not pin to CPUs 0 and 1\n");
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(round_trips);
}

// A dependent load per step through a random cycle over 256 MiB: each load
// misses the caches (and mostly the TLB), for comparison with the transfer.
double memory_miss_ns() {
  const std::size_t n = (std::size_t{256} << 20) / sizeof(std::uint32_t);
  std::vector<std::uint32_t> order(n), next(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin() + 1, order.end(), std::mt19937_64(1));
  for (std::size_t i = 0; i < n; ++i) next[order[i]] = order[(i + 1) % n];
  const std::size_t loads = 20'000'000;
  std::uint32_t at = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < loads; ++i) at = next[at];
  const auto t1 = std::chrono::steady_clock::now();
  if (at == n) std::puts("");  // (keeps the chain from being optimised away)
  return std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(loads);
}

}  // namespace

int main(int argc, char** argv) {
  std::int64_t round_trips = 2'000'000;
  if (argc > 1) {
    try {
      round_trips = std::stoll(argv[1]);
    } catch (const std::exception&) {
      round_trips = 0;
    }
    if (round_trips <= 0) {
      std::fprintf(stderr, "bench_core_to_core: error: ROUND_TRIPS must be a positive integer, got '%s'\n", argv[1]);
      return 2;
    }
  }
  if (std::thread::hardware_concurrency() < 2) {
    std::fprintf(stderr, "bench_core_to_core: error: needs two CPUs, this machine has %u\n",
                 std::thread::hardware_concurrency());
    return 2;
  }
  round_trip_ns(round_trips / 10 + 1);  // warm-up
  const double rt = round_trip_ns(round_trips);
  const double miss = memory_miss_ns();
  std::printf("{\"round_trips\": %lld, \"round_trip_ns\": %.1f, \"one_way_ns\": %.1f, \"memory_miss_ns\": %.1f}\n",
              static_cast<long long>(round_trips), rt, 0.5 * rt, miss);
  return 0;
}
