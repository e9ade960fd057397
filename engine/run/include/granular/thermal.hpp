#pragma once
// Initial velocities: Maxwell-Boltzmann at the scene's temperature with zero
// total momentum, plus, in a sheared scene, the linear shear profile.
#include "granular/world.hpp"

namespace granular {

void thermalise(const Scene& scene, World& world);
// <|v - u(z)|^2> / 3 of the grains, u the imposed profile (shear_profile, scene.hpp).
double fluctuation_temperature(const Scene& scene, const State& state);

}  // namespace granular
