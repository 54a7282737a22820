// The weight of ice resting on each structure (docs/theory.md, "Loads on
// structures"): the paper's finding is that the load F follows the weight of
// the ice riding up the structure. Measured here as the net weight (gravity
// less buoyancy, never negative) of the distinct dynamic ice bodies touching
// a body of the structure. Computed on demand from the State (the touching
// pairs of the last contact stage), so it costs nothing between load samples.
#include <algorithm>

#include "ice/contact.hpp"
#include "model/water_line.hpp"

namespace ice {

namespace {

// (structure, dynamic ice body) pairs touching at the last contact stage,
// each once, in a fixed order.
std::vector<std::pair<int, int>> ice_on_structures(const Model& m, const State& s) {
  const int n = m.body_count();
  std::vector<std::pair<int, int>> resting;
  if (m.structures.empty() || m.structure_of.size() != static_cast<std::size_t>(n)) return resting;
  for (const ContactPair& p : s.contacts) {
    if (!p.touching || p.a < 0 || p.b < 0 || p.a >= n || p.b >= n) continue;
    const int sa = m.structure_of[p.a], sb = m.structure_of[p.b];
    if (sa >= 0 && sb < 0 && m.kind[p.b] == BodyKind::dynamic) resting.emplace_back(sa, p.b);
    if (sb >= 0 && sa < 0 && m.kind[p.a] == BodyKind::dynamic) resting.emplace_back(sb, p.a);
  }
  std::sort(resting.begin(), resting.end());
  resting.erase(std::unique(resting.begin(), resting.end()), resting.end());
  return resting;
}

}  // namespace

std::vector<double> supported_weight(const Model& m, const State& s) {
  const std::size_t nstruct = m.structures.size();
  std::vector<double> weight(nstruct, 0.0);
  const std::vector<std::pair<int, int>> resting = ice_on_structures(m, s);
  const int n = m.body_count();
  const bool water = m.switches.water && m.water.enabled;
  if (water && !resting.empty() && m.vertex_start.size() != static_cast<std::size_t>(n) + 1)
    throw Error("supported_weight: the model has no flat shapes; call finalize() first");
  for (const auto& [k, i] : resting) {
    double submerged = 0.0;
    if (water) {
      const Mat3 R = s.orientation[i].toRotationMatrix();
      submerged = submerged_part(m, i, R, s.position[i], [](int, double, const Vec3&, const Vec3&) {}).volume;
    }
    const double net = m.gravity * (m.mass[i] - m.water.density * submerged);
    if (k < static_cast<int>(nstruct)) weight[k] += std::max(0.0, net);
  }
  return weight;
}

std::vector<double> ride_up_height(const Model& m, const State& s) {
  std::vector<double> height(m.structures.size(), 0.0);
  for (const auto& [k, i] : ice_on_structures(m, s)) {
    if (k >= static_cast<int>(height.size())) continue;
    const Mat3 R = s.orientation[i].toRotationMatrix();
    for (const Vec3& v : m.shape[i].vertices)
      height[k] = std::max(height[k], (R * v + s.position[i]).z() - m.water.surface_z);
  }
  return height;
}

}  // namespace ice
