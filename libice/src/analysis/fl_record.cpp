#include <cmath>
#include <string>

#include "ice/analysis.hpp"
#include "ice/run_file.hpp"  // LoadRecord

namespace ice {

FLRecord fl_record(const LoadRecord& loads, int structure, const std::string& name, double width) {
  const std::size_t n = loads.time.size();
  if (loads.pushed_length.size() != n || loads.force.size() != n)
    throw Error("load record of structure '" + name + "' has channels of different lengths");
  FLRecord r;
  r.structure = name;
  r.width = width;
  r.time = loads.time;
  r.pushed_length = loads.pushed_length;
  r.horizontal.resize(n);
  r.vertical.resize(n);
  r.lateral.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (structure < 0 || structure >= static_cast<int>(loads.force[i].size()))
      throw Error("load sample " + std::to_string(i) + " has no structure " + std::to_string(structure));
    const Vec3& f = loads.force[i][structure];  // contact force on the structure
    if (!f.allFinite() || !std::isfinite(loads.time[i]) || !std::isfinite(loads.pushed_length[i]))
      throw Error("load sample " + std::to_string(i) + " of structure '" + name + "' is not finite (the run went bad?)");
    r.horizontal[i] = -f.x() + 0.0;  // + 0.0: no "-0" in the outputs
    r.vertical[i] = -f.z() + 0.0;
    r.lateral[i] = f.y();
  }
  return r;
}

}  // namespace ice
