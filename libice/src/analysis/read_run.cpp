#include <string>

#include "ice/analysis.hpp"
#include "ice/run_file.hpp"

namespace ice {

FLRecord read_fl_record(const std::string& run_path, const std::string& structure) {
  const RunReader run(run_path);
  const std::vector<std::string> names = run.structure_names();
  const std::vector<double> widths = run.structure_widths();
  if (names.empty()) throw Error("'" + run_path + "' has no structure, so no loads to analyse");
  int index = 0;
  if (!structure.empty()) {
    index = -1;
    std::string known;
    for (std::size_t s = 0; s < names.size(); ++s) {
      if (names[s] == structure) index = static_cast<int>(s);
      known += (s ? ", " : "") + names[s];
    }
    if (index < 0) throw Error("'" + run_path + "' has no structure '" + structure + "' (it has: " + known + ")");
  }
  const LoadRecord loads = run.loads();
  if (loads.time.empty())
    throw Error("'" + run_path + "' has no load samples (status '" + run.status() + "')");
  const double width = index < static_cast<int>(widths.size()) ? widths[index] : 0.0;
  return fl_record(loads, index, names[index], width);
}

}  // namespace ice
