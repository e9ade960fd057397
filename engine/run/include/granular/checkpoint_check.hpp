#pragma once
// What a checkpoint must be before `shear --resume` uses any of it: sealed
// by its checksum (content_seal.hpp), made for this scene, every array of
// the scene's sizes, every index in range (event partners and kinds,
// counters), every number finite where the engine needs it finite, and its
// records in step with its time (series lengths, snapshots, trajectory
// frames). A refused checkpoint is kept where it is, and the message says so.
#include <string>

#include "granular/scene.hpp"
#include "granular/state.hpp"

namespace granular {

// Throws InputError naming the checkpoint, the HDF5 path and what was expected.
// `state` gives the sizes (grains, walls, spin) of the scene's world.
void check_checkpoint(const std::string& path, const Scene& scene, const State& state);

}  // namespace granular
