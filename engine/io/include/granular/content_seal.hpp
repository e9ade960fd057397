#pragma once
// A checksum over a file's contents: SHA-256 over every dataset (its path,
// type, shape and bytes) and every attribute but the checksum itself (a
// string by its text, however HDF5 stores it), in
// name order, stored as the attribute `content_sha256` of /parameters in a
// stage's output (outside what h5diff compares of two runs) and of
// /checkpoint in a checkpoint. Stages seal
// what they write and verify what they read, so a flipped byte or an edited
// dataset is refused before use instead of giving other numbers. Reading is
// bounded: a dataset whose shape claims far more bytes than the file stores
// is refused before anything is allocated for it.
#include <string>

#include "granular/h5.hpp"

namespace granular {

inline constexpr const char* kContentDigest = "content_sha256";

// Hex SHA-256 of the contents but `object`@content_sha256. Throws InputError for a dataset far larger
// than its storage, or one that cannot be read.
std::string content_digest(const h5::File& f, const std::string& object);

// Hex SHA-256 of a file's bytes (the provenance's input_sha256). Throws InputError if unreadable.
std::string sha256_of_file(const std::string& path);
// Hex SHA-256 of `bytes`.
std::string sha256_of_text(const std::string& bytes);

// Writes the digest of `f` (open for writing, complete) as `object`@content_sha256.
void seal(const h5::File& f, const std::string& object);

// True if `f` carries a digest at `object` and it matches; false if it carries
// none (then only the datasets' sizes are checked against their storage).
// Throws InputError naming the file when it differs (`what` says which
// file it is and what to do, e.g. "a damaged checkpoint, kept as it is").
bool verify_seal(const h5::File& f, const std::string& object, const std::string& what);

}  // namespace granular
