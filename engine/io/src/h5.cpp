#include "granular/h5.hpp"

#include <cerrno>
#include <cstring>
#include <type_traits>

#include <filesystem>

#include "granular/error.hpp"

namespace granular::h5 {
namespace {

// HDF5 prints its own error stack unless told not to; we report our own.
// No HDF5 clean-up at exit either: after a failed close (a full disk) the
// library keeps the file half-closed and its exit handler crashes on it
// (HDF5 1.10); every file is closed explicitly anyway.
struct QuietErrors {
  QuietErrors() {
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
};
const QuietErrors quiet_errors;

template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  else if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  else if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  else static_assert(sizeof(T) == 0, "unsupported HDF5 element type");
}

// Owns one HDF5 identifier and closes it with the right function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*closer)(hid_t)) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept : id_(other.id_), closer_(other.closer_) { other.id_ = -1; }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) closer_(id_);
  }
  hid_t get() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*closer_)(hid_t);
};

// The system's reason, when the last failed call left one.
std::string reason() {
  const int e = errno;
  return e ? std::string(" (") + std::strerror(e) + ")" : std::string();
}

[[noreturn]] void fail_write(const File& f, const std::string& what) {
  throw OutputError(f.path() + ": cannot write " + what + reason() + "; expected a writable folder with free space");
}

Handle open_object(const File& f, const std::string& object) {
  Handle h(H5Oopen(f.id(), object.c_str(), H5P_DEFAULT), H5Oclose);
  if (!h.ok()) throw InputError(f.path() + ": missing " + object + "; expected it in this kind of file");
  return h;
}

}  // namespace

File File::create(const std::string& path) {
  errno = 0;
  // The 1.8 format: every piece of metadata carries a checksum (a damaged file is
  // refused by the library, not misread), and attributes of any size fit (dense storage).
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18);
  hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (id < 0) throw OutputError(path + ": cannot create the file" + reason() + "; expected a writable folder");
  return File(id, path);
}

File File::open(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(path + ": no such file; expected an HDF5 file");
  if (!std::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": not a regular file; expected an HDF5 file");
  htri_t is_h5 = H5Fis_hdf5(path.c_str());
  if (is_h5 <= 0) throw InputError(path + ": not an HDF5 file (no HDF5 signature); expected an HDF5 file");
  hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (id < 0) throw InputError(path + ": cannot open as HDF5 (truncated or damaged); expected a complete HDF5 file");
  return File(id, path);
}

namespace {

// Metadata written only when flushed: no evictions, so the cache holds every
// change until then, and every entry read since the file was opened (a few
// hundred bytes a dataset and a chunk); flush() reopens the file to empty it.
Handle growing_access() {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5AC_cache_config_t config;
  config.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  H5Pget_mdc_config(fapl.get(), &config);
  config.evictions_enabled = false;
  config.incr_mode = H5C_incr__off;
  config.flash_incr_mode = H5C_flash_incr__off;
  config.decr_mode = H5C_decr__off;
  H5Pset_mdc_config(fapl.get(), &config);
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V18, H5F_LIBVER_V18);  // as File::create: checksums, any attribute
  return fapl;
}

}  // namespace

File File::create_growing(const std::string& path) {
  errno = 0;
  Handle fapl = growing_access();
  hid_t id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  if (id < 0) throw OutputError(path + ": cannot create the file" + reason() + "; expected a writable folder");
  return File(id, path, true);
}

File File::open_growing(const std::string& path) {
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path + ": not an HDF5 file; expected a run being written");
  Handle fapl = growing_access();
  hid_t id = H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get());
  if (id < 0) throw InputError(path + ": cannot open for writing (damaged); expected a run being written");
  return File(id, path, true);
}

void File::flush() {
  errno = 0;
  if (H5Fflush(id_, H5F_SCOPE_GLOBAL) < 0)
    throw OutputError(path_ + ": cannot write the file" + reason() + "; expected a writable folder with free space");
  if (!growing_) return;
  // Everything is on disk: closing drops the cache and writes nothing that
  // matters (HDF5 may shorten the file to its last allocation).
  const herr_t closed = H5Fclose(id_);
  const std::string why = reason();
  Handle fapl = growing_access();
  id_ = closed < 0 ? -1 : H5Fopen(path_.c_str(), H5F_ACC_RDWR, fapl.get());
  if (id_ < 0)
    throw OutputError(path_ + ": cannot open the file again after writing it" + why +
                      "; expected a writable folder with free space");
}

