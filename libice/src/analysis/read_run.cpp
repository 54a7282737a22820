#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "ice/analysis.hpp"
#include "ice/run_file.hpp"
#include "ice/util/h5.hpp"

namespace ice {

namespace {

// One structure's [S x ns] dataset column, when the file has it whole.
std::vector<double> per_sample(const h5::File& f, const char* dataset, std::size_t samples, int structure) {
  std::vector<double> column;
  if (!f.exists(dataset)) return column;
  std::vector<hsize_t> dims;
  const std::vector<double> v = f.read<double>(dataset, &dims);
  const std::size_t ns = dims.size() > 1 ? dims[1] : 1;
  if (v.size() < samples * ns) return column;
  column.resize(samples);
  for (std::size_t i = 0; i < samples; ++i) column[i] = v[i * ns + static_cast<std::size_t>(structure)];
  return column;
}

bool is_csv(const std::string& path) {
  return path.size() >= 4 && (path.compare(path.size() - 4, 4, ".csv") == 0 || path.compare(path.size() - 4, 4, ".CSV") == 0);
}

// icefl's own CSV record (write_fl_csv), read back by column name.
FLRecord read_fl_csv(const std::string& path, const std::string& structure, double width) {
  if (!(width > 0.0)) throw Error("'" + path + "' is a CSV record, which holds no structure width: give --width [m]");
  std::ifstream in(path);
  if (!in) throw Error("cannot read '" + path + "'");
  std::string line;
  if (!std::getline(in, line)) throw Error("'" + path + "' is empty");
  std::map<std::string, std::size_t> column;
  {
    std::istringstream header(line);
    std::string name;
    for (std::size_t k = 0; std::getline(header, name, ','); ++k) column[name] = k;
  }
  for (const char* need : {"time_s", "L_m", "F_N", "V_N", "Fy_N"})
    if (!column.count(need)) throw Error("'" + path + "' has no column '" + need + "' (an icefl record has time_s,L_m,F_N,V_N,Fy_N)");
  FLRecord r;
  r.structure = structure.empty() ? "structure" : structure;
  r.width = width;
  const bool weight = column.count("W_N") > 0, ride_up = column.count("rideup_m") > 0;
  std::vector<double> row;
  for (std::size_t n = 2; std::getline(in, line); ++n) {
    if (line.empty()) continue;
    row.clear();
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) {
      char* end = nullptr;
      row.push_back(std::strtod(cell.c_str(), &end));
      if (end == cell.c_str()) throw Error("'" + path + "' line " + std::to_string(n) + ": '" + cell + "' is not a number");
    }
    if (row.size() != column.size())
      throw Error("'" + path + "' line " + std::to_string(n) + " has " + std::to_string(row.size()) + " values, the header " +
                  std::to_string(column.size()));
    r.time.push_back(row[column["time_s"]]);
    r.pushed_length.push_back(row[column["L_m"]]);
    r.horizontal.push_back(row[column["F_N"]]);
    r.vertical.push_back(row[column["V_N"]]);
    r.lateral.push_back(row[column["Fy_N"]]);
    if (weight) r.supported_weight.push_back(row[column["W_N"]]);
    if (ride_up) r.ride_up_height.push_back(row[column["rideup_m"]]);
  }
  if (r.time.empty()) throw Error("'" + path + "' has no load samples");
  for (std::size_t i = 1; i < r.size(); ++i)
    if (!(r.time[i] > r.time[i - 1]))
      throw Error("'" + path + "' line " + std::to_string(i + 2) + ": time does not increase");
  r.run_status = "";  // a record, not a run: no status
  r.source = std::filesystem::path(path).stem().string();
  return r;
}

}  // namespace

FLRecord read_fl_record(const std::string& run_path, const std::string& structure, double width) {
  if (is_csv(run_path)) return read_fl_csv(run_path, structure, width);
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
  const double run_width = width > 0.0 ? width : index < static_cast<int>(widths.size()) ? widths[index] : 0.0;
  FLRecord r;
  try {
    r = fl_record(loads, index, names[index], run_width);
  } catch (const Error& e) {
    throw Error("'" + run_path + "': " + e.what());
  }
  r.run_status = run.status();
  try {
    r.source = nlohmann::json::parse(run.case_json()).value("name", std::string());
  } catch (const std::exception&) {
  }
  if (r.source.empty()) r.source = std::filesystem::path(run_path).stem().string();
  // Per-sample structure fields of newer runs (older runs lack them).
  const h5::File f = h5::File::open_read(run_path);
  r.supported_weight = per_sample(f, supported_weight_dataset, r.size(), index);
  r.ride_up_height = per_sample(f, ride_up_dataset, r.size(), index);
  return r;
}

}  // namespace ice
