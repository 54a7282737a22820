// The ParaView sidecar (XDMF 3) for a run file: one temporal collection of
// frames, each a spatial collection of the bodies (triangle mesh), the beams
// (2-node polylines between centroids) and the centroids (points).
//
// A frame's points are row k of a [frames x points x 3] dataset, a HyperSlab
// item. ParaView's XDMF Reader keys its geometry cache on the text of the
// Geometry's first DataItem and reports "Cannot find DataItem element in
// geometry xml" when that item has no text, as a HyperSlab has none. So each
// frame's point slabs are named items under the Domain, and a Geometry holds
// a reference to one: its text, the XPath, differs from frame to frame. The
// reference also carries Format, Dimensions and type so that the Xdmf3
// readers, which follow no such reference, parse it instead of aborting
// (they read no HyperSlab either: open run.xdmf with the XDMF Reader).
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "ice/run_file.hpp"
#include "ice/util/atomic_file.hpp"
#include "ice/util/h5.hpp"

namespace ice {

namespace {

std::string item(const std::string& file, const std::string& set, const std::string& dims, const char* type,
                 int precision) {
  std::ostringstream o;
  o << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\"" << precision
    << "\" Format=\"HDF\">" << file << ":" << set << "</DataItem>";
  return o.str();
}

// Row k of a [F x a x b] dataset.
std::string slab(const std::string& file, const std::string& set, int k, int frames, const std::string& row_dims,
                 const std::string& start_rest, const std::string& stride_rest, const std::string& count_rest,
                 int rank, const char* type, int precision) {
  std::ostringstream o;
  o << "<DataItem ItemType=\"HyperSlab\" Dimensions=\"" << row_dims << "\" Type=\"HyperSlab\">"
    << "<DataItem Dimensions=\"3 " << rank << "\" Format=\"XML\">" << k << " " << start_rest << " 1 " << stride_rest
    << " 1 " << count_rest << "</DataItem>"
    << item(file, set, std::to_string(frames) + " " + row_dims, type, precision) << "</DataItem>";
  return o.str();
}

// A named item, defined once under the Domain.
std::string named(const std::string& name, const std::string& definition) {
  const std::string open = "<DataItem ";
  return open + "Name=\"" + name + "\" " + definition.substr(open.size());
}

// A Geometry that refers to the named item (see the top of the file).
std::string geometry_of(const std::string& name, const std::string& dims) {
  return "<Geometry GeometryType=\"XYZ\"><DataItem Reference=\"XML\" Format=\"XML\" Dimensions=\"" + dims +
         "\" NumberType=\"Float\" Precision=\"4\">/Xdmf/Domain/DataItem[@Name=\"" + name + "\"]</DataItem></Geometry>";
}

}  // namespace

void write_run_xdmf(const std::string& run_path, std::string xdmf_path) {
  namespace fs = std::filesystem;
  if (xdmf_path.empty()) xdmf_path = fs::path(run_path).replace_extension(".xdmf").string();
  const std::string file = fs::path(run_path).filename().string();
  RunReader run(run_path);
  h5::File f = h5::File::open_read(run_path);
  const int F = run.frame_count();
  const int n = run.body_count();
  const int nb = static_cast<int>(run.beams().size());
  const bool meshes = f.exists("/frames/vertex_position") && n > 0;
  const int nv = meshes ? static_cast<int>(f.shape("/model/vertices")[0]) : 0;
  const int nt = meshes ? static_cast<int>(f.shape("/model/triangles")[0]) : 0;
  const auto times = run.frame_times();

  std::ostringstream o;
  o << "<?xml version=\"1.0\" ?>\n<!-- ParaView sidecar of " << file << " (written by icesim) -->\n"
    << "<Xdmf Version=\"3.0\">\n<Domain>\n";
  const std::string sn = std::to_string(n), snb = std::to_string(nb), snv = std::to_string(nv),
                    snt = std::to_string(nt);
  auto vertices_of = [](int k) { return "vertex_position_" + std::to_string(k); };
  auto centroids_of = [](int k) { return "position_" + std::to_string(k); };
  for (int k = 0; k < F; ++k) {
    if (meshes)
      o << named(vertices_of(k),
                 slab(file, "/frames/vertex_position", k, F, snv + " 3", "0 0", "1 1", snv + " 3", 3, "Float", 4))
        << "\n";
    if (n > 0)
      o << named(centroids_of(k),
                 slab(file, "/frames/position", k, F, sn + " 3", "0 0", "1 1", sn + " 3", 3, "Float", 4))
        << "\n";
  }
  o << "<Grid Name=\"run\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (int k = 0; k < F; ++k) {
    o << "<Grid Name=\"frame_" << k << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
      << "<Time Value=\"" << std::setprecision(17) << times[static_cast<size_t>(k)] << "\"/>\n";
    if (meshes) {
      o << "<Grid Name=\"bodies\" GridType=\"Uniform\">\n"
        << "<Topology TopologyType=\"Triangle\" NumberOfElements=\"" << nt << "\">"
        << item(file, "/model/triangles", snt + " 3", "Int", 4) << "</Topology>\n"
        << geometry_of(vertices_of(k), snv + " 3") << "\n"
        << "<Attribute Name=\"body\" Center=\"Cell\" AttributeType=\"Scalar\">"
        << item(file, "/model/triangle_body", snt, "Int", 4) << "</Attribute>\n"
        << "<Attribute Name=\"role\" Center=\"Cell\" AttributeType=\"Scalar\">"
        << item(file, "/model/triangle_role", snt, "UChar", 1) << "</Attribute>\n"
        << "<Attribute Name=\"kind\" Center=\"Cell\" AttributeType=\"Scalar\">"
        << item(file, "/model/triangle_kind", snt, "UChar", 1) << "</Attribute>\n"
        << "<Attribute Name=\"speed\" Center=\"Cell\" AttributeType=\"Scalar\">"
        << slab(file, "/frames/triangle_speed", k, F, snt, "0", "1", snt, 2, "Float", 4) << "</Attribute>\n"
        << "<Attribute Name=\"damage\" Center=\"Cell\" AttributeType=\"Scalar\">"
        << slab(file, "/frames/triangle_damage", k, F, snt, "0", "1", snt, 2, "Float", 4) << "</Attribute>\n"
        << "</Grid>\n";
    }
    if (n > 0) {
      const std::string centroid_geometry = geometry_of(centroids_of(k), sn + " 3");
      if (nb > 0)
        o << "<Grid Name=\"beams\" GridType=\"Uniform\">\n"
          << "<Topology TopologyType=\"Polyline\" NodesPerElement=\"2\" NumberOfElements=\"" << nb << "\">"
          << item(file, "/model/beams", snb + " 2", "Int", 4) << "</Topology>\n"
          << centroid_geometry << "\n"
          << "<Attribute Name=\"damage\" Center=\"Cell\" AttributeType=\"Scalar\">"
          << slab(file, "/frames/beam_damage", k, F, snb, "0", "1", snb, 2, "Float", 4) << "</Attribute>\n"
          << "</Grid>\n";
      o << "<Grid Name=\"centroids\" GridType=\"Uniform\">\n"
        << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\"/>\n"
        << centroid_geometry << "\n"
        << "<Attribute Name=\"velocity\" Center=\"Node\" AttributeType=\"Vector\">"
        << slab(file, "/frames/velocity", k, F, sn + " 3", "0 0", "1 1", sn + " 3", 3, "Float", 4)
        << "</Attribute>\n"
        << "</Grid>\n";
    }
    o << "</Grid>\n";
  }
  o << "</Grid>\n</Domain>\n</Xdmf>\n";

  AtomicPath out(xdmf_path);
  {
    std::ofstream s(out.temporary());
    s << o.str();
    if (!s) throw Error("cannot write '" + xdmf_path + "'");
  }
  out.commit();
}

}  // namespace ice