File::File(File&& other) noexcept : id_(other.id_), path_(std::move(other.path_)), growing_(other.growing_) {
  other.id_ = -1;
}

File& File::operator=(File&& other) noexcept {
  if (this != &other) {
    close();
    id_ = other.id_;
    path_ = std::move(other.path_);
    growing_ = other.growing_;
    other.id_ = -1;
  }
  return *this;
}

File::~File() { close(); }

void File::close() {
  if (id_ >= 0) H5Fclose(id_);
  id_ = -1;
}

void File::finish() {
  if (id_ < 0) return;
  errno = 0;
  const herr_t flushed = H5Fflush(id_, H5F_SCOPE_GLOBAL);
  const std::string why = reason();
  const herr_t closed = H5Fclose(id_);
  id_ = -1;
  if (flushed < 0 || closed < 0)
    throw OutputError(path_ + ": cannot write the file" + why + "; expected a writable folder with free space");
}

bool File::exists(const std::string& object) const {
  if (object == "/") return true;
  // Check each link on the way down: H5Lexists fails on a missing parent.
  std::size_t pos = 0;
  while ((pos = object.find('/', pos + 1)) != std::string::npos) {
    if (H5Lexists(id_, object.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
  }
  return H5Lexists(id_, object.c_str(), H5P_DEFAULT) > 0;
}

void make_group(const File& f, const std::string& path) {
  if (f.exists(path)) return;
  // Parents one by one, each without timestamps.
  const std::size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) make_group(f, path.substr(0, slash));
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
  H5Pset_obj_track_times(gcpl.get(), 0);
  Handle g(H5Gcreate2(f.id(), path.c_str(), lcpl.get(), gcpl.get(), H5P_DEFAULT), H5Gclose);
  if (!g.ok()) fail_write(f, "group " + path);
}

template <class T>
void write(const File& f, const std::string& path, const std::vector<T>& data, Dims dims, bool compress) {
  if (dims.empty()) dims = {static_cast<hsize_t>(data.size())};
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  if (total != data.size()) fail_write(f, path + " (shape does not match the data)");
  const std::size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) make_group(f, path.substr(0, slash));
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose);
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl.get(), 0);  // no timestamps: same run, same bytes
  if (compress && total > 0) {
    Dims chunk = dims;
    chunk[0] = 1;  // one frame per chunk
    H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), 4);
  }
  Handle set(H5Dcreate2(f.id(), path.c_str(), native_type<T>(), space.get(), lcpl.get(), dcpl.get(), H5P_DEFAULT),
             H5Dclose);
  if (!set.ok()) fail_write(f, path);
  if (total > 0 && H5Dwrite(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    fail_write(f, path);
}

Dims shape(const File& f, const std::string& path) {
  if (!f.exists(path)) throw InputError(f.path() + ": missing dataset " + path + "; expected it in this kind of file");
  Handle set(H5Dopen2(f.id(), path.c_str(), H5P_DEFAULT), H5Dclose);
  if (!set.ok()) throw InputError(f.path() + ": " + path + " is not a dataset; expected a dataset");
  Handle space(H5Dget_space(set.get()), H5Sclose);
  int rank = H5Sget_simple_extent_ndims(space.get());
  if (rank < 0) throw InputError(f.path() + ": cannot read the shape of " + path + "; expected a simple dataset");
  Dims dims(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

template <class T>
std::vector<T> read(const File& f, const std::string& path, Dims* dims_out) {
  Dims dims = shape(f, path);
  hsize_t total = 1;
  for (hsize_t d : dims) total *= d;
  std::vector<T> data(total);
  Handle set(H5Dopen2(f.id(), path.c_str(), H5P_DEFAULT), H5Dclose);
  if (total > 0 && H5Dread(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
    throw InputError(f.path() + ": cannot read " + path + " (truncated file or wrong type); expected numbers");
  if (dims_out) *dims_out = dims;
  return data;
}

namespace {

// No chunk cache: each append goes to the file at once.
Handle open_extendible(const File& f, const std::string& path) {
  Handle dapl(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose);
  H5Pset_chunk_cache(dapl.get(), 0, 0, 1.0);
  Handle set(H5Dopen2(f.id(), path.c_str(), dapl.get()), H5Dclose);
  if (!set.ok()) throw InputError(f.path() + ": missing dataset " + path + "; expected it in this kind of file");
  return set;
}

Dims extent(const Handle& set) {
  Handle space(H5Dget_space(set.get()), H5Sclose);
  Dims dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.get())));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

}  // namespace

template <class T>
void create_extendible(const File& f, const std::string& path, const Dims& frame, hsize_t chunk_frames) {
  Dims dims{0}, max{H5S_UNLIMITED}, chunk{chunk_frames};
  for (hsize_t d : frame) {
    dims.push_back(d);
    max.push_back(d);
    chunk.push_back(d);
  }
  const std::size_t slash = path.rfind('/');
  if (slash != std::string::npos && slash > 0) make_group(f, path.substr(0, slash));
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()), H5Sclose);
  Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  H5Pset_obj_track_times(dcpl.get(), 0);
  H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
  Handle set(H5Dcreate2(f.id(), path.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT),
             H5Dclose);
  if (!set.ok()) fail_write(f, path);
}

template <class T>
void append(const File& f, const std::string& path, const std::vector<T>& data) {
  if (data.empty()) return;
  Handle set = open_extendible(f, path);
  Dims dims = extent(set);
  hsize_t frame = 1;
  for (std::size_t k = 1; k < dims.size(); ++k) frame *= dims[k];
  if (data.size() % frame) fail_write(f, path + " (not whole frames)");
  Dims start(dims.size(), 0), count = dims;
  start[0] = dims[0];
  count[0] = data.size() / frame;
  dims[0] += count[0];
  if (H5Dset_extent(set.get(), dims.data()) < 0) fail_write(f, path);
  Handle file_space(H5Dget_space(set.get()), H5Sclose);
  H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
  Handle memory(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr), H5Sclose);
  errno = 0;
  if (H5Dwrite(set.get(), native_type<T>(), memory.get(), file_space.get(), H5P_DEFAULT, data.data()) < 0)
    fail_write(f, path);
}

