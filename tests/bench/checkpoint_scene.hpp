// A run's model and state at one of its checkpoints, rebuilt as icesim
// --resume does (its case, mesh and time step), for the scene programs
// (bench_real_case, bench_halo, bench_crushed_pairs, bench_overlap_drift).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

#include "ice/checkpoint.hpp"
#include "ice/scene.hpp"

namespace ice::bench {

struct CheckpointScene {
  Model model;
  State state;
};

inline CheckpointScene load_checkpoint_scene(const std::string& path) {
  const CheckpointInfo info = read_checkpoint_info(path);
  const Case c = parse_case(info.case_json, {}, ".", path + " (case)");
  CheckpointScene scene{build_model(c, case_mesh(c)), State{}};
  scene.model.dt = info.dt;
  scene.state = read_checkpoint(path, scene.model);
  return scene;
}

// FNV-1a over bytes, continuing from h (start from fnv1a_start): the
// checksums by which a scene program shows that a change kept the bits.
inline constexpr std::uint64_t fnv1a_start = 1469598103934665603ull;
inline std::uint64_t fnv1a(std::uint64_t h, const void* p, std::size_t n) {
  const auto* b = static_cast<const unsigned char*>(p);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  return h;
}

}  // namespace ice::bench
