#include "granular/packing_store.hpp"

#include <filesystem>
#include <system_error>

#include "granular/content_seal.hpp"
#include "granular/error.hpp"
#include "granular/h5md_io.hpp"
#include "granular/scene_match.hpp"

namespace granular {
namespace {

std::string entry_of(const std::string& folder, const Scene& scene) {
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec || !std::filesystem::is_directory(folder))
    throw OutputError(folder + ": --packings: cannot create the folder (" + ec.message() +
                      "); expected a writable folder or a new name");
  static const std::string program = sha256_of_file("/proc/self/exe");
  const std::string key = sha256_of_text(scene_projection(scene.json, "initialise").dump() + "\n" + program);
  return (std::filesystem::path(folder) / (key + ".h5")).string();
}

}  // namespace

void write_packed(const h5::File& f, const Scene& scene, const Packed& p) {
  write_state_frame(f, scene, p.world.state, 0.0, 0.0);
  h5::make_group(f, "/packing");
  h5::write_attr(f, "/packing", "collisions", static_cast<std::int64_t>(p.report.collisions));
  h5::write_attr(f, "/packing", "largest_overlap", p.report.largest_overlap);
  h5::write_attr(f, "/packing", "rescales", static_cast<std::int64_t>(p.report.rescales));
}

PackingStore::PackingStore(const std::string& folder, const Scene& scene)
    : entry_(entry_of(folder, scene)), lock_(entry_, true) {}

bool PackingStore::has() const { return std::filesystem::is_regular_file(entry_); }

Packed PackingStore::read(const Scene& scene) const {
  const h5::File f = open_input(entry_, "initialise");
  check_scene_matches(f, "initialise", scene);
  Packed p{read_initial_world(scene, f), {}};
  p.report.collisions = static_cast<std::uint64_t>(h5::read_attr_int(f, "/packing", "collisions"));
  p.report.largest_overlap = h5::read_attr_double(f, "/packing", "largest_overlap");
  p.report.rescales = static_cast<int>(h5::read_attr_int(f, "/packing", "rescales"));
  return p;
}

}  // namespace granular
