#pragma once
// Initial velocities: Maxwell-Boltzmann at the scene's temperature with zero
// total momentum, plus, in a sheared scene, the linear shear profile.
#include "granular/world.hpp"

namespace granular {

void thermalise(const Scene& scene, World& world);
// <|v - u(z)|^2> / 3 of the grains, u the imposed profile (zero if periodic).
double fluctuation_temperature(const Scene& scene, const State& state);
// The imposed profile: u_x(z) = U (2 z / Lz - 1) between walls, gamma (z - Lz / 2) in Lees-Edwards.
inline double shear_profile(const Scene& scene, double z) {
  if (scene.lees_edwards()) return scene.imposed_shear_rate * (z - 0.5 * scene.box.z());
  return scene.walls ? scene.walls->speed * (2 * z / scene.box.z() - 1) : 0.0;
}

}  // namespace granular
