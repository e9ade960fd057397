#pragma once
// Shared helpers of the GoogleTest suites: scenes from inline JSON, packed
// worlds, and running an engine for a number of collisions.
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "granular/engine.hpp"
#include "granular/free_times.hpp"
#include "granular/packing.hpp"
#include "granular/scene.hpp"
#include "granular/thermal.hpp"

namespace granular::testing {

inline Scene periodic_scene(int n, double phi, double e = 1.0, nlohmann::json collision = {}) {
  nlohmann::json j = {{"name", "test"},
                      {"seed", 7},
                      {"geometry", {{"kind", "periodic"}, {"box", {1.0, 1.0, 1.0}}}},
                      {"grains", {{"count", n}, {"solid_fraction", phi}}},
                      {"initialise", {{"temperature", 1.0}}},
                      {"run", {{"end", {{"collisions", 1000}}}, {"sample", {{"time", 1.0}}}}}};
  collision["restitution"] = e;
  j["collision"] = collision;
  return scene_from_json(j, "<test>");
}

// A random packing at the scene's solid fraction with thermal velocities.
inline World packed_world(const Scene& scene) {
  World w = make_world(scene);
  compress(scene, w);
  thermalise(scene, w);
  return w;
}

inline double kinetic_energy(const State& s) {
  double ke = 0.5 * s.v.leftCols(s.grains).squaredNorm();
  if (s.has_spin()) ke += 0.5 * kSolidSphereQ * 0.25 * s.diameter * s.diameter * s.w.squaredNorm();
  return ke;
}

// Carnahan-Starling compressibility factor and contact value
// (docs/REFERENCES.md, "Carnahan-Starling").
inline double carnahan_starling(double phi) { return (1 + phi + phi * phi - phi * phi * phi) / std::pow(1 - phi, 3); }
inline double cs_contact(double phi) { return (1 - phi / 2) / std::pow(1 - phi, 3); }

}  // namespace granular::testing
