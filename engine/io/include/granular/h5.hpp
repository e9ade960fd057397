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
  static File open(const std::string& path);  // read-only
  // A file that grows while a run goes on (extendible datasets below): its
  // metadata reaches the disk only at flush() and finish(), so after a kill
  // the file is as it was at the last flush, frames written since ignored.
  static File create_growing(const std::string& path);  // truncates
  static File open_growing(const std::string& path);  // read-write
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
  // Writes everything to the file, which stays open; throws OutputError as finish() does.
  // A growing file is closed and opened again: its metadata cache, which never
  // evicts, starts empty, so memory does not grow with the file.
  void flush();
  // Lets go of the file without writing what is pending: after a failed write
  // the file stays as it was at the last flush.
  void abandon() { id_ = -1; }

 private:
  File(hid_t id, std::string path, bool growing = false) : id_(id), path_(std::move(path)), growing_(growing) {}
  hid_t id_ = -1;
  std::string path_;
  bool growing_ = false;
};

// Datasets. `dims` empty means one dimension of data.size(). Parent groups
// are created as needed. `compress` applies deflate in chunks of whole rows.
template <class T>
void write(const File& f, const std::string& path, const std::vector<T>& data, Dims dims = {}, bool compress = false);
template <class T>
std::vector<T> read(const File& f, const std::string& path, Dims* dims = nullptr);
Dims shape(const File& f, const std::string& path);

// Datasets that grow along their first axis, for a history written as it is
// taken. Chunks of whole frames, no compression and no chunk cache: a frame
// goes to the file when appended, and a chunk rewritten in place keeps the
// bytes of the frames before it.
// Creates `path` with no frames; a frame has the shape `frame` (empty: one
// number); a chunk holds `chunk_frames` frames.
template <class T>
void create_extendible(const File& f, const std::string& path, const Dims& frame, hsize_t chunk_frames);
// Appends whole frames: data.size() is a multiple of a frame's size.
template <class T>
void append(const File& f, const std::string& path, const std::vector<T>& data);
// Cuts `path` back to its first `frames` frames; InputError when it holds fewer.
void truncate(const File& f, const std::string& path, hsize_t frames);

// Attributes on an object (group or dataset) that exists; "/" is the root.
void write_attr(const File& f, const std::string& object, const std::string& name, const std::string& value);
void write_attr(const File& f, const std::string& object, const std::string& name, double value);
void write_attr(const File& f, const std::string& object, const std::string& name, std::int64_t value);
void write_attr(const File& f, const std::string& object, const std::string& name, const std::vector<double>& value);
void write_attr(const File& f, const std::string& object, const std::string& name,
                const std::vector<std::int64_t>& value);
std::string read_attr_string(const File& f, const std::string& object, const std::string& name);
double read_attr_double(const File& f, const std::string& object, const std::string& name);
std::int64_t read_attr_int(const File& f, const std::string& object, const std::string& name);
bool has_attr(const File& f, const std::string& object, const std::string& name);

void make_group(const File& f, const std::string& path);

}  // namespace granular::h5
