// A small RAII layer over the HDF5 C API: files, groups, datasets of
// numbers with any shape, string attributes, and resizable (chunked,
// compressed) datasets that a run appends to and flushes, so a run killed at
// any moment leaves a file readable up to its last flush.
#pragma once
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

#include "ice/types.hpp"

namespace ice::h5 {

// An owned hid_t closed with the matching H5*close.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle();
  hid_t id() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  hid_t id_ = -1;
};

template <class T> hid_t native_type();  // double, float, int32, int64, uint8, uint64

class File {
 public:
  static File create(const std::string& path);     // truncates
  static File open_read(const std::string& path);  // throws ice::Error naming the file if not HDF5
  static File open_write(const std::string& path);
  hid_t id() const { return h_.id(); }
  const std::string& path() const { return path_; }
  void flush();

  bool exists(const std::string& path) const;  // link exists (each parent too)
  void create_group(const std::string& path);  // creates parents as needed

  // Whole datasets. dims empty = scalar.
  template <class T> void write(const std::string& path, const std::vector<T>& data, std::vector<hsize_t> dims = {});
  template <class T> std::vector<T> read(const std::string& path, std::vector<hsize_t>* dims = nullptr) const;
  std::vector<hsize_t> shape(const std::string& path) const;

  void write_string(const std::string& path, const std::string& text);  // variable-length string dataset
  std::string read_string(const std::string& path) const;
  void set_attribute(const std::string& object, const std::string& name, const std::string& value);
  std::string attribute(const std::string& object, const std::string& name) const;  // "" if absent

 private:
  Handle h_;
  std::string path_;
};

// A dataset growing along its first dimension: rows of fixed shape `row`.
template <class T>
class Appender {
 public:
  Appender() = default;
  Appender(File& f, const std::string& path, std::vector<hsize_t> row, hsize_t chunk_rows = 256, int deflate = 4);
  void append(const T* row_data, hsize_t rows = 1);  // rows x prod(row) values
  hsize_t rows() const { return rows_; }
  // An existing growable dataset (written by an Appender), to append to
  // after a restart; throws ice::Error if absent or not growable.
  static Appender open(File& f, const std::string& path);
  // Cut (or extend) the dataset to `rows` rows.
  void resize(hsize_t rows);

 private:
  Handle ds_;
  std::string name_;  // "dataset '/x' in 'file.h5'", for messages
  std::vector<hsize_t> row_;
  hsize_t rows_ = 0;
};

}  // namespace ice::h5
