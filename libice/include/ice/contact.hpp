// Contact as a user sees it (docs/theory.md, "Contact"): the coefficients
// the force law derives from the model, and the weight of ice resting on
// each structure. The pipeline itself (broad phase, narrow phase, force law,
// crushing, ledger) is internal: src/contact/contact.hpp.
#pragma once
#include <vector>

#include "ice/contact_workspace.hpp"
#include "ice/model.hpp"
#include "ice/state.hpp"

namespace ice {

// The model's ContactParams with every 0 ("derive") replaced by its
// documented rule (ContactCoefficients, ice/contact_workspace.hpp).
ContactCoefficients contact_coefficients(const Model& m);

// Net weight [N] of the ice resting on each structure (one entry per
// Model::structures): gravity less buoyancy, never negative, of the distinct
// dynamic bodies touching a body of the structure at the last contact stage.
std::vector<double> supported_weight(const Model& m, const State& s);

// Ride-up height [m] on each structure: how far above the still water
// surface (WaterParams::surface_z) the highest vertex of any dynamic ice body
// touching the structure reaches at the last contact stage; 0 when no ice
// touches it or all of it is below the surface. On an inclined plane the
// ride-up length along the slope is this height / sin(angle).
std::vector<double> ride_up_height(const Model& m, const State& s);

}  // namespace ice
