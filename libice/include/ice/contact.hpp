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

}  // namespace ice
