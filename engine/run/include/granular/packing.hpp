#pragma once
// Lubachevsky-Stillinger compression (docs/REFERENCES.md, "Random
// packings"): from random points, every diameter
// grows at the same rate while the particles move and collide elastically,
// with the same event machinery as a run, until the scene's solid fraction.
// Between the walls of a Couette cell the (still) hemispheres grow too.
#include <cstdint>
#include <functional>

#include "granular/world.hpp"

namespace granular {

struct PackingReport {
  std::uint64_t collisions = 0;
  double largest_overlap = 0;  // over the final diameter
  int rescales = 0;
};

// Random close packing, with a little margin: above it no compression gets there.
inline constexpr double kRandomClosePacking = 0.645;

// Throws InputError naming /grains/solid_fraction when the scene asks for a
// fraction of the free volume at or above random close packing: no packing
// gets there. Only packing needs this; a denser scene (a crystal) is valid.
void require_packable(const Scene& scene);

// Places the grains of `world`, after require_packable. Throws InputError naming
// /grains/solid_fraction when the packing jams before the target (the
// collision budget of the scene runs out). `progress(fraction_reached)` is called now and then.
PackingReport compress(const Scene& scene, World& world, const std::function<void(double)>& progress = {});

// Largest overlap at time T of any pair (grains with grains or walls) and of
// grains with the backstops, over sigma; 0 if none.
double largest_overlap(const World& world, double sigma, double T);

}  // namespace granular
