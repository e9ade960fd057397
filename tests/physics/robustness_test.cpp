// Numerical safety at high density: no overlap beyond 1e-10 sigma after 1e7
// collisions at phi = 0.6, and a Lubachevsky-Stillinger packing of 4296
// grains at phi = 0.6 that is random, not crystalline.
#include <gtest/gtest.h>

#include "granular/analysis/bond_order.hpp"
#include "granular/error.hpp"
#include "support.hpp"

using namespace granular;
using namespace granular::testing;

TEST(Robustness, NoOverlapAfterTenMillionCollisionsAtPhi060) {
  Scene scene = periodic_scene(2000, 0.6);
  World w = packed_world(scene);
  Engine<Smooth<ConstantRestitution>> engine(w.geometry, w.state, {{1.0}});
  engine.start(0.0);
  const double E0 = kinetic_energy(w.state);
  double worst = 0;
  for (int block = 0; block < 10; ++block) {
    engine.run(kNever, (block + 1) * 1000000ull, ~0ull);
    worst = std::max(worst, largest_overlap(w, scene.diameter, engine.now()));
  }
  EXPECT_EQ(engine.stats.collisions, 10000000u);
  EXPECT_LT(worst, 1e-10);
  EXPECT_LT(std::abs(kinetic_energy(w.state) / E0 - 1), 1e-9);
}

TEST(Packing, ReachesPhi060RandomNotCrystalline) {
  nlohmann::json j = {{"name", "pack"},
                      {"geometry", {{"kind", "periodic"}, {"box", {1.0, 1.0, 1.0}}}},
                      {"grains", {{"count", 4296}, {"solid_fraction", 0.6}}}};
  Scene scene = scene_from_json(j, "<test>");
  World w = make_world(scene);
  PackingReport report = compress(scene, w);
  EXPECT_LT(report.largest_overlap, 1e-10);
  analysis::Positions x(scene.count, 3);
  for (int i = 0; i < scene.count; ++i) x.row(i) = w.state.r.col(i).transpose();
  analysis::Box box{scene.box, {true, true, true}};
  auto bonds = analysis::nearest_neighbours(x, box, 12);
  analysis::BondOrder order({6});
  auto global = order.region(order.bond_sums(bonds), bonds);
  // Global Q6 of a random packing is O(N^-1/2); fcc would give 0.575.
  EXPECT_LT(global.Q[0], 0.05);
}

TEST(Packing, RefusesAboveRandomClosePacking) {
  nlohmann::json j = {{"name", "pack"},
                      {"geometry", {{"kind", "periodic"}, {"box", {1.0, 1.0, 1.0}}}},
                      {"grains", {{"count", 1000}, {"solid_fraction", 0.66}}}};
  // A valid scene (a crystal could be that dense), but no packing reaches it.
  const Scene dense = scene_from_json(j, "<test>");
  World dense_world = make_world(dense);
  EXPECT_THROW(compress(dense, dense_world), InputError);
  // Just under: a small collision budget makes the jam show as a clear error.
  j["grains"]["solid_fraction"] = 0.64;
  j["initialise"] = {{"max_collisions_per_grain", 200}};
  Scene scene = scene_from_json(j, "<test>");
  World w = make_world(scene);
  try {
    compress(scene, w);
    FAIL() << "expected the compression to give up";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/grains/solid_fraction"), std::string::npos) << e.what();
  }
}
