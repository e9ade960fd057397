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

template <class E>
void expect_same_with_look_ahead(const E& a, const E& b, const State& sa, const State& sb) {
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
    expect_same_with_look_ahead(on, off, w.state, off_world.state);
    EXPECT_EQ(on.observers.get<Dissipation>().sum, off.observers.get<Dissipation>().sum);
  }
}

TEST(LookAhead, ShearFlowEndsBitIdenticalWithoutIt) {
  nlohmann::json j = {{"name", "le"},
                      {"seed", 3},
                      {"geometry", {{"kind", "lees-edwards"}, {"box", {1.0, 1.0, 1.0}}, {"shear_rate", 2.0}}},
                      {"grains", {{"count", 1200}, {"solid_fraction", 0.45}}},
                      {"collision", {{"restitution", 0.9}}},
                      {"initialise", {{"temperature", 1e-3}}},
                      {"run", {{"end", {{"t_star", 10}}}}}};
  const Scene scene = scene_from_json(j, "<test>");
  const World packed = packed_world(scene);
  World a = packed, b = packed;
  using Sliding = Engine<Smooth<ConstantRestitution>, ObserverSet<Counts, VirialTensor>, SlidingImages>;
  Sliding on(a.geometry, a.state, {{0.9}});
  Sliding off(b.geometry, b.state, {{0.9}});
  on.set_look_ahead(kLookAhead);
  off.set_look_ahead({});
  on.start(0.0);
  off.start(0.0);
  on.run(kNever, 150000, ~0ull);
  off.run(kNever, 150000, ~0ull);
  ASSERT_GT(on.epoch(), 5);
  expect_same_with_look_ahead(on, off, a.state, b.state);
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
  on.set_look_ahead(kLookAhead);
  off.set_look_ahead({});
  on.start(0.0);
  off.start(0.0);
  on.run(kNever, 100000, ~0ull);
  off.run(kNever, 100000, ~0ull);
  ASSERT_GT(on.stats.collisions, 50000u);
  expect_same_with_look_ahead(on, off, a.state, b.state);
}
