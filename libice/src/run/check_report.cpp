// The --check report of icesim (ice/run_case.hpp).
#include <cmath>
#include <sstream>

#include "ice/run_case.hpp"
#include "ice/util/format.hpp"

namespace ice {

std::string check_report(const Case& c, const SceneSummary& s, const TimeStepChoice& t, const Model& m) {
  std::ostringstream o;
  o << c.resolved_json << "\n";
  o << "# scene\n"
    << "ice elements      " << s.ice_bodies << " (driven " << s.driven_bodies << "), element size l = "
    << fmt(s.element_size, 4) << " m = " << fmt(s.element_size / c.ice_thickness, 3) << " h\n"
    << "beams             " << s.beams << "\n"
    << "ice cover bodies  " << s.cover_bodies << "\n"
    << "structure bodies  " << s.structure_bodies << " in " << m.structures.size() << " structures\n"
    << "sheet             x " << fmt(s.sheet_x_min, 4) << " .. " << fmt(s.sheet_x_max, 4) << " m, y "
    << fmt(s.sheet_y_min, 4) << " .. " << fmt(s.sheet_y_max, 4) << " m, draft " << fmt(s.draft, 5) << " m\n";
  o << "# time step\n"
    << "stable limit      " << (std::isfinite(t.limit) ? fmt(t.limit, 4) + " s" : std::string("none")) << "\n"
    << "dt                " << fmt(t.dt, 4) << " s" << (t.automatic ? " (auto: safety_factor x limit)" : " (time.dt)")
    << (std::isfinite(t.limit) ? " = " + fmt(t.fraction(), 3) + " of the limit" : std::string()) << "\n"
    << "steps             " << std::llround(c.duration / t.dt) << " for " << fmt(c.duration) << " s\n";
  const std::vector<std::string> warnings = scene_warnings(c, m);
  if (!warnings.empty()) {
    o << "# warnings\n";
    for (const std::string& w : warnings) o << "warning: " << w << "\n";
  }
  return o.str();
}

}  // namespace ice
