// A body's shape in the world frame, updated in place (no allocation once
// the storage exists): x_world = R x_body + position.
#pragma once
#include "ice/geometry.hpp"

namespace ice {

inline void update_world_shape(const ConvexPolyhedron& body, const Mat3& R, const Vec3& position,
                               ConvexPolyhedron& world) {
  if (world.vertices.size() != body.vertices.size() || world.planes.size() != body.planes.size() ||
      world.faces.size() != body.faces.size()) {
    world = body;
  }
  for (std::size_t k = 0; k < body.vertices.size(); ++k) world.vertices[k] = R * body.vertices[k] + position;
  for (std::size_t k = 0; k < body.planes.size(); ++k) {
    const Vec3 n = R * body.planes[k].normal;
    world.planes[k].normal = n;
    world.planes[k].offset = body.planes[k].offset + n.dot(position);
  }
}

}  // namespace ice
