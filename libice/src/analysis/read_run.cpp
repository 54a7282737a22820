#include <string>

#include "ice/analysis.hpp"
#include "ice/run_file.hpp"
#include "ice/util/h5.hpp"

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
  FLRecord r;
  try {
    r = fl_record(loads, index, names[index], width);
  } catch (const Error& e) {
    throw Error("'" + run_path + "': " + e.what());
  }
  r.run_status = run.status();
  // /loads/supported_weight [S x ns] f64, the weight of the ice resting on
  // each structure [N]: read when present (runs before it existed lack it).
  const h5::File f = h5::File::open_read(run_path);
  if (f.exists(supported_weight_dataset)) {
    std::vector<hsize_t> dims;
    const std::vector<double> w = f.read<double>(supported_weight_dataset, &dims);
    const std::size_t ns = dims.size() > 1 ? dims[1] : 1;
    if (w.size() >= r.size() * ns) {
      r.supported_weight.resize(r.size());
      for (std::size_t i = 0; i < r.size(); ++i) r.supported_weight[i] = w[i * ns + static_cast<std::size_t>(index)];
    }
  }
  return r;
}

}  // namespace ice
