#include "granular/content_seal.hpp"

#include <openssl/evp.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <vector>

#include "granular/error.hpp"

namespace granular {
namespace {

// A dataset may hold at most this many times its stored bytes (compression),
// plus a little: beyond, its shape is not what was written.
constexpr double kMostCompression = 64;
constexpr hsize_t kSlack = 1 << 20;
// Bytes read at once while hashing: HDF5 holds the buffer and, for each chunk
// a read spans, a copy of its selection (a few kB), so a small block keeps
// the seal's memory flat however large the file.
constexpr hsize_t kBlock = 1 << 20;

struct Digest {
  EVP_MD_CTX* ctx = EVP_MD_CTX_new();
  Digest() { EVP_DigestInit_ex(ctx, EVP_sha256(), nullptr); }
  ~Digest() { EVP_MD_CTX_free(ctx); }
  Digest(const Digest&) = delete;
  Digest& operator=(const Digest&) = delete;
  void add(const void* data, std::size_t n) { EVP_DigestUpdate(ctx, data, n); }
  void add(const std::string& s) {
    const std::uint64_t n = s.size();
    add(&n, sizeof n);
    add(s.data(), s.size());
  }
  void add_number(std::uint64_t x) { add(&x, sizeof x); }
  std::string hex() {
    unsigned char d[EVP_MAX_MD_SIZE];
    unsigned int n = 0;
    EVP_DigestFinal_ex(ctx, d, &n);
    static const char* digits = "0123456789abcdef";
    std::string out;
    for (unsigned int i = 0; i < n; ++i) {
      out += digits[d[i] >> 4];
      out += digits[d[i] & 15];
    }
    return out;
  }
};

struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Id() {
    if (id >= 0) close(id);
  }
};

// Type, shape: what the bytes mean. A type without plain bytes (variable
// length, references) counts by its description only; shear writes none.
bool plain(hid_t type) {
  const H5T_class_t c = H5Tget_class(type);
  return c != H5T_VLEN && c != H5T_REFERENCE && H5Tis_variable_str(type) <= 0 && H5Tdetect_class(type, H5T_VLEN) <= 0;
}

void add_type_and_shape(Digest& d, hid_t type, hid_t space) {
  d.add_number(static_cast<std::uint64_t>(H5Tget_class(type)));
  d.add_number(H5Tget_size(type));
  const int rank = H5Sget_simple_extent_ndims(space);
  d.add_number(static_cast<std::uint64_t>(rank));
  if (rank > 0) {
    std::vector<hsize_t> dims(static_cast<std::size_t>(rank));
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    for (hsize_t n : dims) d.add_number(n);
  }
}

struct Walk {
  const h5::File* file;
  std::string sealed;  // the object whose digest attribute is left out
  bool hashing;  // false: only the sizes are checked
  Digest digest;
  std::string error;  // set when a callback fails: no exception crosses the C library
};

void add_attributes(Walk& w, hid_t object, const std::string& where) {
  if (!w.hashing) return;
  std::vector<std::string> names;
  H5Aiterate2(
      object, H5_INDEX_NAME, H5_ITER_INC, nullptr,
      [](hid_t, const char* name, const H5A_info_t*, void* out) -> herr_t {
        static_cast<std::vector<std::string>*>(out)->push_back(name);
        return 0;
      },
      &names);
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    if (where == w.sealed && name == kContentDigest) continue;
    Id attr{H5Aopen(object, name.c_str(), H5P_DEFAULT), H5Aclose};
    Id type{H5Aget_type(attr.id), H5Tclose};
    Id space{H5Aget_space(attr.id), H5Sclose};
    if (attr.id < 0 || type.id < 0 || space.id < 0) {
      w.error = "cannot read attribute " + where + "@" + name;
      return;
    }
    w.digest.add(where + "@" + name);
    if (H5Tget_class(type.id) == H5T_STRING && H5Sget_simple_extent_ndims(space.id) == 0) {
      // By its text, however it is stored (fixed or variable length, ASCII or UTF-8: h5py rewrites
      // them), digested as the fixed-length string of exactly its text that the stages write.
      std::string text;
      try {
        text = h5::read_attr_string(*w.file, where, name);
      } catch (const InputError&) {
        w.error = "cannot read attribute " + where + "@" + name;
        return;
      }
      w.digest.add_number(static_cast<std::uint64_t>(H5T_STRING));
      w.digest.add_number(std::max<std::size_t>(text.size(), 1));
      w.digest.add_number(0);  // rank
      if (text.empty()) text.push_back('\0');
      w.digest.add(text.data(), text.size());
      continue;
    }
    add_type_and_shape(w.digest, type.id, space.id);
    if (!plain(type.id)) continue;
    const hssize_t points = H5Sget_simple_extent_npoints(space.id);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(std::max<hssize_t>(points, 0)) * H5Tget_size(type.id));
    if (!bytes.empty() && H5Aread(attr.id, type.id, bytes.data()) < 0) {
      w.error = "cannot read attribute " + where + "@" + name;
      return;
    }
    w.digest.add(bytes.data(), bytes.size());
  }
}

