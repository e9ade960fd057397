#pragma once
// Scenes the schema accepts but that would never end, or fill the disk
// without a word, refused when the scene is loaded with the key and the
// bound: a time series of more than kMostSamples samples, a trajectory or
// snapshots beyond kMostRecordBytes, a packing budget of more collisions than
// a machine makes in months. A run that ends only by collisions cannot be
// judged up front: shear checks it as it goes (check_record_growth).
// initialise.growth_rate has its bounds in the schema.
#include <cstdint>

#include "granular/scene.hpp"

namespace granular {

inline constexpr double kMostSamples = 1e7;  // per series: 72 B a sample in memory
inline constexpr double kMostRecordBytes = 4.0 * (1ull << 30);  // trajectory, and snapshots, each
inline constexpr double kMostPackingCollisions = 1e13;  // about a CPU-year

// The neighbourhood skin the engine runs with, in diameters, which sets the
// smallest periodic side a scene may have (scene.cpp). It is the core's
// kDefaultSkin (neighbourhoods.hpp), out of this library's sight: world.cpp,
// which sees both, checks at compile time that the two agree.
inline constexpr double kSceneSkin = 0.4;

// Throws InputError naming scene.file, the JSON pointer, the size and the bound.
void refuse_endless(const Scene& scene);

// The same bounds for what a run has recorded by simulated time T (seconds),
// for runs that end by a collision count; and, sooner, more than a million
// samples at over kSamplesPerCollision per collision: an interval far
// below the time between collisions, heading for the bound at every step.
inline constexpr double kSamplesPerCollision = 1000;
void check_record_growth(const Scene& scene, double T, std::uint64_t collisions);

}  // namespace granular
