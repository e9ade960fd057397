#pragma once
// A scene made concrete: the geometry and the particles, with the wall
// hemispheres placed on their jittered lattices.
#include <random>

#include "granular/geometry.hpp"
#include "granular/scene.hpp"
#include "granular/state.hpp"

namespace granular {

struct World {
  Geometry geometry;
  State state;
};

// Random streams, one per purpose, all from the scene's seed.
enum class Stream : std::uint64_t { Walls = 1, Positions = 2, PackingVelocities = 3, Thermal = 4 };
std::mt19937_64 random_stream(const Scene& scene, Stream stream);

// Geometry and storage for the scene; walls placed and moving at +-U, grains
// all at the origin (the packing places them). Spin only for rough scenes.
World make_world(const Scene& scene);
// Wall velocities zero (for the compression) or at +-U.
void set_wall_motion(const Scene& scene, World& world, bool moving);

}  // namespace granular
