// The case file (JSON): every physical parameter, the scene, the mesh and
// the output settings, SI units. Every key, its unit and its default are in
// docs/user-guide.md ("icesim"); case_defaults() is the single source of the
// defaults. Unknown keys are errors with a "did you mean"; out-of-range
// values are errors naming the key.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ice/mesh.hpp"
#include "ice/model.hpp"

namespace ice {

inline constexpr int case_schema_version = 1;

// A structure of the scene (fixed convex bodies at the sheet's x = 0 end).
struct StructureSpec {
  StructureType type = StructureType::inclined_plane;
  std::string name;
  double angle_deg = 50.0;         // slope from the horizontal (plane, cone) [deg]
  double width = 0.0;              // across the sheet (y) [m]; 0: the sheet's width (plane, wall)
  double y = 0.0;                  // centre across the sheet [m]
  double gap = 0.01;               // clearance to the ice edge at the depth of the ice bottom [m]
  double top = 0.5;                // top, above the water surface [m]
  double bottom = -0.5;            // bottom (toe), relative to the water surface [m]
  double thickness = 0.1;          // slab thickness (plane, wall) [m]
  double waterline_radius = 1.0;   // cone radius at the water surface [m]
  bool centred = false;            // cone: axis at (x, y) instead of placed by gap at the x = 0 end
  double x = 0.0;                  // cone axis x when centred [m]
  int segments = 32;               // cone: facets around
};

struct DriveSpec {
  bool enabled = true;
  double speed = 0.05;   // pushing speed [m/s]
  Vec3 direction = Vec3(-1, 0, 0);  // unit vector (normalised from the case) [-]
  double band = 0.0;     // driven cells: centroid within `band` of the far end [m]; 0: cells touching the far end
  std::string region;    // or a named mesh region (overrides band)
};

struct IceCoverSpec {
  bool enabled = false;
  double gap = 0.0;      // between the moving strip and the cover [m]; 0: the ice thickness
  double width = 1.0;    // of each side's cover [m]
  int blocks = 1;        // blocks per side along x
  double ahead = 0.0;    // the cover also reaches this far past the sheet's edge, beside the structures [m]
};

// A constant external force on a set of ice cells from t = 0 (verification
// loads): `force` is the total, split equally over the cells and applied at
// their centroids.
struct LoadSpec {
  std::string region;           // mesh region name or cell predicate
  Vec3 force = Vec3::Zero();    // total [N]
};

struct MeshSpec {
  std::string file;      // mesh file (resolved to an absolute path); empty: generate
  std::string shape = "rect";  // rect, disc, ring
  double width = 4.6, length = 17.5;   // rect [m]
  double radius = 0.0, inner_radius = 0.0;  // disc, ring [m]
  MeshOptions options;   // elements, element_size, seed, Lloyd settings; thickness = ice thickness
};

struct OutputSpec {
  double frame_interval = 0.5;        // simulated time between frames [s]
  double load_interval = 0.01;        // between load and energy samples [s]
  double checkpoint_interval = 600.0; // wall-clock time between checkpoints [s]; 0: none (except at the end)
  double flush_interval = 10.0;       // wall-clock time between flushes of the run file [s]
  bool vertex_positions = true;       // world vertices per frame (ParaView meshes)
};

struct Case {
  std::string resolved_json;  // the whole case with defaults filled in (pretty-printed)
  std::string source_path;    // the case file ("" for text)
  std::string name;

  double ice_density = 930.0;    // [kg/m^3]
  double ice_thickness = 0.045;  // [m]
  double initial_heave = 0.0;    // sheet raised above its floating position at t = 0 [m]
  std::string hold_region;       // cells held still (fixed): a mesh region or a cell predicate; "" none
  double gravity = 9.81;         // [m/s^2]; 0 switches gravity off
  BeamMaterial beams;
  bool fracture = true;
  ContactParams contact;
  bool contact_enabled = true;
  WaterParams water;
  double dt = 0.0;               // [s]; 0: automatic (safety_factor x stable limit)
  double safety_factor = 0.5;
  double duration = 330.0;       // [s]
  DriveSpec drive;
  IceCoverSpec ice_cover;
  std::vector<StructureSpec> structures;
  std::vector<LoadSpec> loads;
  MeshSpec mesh;
  OutputSpec output;
};

// The default case as JSON text (every key with its default).
std::string case_defaults();
// One `--set` override: "key.path=value"; value is JSON (number, true,
// [1,2]) or else a plain string. Array elements by index: structures.0.angle_deg.
// Applied to the user's case before checking, so bad keys get the same hints.
// `base_dir` resolves a relative mesh file.
Case parse_case(const std::string& json_text, const std::vector<std::string>& sets = {},
                const std::string& base_dir = ".", const std::string& source_name = "case");
Case load_case(const std::string& path, const std::vector<std::string>& sets = {});

// The Levenshtein distance, for "did you mean" hints.
int edit_distance(const std::string& a, const std::string& b);

}  // namespace ice
