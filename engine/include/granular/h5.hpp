#pragma once
// A thin RAII layer over the HDF5 C API: files, groups made on demand,
// datasets and attributes of plain numbers and strings. Every failure to
// read names the file and the path, as an InputError.
#include <hdf5.h>

#include <cstdint>
#include <string>
#include <vector>

namespace granular::h5 {

using Dims = std::vector<hsize_t>;

class File {
 public:
  static File create(const std::string& path);  // truncates
  static File open(const std::string& path);    // read-only
  File(File&& other) noexcept;
  File& operator=(File&& other) noexcept;
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  ~File();

  hid_t id() const { return id_; }
  const std::string& path() const { return path_; }
  bool exists(const std::string& object) const;
  void close();
  // Flushes and closes a file being written; throws OutputError naming the
  // file (and the system's reason, e.g. no space left) when that fails.
  void finish();

 private:
  File(hid_t id, std::string path) : id_(id), path_(std::move(path)) {}
  hid_t id_ = -1;
  std::string path_;
};

// Datasets. `dims` empty means one dimension of data.size(). Parent groups
// are created as needed. `compress` applies deflate in chunks of whole rows.
template <class T>
void write(const File& f, const std::string& path, const std::vector<T>& data, Dims dims = {},
           bool compress = false);
template <class T>
std::vector<T> read(const File& f, const std::string& path, Dims* dims = nullptr);
Dims shape(const File& f, const std::string& path);

// Attributes on an object (group or dataset) that exists; "/" is the root.
void write_attr(const File& f, const std::string& object, const std::string& name, const std::string& value);
void write_attr(const File& f, const std::string& object, const std::string& name, double value);
void write_attr(const File& f, const std::string& object, const std::string& name, std::int64_t value);
void write_attr(const File& f, const std::string& object, const std::string& name, const std::vector<double>& value);
void write_attr(const File& f, const std::string& object, const std::string& name, const std::vector<std::int64_t>& value);
std::string read_attr_string(const File& f, const std::string& object, const std::string& name);
double read_attr_double(const File& f, const std::string& object, const std::string& name);
std::int64_t read_attr_int(const File& f, const std::string& object, const std::string& name);
bool has_attr(const File& f, const std::string& object, const std::string& name);

void make_group(const File& f, const std::string& path);

}  // namespace granular::h5
