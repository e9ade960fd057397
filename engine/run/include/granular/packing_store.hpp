#pragma once
// Packings shared between scenes. A packing and its first velocities follow
// from the scene's /seed, /geometry, /grains/count, /grains/solid_fraction and
// /initialise alone (scene_match.hpp), so scenes that differ only in their
// collision law, length or observers need one: runs B, C and D of the paper,
// A, E, F and G, a run and its calibration or fidelity point. A store is a
// folder of init.h5 files, each named by the SHA-256 of those keys and of the
// initialise program's own bytes (a rebuilt program never takes an older
// one's packing). The entry of a key is locked while it is looked up or made:
// a second initialise of the same packing waits for the first, then takes it.
#include <string>

#include "granular/h5.hpp"
#include "granular/packing.hpp"
#include "granular/stage.hpp"
#include "granular/world.hpp"

namespace granular {

struct Packed {
  World world;
  PackingReport report;
};

// An init.h5's contents, written into `f` and read back: the grains and walls
// at time 0 and the report under /packing. Both directions are here, so the
// layout has one definition.
void write_packed(const h5::File& f, const Scene& scene, const Packed& p);

class PackingStore {
 public:
  // Creates `folder` if absent (OutputError if it cannot), locks the scene's entry.
  PackingStore(const std::string& folder, const Scene& scene);

  const std::string& entry() const { return entry_; }  // <folder>/<key>.h5
  bool has() const;
  // The entry's packing, read as shear reads an init.h5; InputError naming the
  // entry if it was not written by initialise for these packing keys.
  Packed read(const Scene& scene) const;

 private:
  std::string entry_;
  OutputLock lock_;
};

}  // namespace granular
