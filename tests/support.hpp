#pragma once
// Shared helpers of the GoogleTest suites: scenes from inline JSON, packed
// worlds, and running an engine for a number of collisions.
#include <gtest/gtest.h>

#include <algorithm>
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

// Smooth spheres (e 0.9) in Lees-Edwards shear at phi 0.45, 1200 grains: every few events a new
// epoch relinks the boundary layers.
inline Scene lees_edwards_scene() {
  nlohmann::json j = {{"name", "le"},
                      {"seed", 3},
                      {"geometry", {{"kind", "lees-edwards"}, {"box", {1.0, 1.0, 1.0}}, {"shear_rate", 2.0}}},
                      {"grains", {{"count", 1200}, {"solid_fraction", 0.45}}},
                      {"collision", {{"restitution", 0.9}}},
                      {"initialise", {{"temperature", 1e-3}}},
                      {"run", {{"end", {{"t_star", 10}}}}}};
  return scene_from_json(j, "<test>");
}

// A random packing at the scene's solid fraction with thermal velocities.
inline World packed_world(const Scene& scene) {
  World w = make_world(scene);
  compress(scene, w);
  thermalise(scene, w);
  return w;
}

// Every entry of every list, by id, sorted: the lists as sets.
inline std::vector<std::pair<int, std::int32_t>> list_entries(const Neighbourhoods& near, int n) {
  std::vector<std::pair<int, std::int32_t>> all;
  for (int i = 0; i < n; ++i)
    for (const std::int32_t e : near.of(i)) all.emplace_back(i, e);
  std::sort(all.begin(), all.end());
  return all;
}

// Two engines (and their states) that ran the same scene the same way, exactly: the same operations
// on the same numbers in the same order give the same counts, state, events and lists, to the bit.
template <class E>
void expect_same_run(const E& a, const E& b, const State& sa, const State& sb) {
  EXPECT_EQ(a.stats.events, b.stats.events);
  EXPECT_EQ(a.stats.collisions, b.stats.collisions);
  EXPECT_EQ(a.stats.stale, b.stats.stale);
  EXPECT_EQ(a.now(), b.now());
  EXPECT_TRUE(sa.r == sb.r);
  EXPECT_TRUE(sa.v == sb.v);
  EXPECT_TRUE(sa.w == sb.w);
  EXPECT_TRUE(sa.t == sb.t);
  EXPECT_TRUE(sa.image == sb.image);
  EXPECT_EQ(sa.counter, sb.counter);
  EXPECT_TRUE(sa.last_collision == sb.last_collision);
  const std::vector<Event> ea = a.events(), eb = b.events();
  ASSERT_EQ(ea.size(), eb.size());
  for (std::size_t i = 0; i < ea.size(); ++i) {
    EXPECT_EQ(ea[i].time, eb[i].time) << i;
    EXPECT_EQ(ea[i].partner, eb[i].partner) << i;
    EXPECT_EQ(ea[i].kind, eb[i].kind) << i;
  }
  EXPECT_EQ(list_entries(a.neighbourhoods(), sa.size()), list_entries(b.neighbourhoods(), sb.size()));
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