void truncate(const File& f, const std::string& path, hsize_t frames) {
  Handle set = open_extendible(f, path);
  Dims dims = extent(set);
  if (dims.empty() || dims[0] < frames)
    throw InputError(f.path() + ": " + path + " holds " + std::to_string(dims.empty() ? 0 : dims[0]) +
                     " frames, fewer than the " + std::to_string(frames) +
                     " counted; expected the run the checkpoint was taken of");
  dims[0] = frames;
  if (H5Dset_extent(set.get(), dims.data()) < 0) fail_write(f, path);
}

#define GRANULAR_H5_INSTANTIATE(T)                                                            \
  template void write<T>(const File&, const std::string&, const std::vector<T>&, Dims, bool); \
  template std::vector<T> read<T>(const File&, const std::string&, Dims*);                    \
  template void create_extendible<T>(const File&, const std::string&, const Dims&, hsize_t);  \
  template void append<T>(const File&, const std::string&, const std::vector<T>&);
GRANULAR_H5_INSTANTIATE(double)
GRANULAR_H5_INSTANTIATE(float)
GRANULAR_H5_INSTANTIATE(std::int32_t)
GRANULAR_H5_INSTANTIATE(std::int64_t)
GRANULAR_H5_INSTANTIATE(std::uint64_t)
GRANULAR_H5_INSTANTIATE(std::uint8_t)
#undef GRANULAR_H5_INSTANTIATE