void add_dataset(Walk& w, hid_t set, const std::string& path) {
  Id type{H5Dget_type(set), H5Tclose};
  Id space{H5Dget_space(set), H5Sclose};
  if (type.id < 0 || space.id < 0) {
    w.error = "cannot read " + path;
    return;
  }
  w.digest.add(path);
  add_type_and_shape(w.digest, type.id, space.id);
  if (!plain(type.id)) return;
  const int rank = H5Sget_simple_extent_ndims(space.id);
  const hssize_t points = H5Sget_simple_extent_npoints(space.id);
  if (rank < 0 || points < 0) {
    w.error = "cannot read the shape of " + path;
    return;
  }
  const hsize_t element = H5Tget_size(type.id);
  const double logical = static_cast<double>(points) * static_cast<double>(element);
  const double stored = static_cast<double>(H5Dget_storage_size(set));
  if (logical > kMostCompression * stored + kSlack) {
    w.error = path + " claims " + std::to_string(static_cast<long long>(logical)) + " bytes but the file stores " +
              std::to_string(static_cast<long long>(stored)) + " (a damaged shape)";
    return;
  }
  if (points == 0 || !w.hashing) return;
  std::vector<hsize_t> dims(static_cast<std::size_t>(std::max(rank, 1)), 1);
  if (rank > 0) H5Sget_simple_extent_dims(space.id, dims.data(), nullptr);
  // Whole rows of the first dimension at a time, in the file's byte order (the type as stored).
  const hsize_t row = static_cast<hsize_t>(points) / std::max<hsize_t>(dims[0], 1) * element;
  const hsize_t rows_at_once = std::max<hsize_t>(1, kBlock / std::max<hsize_t>(row, 1));
  std::vector<unsigned char> bytes;
  for (hsize_t first = 0; first < dims[0]; first += rows_at_once) {
    const hsize_t rows = std::min(rows_at_once, dims[0] - first);
    bytes.resize(static_cast<std::size_t>(rows * row));
    herr_t status;
    if (rank == 0) {
      status = H5Dread(set, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
    } else {
      std::vector<hsize_t> start(dims.size(), 0), count = dims;
      start[0] = first;
      count[0] = rows;
      H5Sselect_hyperslab(space.id, H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr);
      Id memory{H5Screate_simple(rank, count.data(), nullptr), H5Sclose};
      status = H5Dread(set, type.id, memory.id, space.id, H5P_DEFAULT, bytes.data());
    }
    if (status < 0) {
      w.error = "cannot read " + path + " (truncated or damaged)";
      return;
    }
    w.digest.add(bytes.data(), bytes.size());
  }
}

herr_t visit(hid_t group, const char* name, const H5L_info_t* info, void* data) {
  Walk& w = *static_cast<Walk*>(data);
  const std::string path = std::string("/") + name;
  if (info->type != H5L_TYPE_HARD) {  // soft or external: its name and kind only, never followed
    w.digest.add(path + " -> link " + std::to_string(static_cast<int>(info->type)));
    return 0;
  }
  Id object{H5Oopen(group, name, H5P_DEFAULT), H5Oclose};
  if (object.id < 0) {
    w.error = "cannot open " + path;
    return -1;
  }
  add_attributes(w, object.id, path);
  if (w.error.empty() && H5Iget_type(object.id) == H5I_DATASET) add_dataset(w, object.id, path);
  return w.error.empty() ? 0 : -1;
}

// Walks every object of `f`; throws InputError for what cannot be read.
std::string walk(const h5::File& f, const std::string& object, bool hashing) {
  Walk w{&f, object, hashing, {}, {}};
  Id root{H5Oopen(f.id(), "/", H5P_DEFAULT), H5Oclose};
  if (root.id < 0) throw InputError(f.path() + ": cannot open its root group; expected an HDF5 file");
  add_attributes(w, root.id, "/");
  if (w.error.empty() && H5Lvisit(f.id(), H5_INDEX_NAME, H5_ITER_INC, visit, &w) < 0 && w.error.empty())
    w.error = "cannot walk its groups (damaged)";
  if (!w.error.empty()) throw InputError(f.path() + ": " + w.error + "; expected an intact file written by a stage");
  return w.digest.hex();
}

}  // namespace

std::string sha256_of_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot read");
  Digest digest;
  std::vector<char> buffer(1 << 20);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    digest.add(buffer.data(), static_cast<std::size_t>(in.gcount()));
  }
  return digest.hex();
}

std::string sha256_of_text(const std::string& bytes) {
  Digest digest;
  digest.add(bytes.data(), bytes.size());
  return digest.hex();
}

std::string content_digest(const h5::File& f, const std::string& object) { return walk(f, object, true); }

void seal(const h5::File& f, const std::string& object) {
  h5::write_attr(f, object, kContentDigest, content_digest(f, object));
}

bool verify_seal(const h5::File& f, const std::string& object, const std::string& what) {
  if (!h5::has_attr(f, object, kContentDigest)) {
    walk(f, object, false);  // the sizes at least, before anyone reads them
    return false;
  }
  const std::string stored = h5::read_attr_string(f, object, kContentDigest);
  const std::string actual = content_digest(f, object);
  if (stored != actual)
    throw InputError(f.path() + ": " + object + "@" + kContentDigest + ": its contents do not match their checksum (" +
                     stored.substr(0, 12) + "... stored, " + actual.substr(0, 12) + "... read); " + what);
  return true;
}

}  // namespace granular
