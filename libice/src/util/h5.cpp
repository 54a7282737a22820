#include "ice/util/h5.hpp"

#include <cerrno>
#include <cstring>
#include <numeric>
#include <sstream>

namespace ice::h5 {

namespace {

// HDF5 prints an error stack to stderr by default; we turn failures into
// one-line ice::Error messages instead. And HDF5 must not close files
// itself at exit: a file whose close failed (a full disk) stays in its
// table, and closing it again at exit crashes inside the library. Every
// file here is closed by its Handle; what a failed close leaves ends with
// the process.
struct SilenceHdf5 {
  SilenceHdf5() {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const SilenceHdf5 silence_hdf5;

void check(herr_t status, const std::string& what) {
  if (status < 0) throw Error(what);
}
// The same for a call that writes to the disk, with the system's cause
// (no space left on the device, ...) when the call set one.
template <class Call>
void check_write(Call call, const std::string& what) {
  errno = 0;
  const herr_t status = call();
  if (status >= 0) return;
  const int cause = errno;
  throw Error(cause != 0 ? what + ": " + std::strerror(cause) : what);
}
hid_t check_id(hid_t id, const std::string& what) {
  if (id < 0) throw Error(what);
  return id;
}

void close_any(hid_t id) {
  switch (H5Iget_type(id)) {
    case H5I_FILE: H5Fclose(id); break;
    case H5I_GROUP: H5Gclose(id); break;
    case H5I_DATASET: H5Dclose(id); break;
    case H5I_DATASPACE: H5Sclose(id); break;
    case H5I_DATATYPE: H5Tclose(id); break;
    case H5I_ATTR: H5Aclose(id); break;
    case H5I_GENPROP_LST: H5Pclose(id); break;
    default: break;
  }
}

std::string parent_of(const std::string& path) {
  const auto k = path.find_last_of('/');
  if (k == std::string::npos || k == 0) return "";
  return path.substr(0, k);
}

hsize_t product(const std::vector<hsize_t>& v) {
  return std::accumulate(v.begin(), v.end(), hsize_t{1}, std::multiplies<>());
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    if (id_ >= 0) close_any(id_);
    id_ = o.id_;
    o.id_ = -1;
  }
  return *this;
}
Handle::~Handle() {
  if (id_ >= 0) close_any(id_);
}

template <> hid_t native_type<double>() { return H5T_NATIVE_DOUBLE; }
template <> hid_t native_type<float>() { return H5T_NATIVE_FLOAT; }
template <> hid_t native_type<std::int32_t>() { return H5T_NATIVE_INT32; }
template <> hid_t native_type<std::int64_t>() { return H5T_NATIVE_INT64; }
template <> hid_t native_type<std::uint8_t>() { return H5T_NATIVE_UINT8; }
template <> hid_t native_type<std::uint64_t>() { return H5T_NATIVE_UINT64; }

File File::create(const std::string& path) {
  File f;
  f.path_ = path;
  f.h_ = Handle(check_id(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                         "cannot create HDF5 file '" + path + "'"));
  return f;
}

File File::open_read(const std::string& path) {
  if (H5Fis_hdf5(path.c_str()) <= 0) throw Error("'" + path + "' is not a readable HDF5 file");
  File f;
  f.path_ = path;
  // Readers do not take HDF5's file lock, so a run can be inspected (up to
  // its last flush) while icesim is still writing it.
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS));
  H5Pset_file_locking(fapl.id(), false, true);
  f.h_ = Handle(check_id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.id()),
                         "cannot open HDF5 file '" + path + "' (truncated or damaged?)"));
  return f;
}

File File::open_write(const std::string& path) {
  File f;
  f.path_ = path;
  f.h_ = Handle(check_id(H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT),
                         "cannot open HDF5 file '" + path + "' for writing"));
  return f;
}

void File::flush() {
  check_write([&] { return H5Fflush(id(), H5F_SCOPE_GLOBAL); }, "cannot flush '" + path_ + "'");
}

bool File::exists(const std::string& path) const {
  // Check every prefix: H5Lexists fails on a missing intermediate group.
  std::string prefix;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '/')) {
    if (part.empty()) continue;
    prefix += "/" + part;
    if (H5Lexists(id(), prefix.c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return true;
}

void File::create_group(const std::string& path) {
  if (path.empty() || exists(path)) return;
  create_group(parent_of(path));
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE));
  H5Pset_obj_track_times(gcpl.id(), false);  // no timestamps: same data, same file bytes
  Handle g(check_id(H5Gcreate2(id(), path.c_str(), H5P_DEFAULT, gcpl.id(), H5P_DEFAULT),
                    "cannot create group '" + path + "' in '" + path_ + "'"));
}

