// A run's model and state at one of its checkpoints, rebuilt as icesim
// --resume does (its case, mesh and time step), for the scene programs
// (bench_real_case, bench_halo).
#pragma once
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

}  // namespace ice::bench
