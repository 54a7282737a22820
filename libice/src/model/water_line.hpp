// The submerged part of a body below the still water surface, in the body
// frame, with the fast paths for bodies wholly dry or wholly submerged
// (docs/theory.md, "Water"). Shared by the water stage and finalize() so the
// buoyancy potential at t = 0 is computed exactly as in the run.
#pragma once
#include "ice/geometry.hpp"
#include "ice/model.hpp"

namespace ice {

// Body at position p with rotation R (body -> world). Returns the submerged
// volume and its centroid in the body frame.
inline ClippedVolume submerged_part(const Model& m, int body, const Mat3& R, const Vec3& p) {
  const double depth_of_centroid = m.water.surface_z - p.z();  // > 0: centroid below the surface
  const double r = m.radius[body];
  if (depth_of_centroid >= r) {  // wholly submerged
    ClippedVolume c;
    c.volume = m.volume[body];
    return c;  // centroid at the body origin
  }
  if (depth_of_centroid <= -r) return {};  // wholly dry
  // The water half-space z <= surface_z in body coordinates:
  // (R^T ez) . x <= surface_z - p_z.
  Plane h;
  h.normal = R.row(2).transpose();
  h.offset = depth_of_centroid;
  return clipped_volume(m.shape[body], h);
}

// Potential of the buoyancy field of that submerged part [J]:
// rho_w g V_sub (z_s - z_c), so that -grad gives rho_w g V_sub upwards.
inline double buoyancy_potential_of(const Model& m, const ClippedVolume& sub, const Mat3& R, const Vec3& p) {
  if (!(sub.volume > 0.0)) return 0.0;
  const double zc = p.z() + R.row(2).dot(sub.centroid);
  return m.water.density * m.gravity * sub.volume * (m.water.surface_z - zc);
}

}  // namespace ice
