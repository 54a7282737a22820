#include <algorithm>
#include <cmath>

#include "ice/mesh.hpp"

namespace ice {

BeamSection rectangular_section(double b, double h, double length) {
  BeamSection s;
  s.width = b;
  s.height = h;
  s.length = length;
  s.area = b * h;
  s.i_out = b * h * h * h / 12.0;
  s.i_in = h * b * b * b / 12.0;
  // Saint-Venant torsion constant of a rectangle with long side a and short
  // side c (Roark): J = a c^3 (1/3 - 0.21 (c/a) (1 - (c/a)^4 / 12)).
  const double a = std::max(b, h), c = std::min(b, h);
  const double r = c / a;
  s.torsion_j = a * c * c * c * (1.0 / 3.0 - 0.21 * r * (1.0 - r * r * r * r / 12.0));
  return s;
}

}  // namespace ice