template <class T>
void File::write(const std::string& path, const std::vector<T>& data, std::vector<hsize_t> dims) {
  if (dims.empty() && data.size() != 1) dims = {static_cast<hsize_t>(data.size())};
  if (!dims.empty() && product(dims) != data.size())
    throw Error("internal: dataset '" + path + "' shape does not match its data");
  create_group(parent_of(path));
  Handle space(dims.empty() ? H5Screate(H5S_SCALAR)
                            : H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr));
  Handle plist(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(plist.id(), false);
  if (!dims.empty() && data.size() >= 4096) {
    // Large arrays: chunked and compressed.
    std::vector<hsize_t> chunk = dims;
    hsize_t inner = product(dims) / dims[0];
    chunk[0] = std::max<hsize_t>(1, std::min<hsize_t>(dims[0], (1u << 16) / std::max<hsize_t>(1, inner)));
    H5Pset_chunk(plist.id(), static_cast<int>(chunk.size()), chunk.data());
    H5Pset_deflate(plist.id(), 4);
  }
  Handle ds(check_id(H5Dcreate2(id(), path.c_str(), native_type<T>(), space.id(), H5P_DEFAULT, plist.id(), H5P_DEFAULT),
                     "cannot create dataset '" + path + "' in '" + path_ + "'"));
  if (!data.empty())
    check(H5Dwrite(ds.id(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
          "cannot write dataset '" + path + "' in '" + path_ + "'");
}

std::vector<hsize_t> File::shape(const std::string& path) const {
  if (!exists(path)) throw Error("'" + path_ + "' has no dataset '" + path + "'");
  Handle ds(check_id(H5Dopen2(id(), path.c_str(), H5P_DEFAULT), "cannot open dataset '" + path + "'"));
  Handle space(H5Dget_space(ds.id()));
  const int rank = H5Sget_simple_extent_ndims(space.id());
  std::vector<hsize_t> dims(static_cast<size_t>(std::max(rank, 0)));
  if (rank > 0) H5Sget_simple_extent_dims(space.id(), dims.data(), nullptr);
  return dims;
}

template <class T>
std::vector<T> File::read(const std::string& path, std::vector<hsize_t>* dims_out) const {
  const auto dims = shape(path);
  Handle ds(check_id(H5Dopen2(id(), path.c_str(), H5P_DEFAULT), "cannot open dataset '" + path + "'"));
  std::vector<T> data(product(dims));
  if (!data.empty())
    check(H5Dread(ds.id(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()),
          "cannot read dataset '" + path + "' in '" + path_ + "' (truncated file?)");
  if (dims_out) *dims_out = dims;
  return data;
}

void File::write_string(const std::string& path, const std::string& text) {
  create_group(parent_of(path));
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.id(), H5T_VARIABLE);
  H5Tset_cset(type.id(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR));
  Handle plist(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_obj_track_times(plist.id(), false);
  Handle ds(check_id(H5Dcreate2(id(), path.c_str(), type.id(), space.id(), H5P_DEFAULT, plist.id(), H5P_DEFAULT),
                     "cannot create dataset '" + path + "' in '" + path_ + "'"));
  const char* p = text.c_str();
  check(H5Dwrite(ds.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), "cannot write '" + path + "'");
}

std::string File::read_string(const std::string& path) const {
  if (!exists(path)) throw Error("'" + path_ + "' has no dataset '" + path + "'");
  Handle ds(check_id(H5Dopen2(id(), path.c_str(), H5P_DEFAULT), "cannot open dataset '" + path + "'"));
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.id(), H5T_VARIABLE);
  H5Tset_cset(type.id(), H5T_CSET_UTF8);  // as written; HDF5 does not convert between character sets
  char* p = nullptr;
  check(H5Dread(ds.id(), type.id(), H5S_ALL, H5S_ALL, H5P_DEFAULT, &p), "cannot read '" + path + "'");
  std::string s = p ? p : "";
  H5free_memory(p);
  return s;
}

void File::set_attribute(const std::string& object, const std::string& name, const std::string& value) {
  Handle type(H5Tcopy(H5T_C_S1));
  H5Tset_size(type.id(), std::max<size_t>(1, value.size()));
  Handle space(H5Screate(H5S_SCALAR));
  if (H5Aexists_by_name(id(), object.c_str(), name.c_str(), H5P_DEFAULT) > 0)
    H5Adelete_by_name(id(), object.c_str(), name.c_str(), H5P_DEFAULT);
  Handle a(check_id(H5Acreate_by_name(id(), object.c_str(), name.c_str(), type.id(), space.id(), H5P_DEFAULT,
                                      H5P_DEFAULT, H5P_DEFAULT),
                    "cannot write attribute '" + name + "' on '" + object + "'"));
  check(H5Awrite(a.id(), type.id(), value.c_str()), "cannot write attribute '" + name + "'");
}

std::string File::attribute(const std::string& object, const std::string& name) const {
  if (H5Aexists_by_name(id(), object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) return "";
  Handle a(H5Aopen_by_name(id(), object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
  Handle type(H5Aget_type(a.id()));
  std::string value(H5Tget_size(type.id()), '\0');
  check(H5Aread(a.id(), type.id(), value.data()), "cannot read attribute '" + name + "'");
  while (!value.empty() && value.back() == '\0') value.pop_back();
  return value;
}

template <class T>
Appender<T>::Appender(File& f, const std::string& path, std::vector<hsize_t> row, hsize_t chunk_rows, int deflate)
    : name_("dataset '" + path + "' in '" + f.path() + "'"), row_(std::move(row)) {
  f.create_group(parent_of(path));
  std::vector<hsize_t> dims{0}, maxdims{H5S_UNLIMITED}, chunk{chunk_rows};
  for (hsize_t r : row_) {
    dims.push_back(r);
    maxdims.push_back(r);
    chunk.push_back(r);
  }
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), maxdims.data()));
  Handle plist(H5Pcreate(H5P_DATASET_CREATE));
  H5Pset_chunk(plist.id(), static_cast<int>(chunk.size()), chunk.data());
  H5Pset_obj_track_times(plist.id(), false);
  if (deflate > 0) H5Pset_deflate(plist.id(), static_cast<unsigned>(deflate));
  ds_ = Handle(check_id(H5Dcreate2(f.id(), path.c_str(), native_type<T>(), space.id(), H5P_DEFAULT, plist.id(), H5P_DEFAULT),
                        "cannot create dataset '" + path + "' in '" + f.path() + "'"));
}

template <class T>
void Appender<T>::append(const T* data, hsize_t rows) {
  std::vector<hsize_t> dims{rows_ + rows}, start{rows_}, count{rows};
  for (hsize_t r : row_) {
    dims.push_back(r);
    start.push_back(0);
    count.push_back(r);
  }
  check_write([&] { return H5Dset_extent(ds_.id(), dims.data()); }, "cannot extend " + name_);
  Handle file_space(H5Dget_space(ds_.id()));
  H5Sselect_hyperslab(file_space.id(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Handle mem_space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
  check_write([&] { return H5Dwrite(ds_.id(), native_type<T>(), mem_space.id(), file_space.id(), H5P_DEFAULT, data); },
              "cannot append to " + name_);
  rows_ += rows;
}

template <class T>
Appender<T> Appender<T>::open(File& f, const std::string& path) {
  if (!f.exists(path)) throw Error("'" + f.path() + "' has no dataset '" + path + "'");
  Appender<T> a;
  a.ds_ = Handle(check_id(H5Dopen2(f.id(), path.c_str(), H5P_DEFAULT), "cannot open dataset '" + path + "'"));
  Handle space(H5Dget_space(a.ds_.id()));
  const int rank = H5Sget_simple_extent_ndims(space.id());
  if (rank < 1) throw Error("dataset '" + path + "' in '" + f.path() + "' is not growable");
  std::vector<hsize_t> dims(static_cast<size_t>(rank)), maxdims(static_cast<size_t>(rank));
  H5Sget_simple_extent_dims(space.id(), dims.data(), maxdims.data());
  if (maxdims[0] != H5S_UNLIMITED) throw Error("dataset '" + path + "' in '" + f.path() + "' is not growable");
  a.rows_ = dims[0];
  a.row_.assign(dims.begin() + 1, dims.end());
  a.name_ = "dataset '" + path + "' in '" + f.path() + "'";
  return a;
}

template <class T>
void Appender<T>::resize(hsize_t rows) {
  std::vector<hsize_t> dims{rows};
  for (hsize_t r : row_) dims.push_back(r);
  check_write([&] { return H5Dset_extent(ds_.id(), dims.data()); }, "cannot resize " + name_);
  rows_ = rows;
}

#define ICE_H5_INSTANTIATE(T)                                                                   \
  template void File::write<T>(const std::string&, const std::vector<T>&, std::vector<hsize_t>); \
  template std::vector<T> File::read<T>(const std::string&, std::vector<hsize_t>*) const;        \
  template class Appender<T>;
ICE_H5_INSTANTIATE(double)
ICE_H5_INSTANTIATE(float)
ICE_H5_INSTANTIATE(std::int32_t)
ICE_H5_INSTANTIATE(std::int64_t)
ICE_H5_INSTANTIATE(std::uint8_t)
ICE_H5_INSTANTIATE(std::uint64_t)
#undef ICE_H5_INSTANTIATE

}  // namespace ice::h5