namespace {

template <class T>
void write_attr_array(const File& f, const std::string& object, const std::string& name, const std::vector<T>& v) {
  Handle obj = open_object(f, object);
  if (H5Aexists(obj.get(), name.c_str()) > 0) H5Adelete(obj.get(), name.c_str());
  hsize_t n = v.size();
  Handle space(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose);
  Handle attr(H5Acreate2(obj.get(), name.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attr.ok() || H5Awrite(attr.get(), native_type<T>(), v.data()) < 0) fail_write(f, object + "@" + name);
}

Handle open_attr(const File& f, const std::string& object, const std::string& name) {
  Handle obj = open_object(f, object);
  Handle attr(H5Aopen(obj.get(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attr.ok())
    throw InputError(f.path() + ": missing attribute " + object + "@" + name + "; expected it in this kind of file");
  return attr;
}

template <class T>
T read_attr_scalar(const File& f, const std::string& object, const std::string& name) {
  Handle attr = open_attr(f, object, name);
  T value{};
  if (H5Aread(attr.get(), native_type<T>(), &value) < 0)
    throw InputError(f.path() + ": attribute " + object + "@" + name + " is not a number; expected a number");
  return value;
}

}  // namespace

void write_attr(const File& f, const std::string& object, const std::string& name, const std::string& value) {
  Handle obj = open_object(f, object);
  if (H5Aexists(obj.get(), name.c_str()) > 0) H5Adelete(obj.get(), name.c_str());
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), value.empty() ? 1 : value.size());
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  Handle attr(H5Acreate2(obj.get(), name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const char* text = value.empty() ? "" : value.c_str();
  if (!attr.ok() || H5Awrite(attr.get(), type.get(), text) < 0) fail_write(f, object + "@" + name);
}

void write_attr(const File& f, const std::string& object, const std::string& name, double value) {
  write_attr_array<double>(f, object, name, {value});
}
void write_attr(const File& f, const std::string& object, const std::string& name, std::int64_t value) {
  write_attr_array<std::int64_t>(f, object, name, {value});
}
void write_attr(const File& f, const std::string& object, const std::string& name, const std::vector<double>& value) {
  write_attr_array(f, object, name, value);
}
void write_attr(const File& f, const std::string& object, const std::string& name,
                const std::vector<std::int64_t>& value) {
  write_attr_array(f, object, name, value);
}

std::string read_attr_string(const File& f, const std::string& object, const std::string& name) {
  Handle attr = open_attr(f, object, name);
  const std::string where = f.path() + ": attribute " + object + "@" + name;
  Handle type(H5Aget_type(attr.get()), H5Tclose);
  if (H5Tget_class(type.get()) != H5T_STRING) throw InputError(where + " is not a string; expected a string");
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  if (H5Sget_simple_extent_npoints(space.get()) != 1)
    throw InputError(where + " holds " + std::to_string(H5Sget_simple_extent_npoints(space.get())) +
                     " strings; expected one string");
  // Read in the file's own character set: HDF5 1.10 converts neither way
  // between ASCII and UTF-8 (h5py writes UTF-8, many C writers ASCII).
  Handle mem(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_cset(mem.get(), H5Tget_cset(type.get()));
  if (H5Tis_variable_str(type.get()) > 0) {
    H5Tset_size(mem.get(), H5T_VARIABLE);
    char* text = nullptr;
    if (H5Aread(attr.get(), mem.get(), &text) < 0) throw InputError(where + ": cannot read it; expected a string");
    std::string out(text ? text : "");
    H5free_memory(text);
    return out;
  }
  // Fixed length, padded with nulls or spaces: the conversion to a
  // null-terminated type one longer strips either padding.
  const std::size_t size = H5Tget_size(type.get());
  H5Tset_size(mem.get(), size + 1);
  H5Tset_strpad(mem.get(), H5T_STR_NULLTERM);
  std::string out(size + 1, '\0');
  if (H5Aread(attr.get(), mem.get(), out.data()) < 0) throw InputError(where + ": cannot read it; expected a string");
  out.resize(out.find('\0'));
  return out;
}

double read_attr_double(const File& f, const std::string& object, const std::string& name) {
  return read_attr_scalar<double>(f, object, name);
}

std::int64_t read_attr_int(const File& f, const std::string& object, const std::string& name) {
  return read_attr_scalar<std::int64_t>(f, object, name);
}

bool has_attr(const File& f, const std::string& object, const std::string& name) {
  if (!f.exists(object)) return false;
  Handle obj = open_object(f, object);
  return H5Aexists(obj.get(), name.c_str()) > 0;
}

}  // namespace granular::h5
