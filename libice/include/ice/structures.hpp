// Shapes of rigid structures, in world coordinates, ready for
// add_body(m, shape, 0, BodyKind::fixed, BodyRole::structure). They go through
// the same contact code as ice-ice contacts (docs/theory.md, "Contact").
// Conventions (types.hpp): z up, still water at z = 0, the sheet lies along
// +x and is pushed in -x towards the structure at its x = 0 end.
// Angles in radians, lengths in metres. Bad parameters throw ice::Error.
#pragma once
#include "ice/geometry.hpp"

namespace ice {

// A plane sloping up towards -x: its surface crosses z = waterline_z along
// the line x = waterline_x, rises at `angle` from the horizontal (outward
// normal (sin a, 0, cos a)), spans y in [center_y - width/2, center_y +
// width/2] and z in [bottom_z, top_z]; a slab `thickness` thick behind it.
struct InclinedPlane {
  double angle = 50.0 * pi / 180.0;  // [rad], in (0, pi/2]
  double width = 4.6;                // [m]
  double waterline_x = 0.0;          // [m]
  double waterline_z = 0.0;          // [m]
  double center_y = 0.0;             // [m]
  double bottom_z = -0.5;            // [m]
  double top_z = 1.5;                // [m]
  double thickness = 0.2;            // [m], normal to the surface
};
ConvexPolyhedron inclined_plane_shape(const InclinedPlane& p);

// A vertical wall whose face x = face_x looks towards +x.
struct Wall {
  double width = 4.6;      // [m] across y
  double face_x = 0.0;     // [m]
  double center_y = 0.0;   // [m]
  double bottom_z = -0.5;  // [m]
  double top_z = 1.5;      // [m]
  double thickness = 0.2;  // [m], behind the face (towards -x)
};
ConvexPolyhedron wall_shape(const Wall& p);

// A cone (frustum) with a regular `sides`-gon section, axis vertical through
// (center_x, center_y), radius waterline_radius at z = waterline_z (to the
// mid-points of the sides) and surface slope `angle` from the horizontal.
// Upward breaking: radius shrinks going up (ice rides up and bends up);
// downward breaking: radius grows going up (ice is pushed down).
struct Cone {
  double angle = 45.0 * pi / 180.0;  // [rad], in (0, pi/2)
  double waterline_radius = 1.0;     // [m]
  double center_x = 0.0, center_y = 0.0;
  double waterline_z = 0.0;
  double bottom_z = -1.0, top_z = 1.0;  // [m]
  int sides = 24;
  bool upward_breaking = true;
};
ConvexPolyhedron cone_shape(const Cone& p);

}  // namespace ice
