// The default beam failure criterion (docs/theory.md, "Failure and cohesive
// softening"): mixed mode after Schreyer et al. (2006),
// Mohr-Coulomb-like. Compression (sigma < 0) raises the shear strength.
#include "ice/model.hpp"

namespace ice {

double mixed_mode_failure(const SectionStress& s, const BeamMaterial& mat) {
  const double t = s.shear / mat.shear_strength;
  return t * t + s.normal / mat.tensile_strength;
}

}  // namespace ice
