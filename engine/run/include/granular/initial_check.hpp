#pragma once
// The geometry of init.h5 as shear reads it, checked before the run: every
// grain inside the cell (between the backstops of a Couette cell), no grain
// overlapping another or a wall hemisphere beyond round-off, hemispheres in
// their wall planes, and velocities such as initialise draws them. Grains
// at one place or a grain below a wall would otherwise run on (or end as an
// "inelastic collapse", blaming the scene). O(N): a cell list.
#include <string>

#include "granular/scene.hpp"
#include "granular/world.hpp"

namespace granular {

// Overlap allowed by round-off, over sigma (initialise leaves ~1e-15).
inline constexpr double kInitialOverlap = 1e-9;

// Throws InputError naming `file`, the dataset and the grain index.
void check_initial_world(const Scene& scene, const World& world, const std::string& file);

}  // namespace granular
