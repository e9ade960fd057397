// The look-ahead (engine.hpp, fetch_ahead) only asks for cache lines: an
// engine with it on ends bit-identical to one with it off, at any distances,
// in a rough gas that reads spins and last collisions, in a Lees-Edwards
// flow and in a sheared cell between walls. It is on from kLookAheadFrom
// particles.
#include <gtest/gtest.h>

#include "support.hpp"

using namespace granular;
using namespace granular::testing;

namespace {

// The same engine and state with the look-ahead at its default distances and off, each run to
// `collisions` from time 0.
template <class E>
void run_on_and_off(E& on, E& off, std::uint64_t collisions) {
  on.set_look_ahead(kLookAhead);
  off.set_look_ahead({});
  for (E* e : {&on, &off}) {
    e->start(0.0);
    e->run(kNever, collisions, ~0ull);
  }
}

constexpr LookAhead kAheadNear{1, 1, 0}, kAheadFar{12, 6, 3};

}  // namespace

TEST(LookAhead, OnFromItsSize) {
  EXPECT_FALSE(default_look_ahead(kLookAheadFrom - 1).on());
  EXPECT_TRUE(default_look_ahead(kLookAheadFrom).on());
  Scene scene = periodic_scene(500, 0.3);
  World w = packed_world(scene);
  Engine<Smooth<ConstantRestitution>> engine(w.geometry, w.state, {{1.0}});
  EXPECT_FALSE(engine.look_ahead().on());
}

TEST(LookAhead, RoughGasEndsBitIdenticalWithoutIt) {
  Scene scene = periodic_scene(1500, 0.45, 0.9, {{"friction", 0.3}, {"beta0", 0.4}});
  const World packed = packed_world(scene);
  using Rule = Walton<ConstantRestitution>;
  using Set = ObserverSet<Counts, Virial, Dissipation>;
  World off_world = packed;
  Engine<Rule, Set> off(off_world.geometry, off_world.state, {{0.9}, 0.3, 0.4}, 0.0);  // TC 0: last collisions
  off.set_look_ahead({});
  off.start(0.0);
  for (const LookAhead a : {kAheadNear, kLookAhead, kAheadFar}) {
    World w = packed;
    Engine<Rule, Set> on(w.geometry, w.state, {{0.9}, 0.3, 0.4}, 0.0);
    on.set_look_ahead(a);
    on.start(0.0);
    on.run(kNever, 60000, ~0ull);
    on.rescale(1.5);
    on.run(kNever, 120000, ~0ull);
    if (a.open == kAheadNear.open) {
      off.run(kNever, 60000, ~0ull);
      off.rescale(1.5);
      off.run(kNever, 120000, ~0ull);
    }
    expect_same_run(on, off, w.state, off_world.state);
    EXPECT_EQ(on.observers.get<Dissipation>().sum, off.observers.get<Dissipation>().sum);
  }
}

TEST(LookAhead, ShearFlowEndsBitIdenticalWithoutIt) {
  const Scene scene = lees_edwards_scene();
  const World packed = packed_world(scene);
  World a = packed, b = packed;
  using Sliding = Engine<Smooth<ConstantRestitution>, ObserverSet<Counts, VirialTensor>, SlidingImages>;
  Sliding on(a.geometry, a.state, {{0.9}});
  Sliding off(b.geometry, b.state, {{0.9}});
  run_on_and_off(on, off, 150000);
  ASSERT_GT(on.epoch(), 5);
  expect_same_run(on, off, a.state, b.state);
  EXPECT_TRUE(on.observers.get<VirialTensor>().sum == off.observers.get<VirialTensor>().sum);
}

TEST(LookAhead, CellBetweenWallsEndsBitIdenticalWithoutIt) {
  nlohmann::json j = {
      {"name", "couette"},
      {"seed", 5},
      {"geometry",
       {{"kind", "couette"}, {"box", {0.5, 0.5, 0.497}}, {"walls", {{"lattice", {10, 10}}, {"speed", 0.994}}}}},
      {"grains", {{"count", 600}, {"solid_fraction", 0.5}}},
      {"collision", {{"restitution", 0.93}}},
      {"run", {{"end", {{"t_star", 1}}}}}};
  const Scene scene = scene_from_json(j, "<test>");
  const World packed = packed_world(scene);
  World a = packed, b = packed;
  Engine<Smooth<ConstantRestitution>, ObserverSet<Counts>> on(a.geometry, a.state, {{0.93}});
  Engine<Smooth<ConstantRestitution>, ObserverSet<Counts>> off(b.geometry, b.state, {{0.93}});
  run_on_and_off(on, off, 100000);
  ASSERT_GT(on.stats.collisions, 50000u);
  expect_same_run(on, off, a.state, b.state);
}
