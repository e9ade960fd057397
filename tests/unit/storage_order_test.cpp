// Where the engine stores a particle decides nothing: an engine that stores
// them again along a Morton curve after every few events per particle ends
// bit-identical to one that keeps them in grain-id order, and shows its
// events and lists by id. The queue breaks ties between equal times by key.
#include <gtest/gtest.h>

#include "support.hpp"

using namespace granular;
using namespace granular::testing;

TEST(StorageOrder, ReorderedRoughGasEndsBitIdenticalToOneInIdOrder) {
  Scene scene = periodic_scene(1500, 0.45, 0.9, {{"friction", 0.3}, {"beta0", 0.4}});
  const World packed = packed_world(scene);
  World a = packed, b = packed;
  using Rule = Walton<ConstantRestitution>;
  using Set = ObserverSet<Counts, Virial, Dissipation>;
  Engine<Rule, Set> often(a.geometry, a.state, {{0.9}, 0.3, 0.4}, 0.0);  // TC 0: reads last collisions
  Engine<Rule, Set> never(b.geometry, b.state, {{0.9}, 0.3, 0.4}, 0.0);
  often.set_reorder_period(1);
  never.set_reorder_period(0);
  often.start(0.0);
  never.start(0.0);
  for (int chunk = 1; chunk <= 4; ++chunk) {  // rescaled in between, as a packing does
    often.run(kNever, 40000u * chunk, ~0ull);
    never.run(kNever, 40000u * chunk, ~0ull);
    often.rescale(1.5);
    never.rescale(1.5);
  }
  ASSERT_GT(often.stats.events, 20u * 1500u);  // reordered many times
  expect_same_run(often, never, a.state, b.state);
  EXPECT_EQ(often.observers.get<Virial>().sum, never.observers.get<Virial>().sum);
  EXPECT_EQ(often.observers.get<Dissipation>().sum, never.observers.get<Dissipation>().sum);
  EXPECT_TRUE(a.state.last_collision == b.state.last_collision);
}

TEST(StorageOrder, ReorderedShearFlowEndsBitIdenticalToOneInIdOrder) {
  // Lees-Edwards: each epoch's boundary layers relinked from the cells, in storage order.
  const Scene scene = lees_edwards_scene();
  const World packed = packed_world(scene);
  World a = packed, b = packed;
  using Sliding = Engine<Smooth<ConstantRestitution>, ObserverSet<Counts, VirialTensor, Dissipation>, SlidingImages>;
  Sliding often(a.geometry, a.state, {{0.9}});
  Sliding never(b.geometry, b.state, {{0.9}});
  often.set_reorder_period(1);
  never.set_reorder_period(0);
  often.start(0.0);
  never.start(0.0);
  often.run(kNever, 150000, ~0ull);
  never.run(kNever, 150000, ~0ull);
  ASSERT_GT(often.epoch(), 5);
  expect_same_run(often, never, a.state, b.state);
  EXPECT_TRUE(often.observers.get<VirialTensor>().sum == never.observers.get<VirialTensor>().sum);
}

TEST(StorageOrder, RestoredFromIdOrderedEventsGoesOnAsBefore) {
  Scene scene = periodic_scene(1000, 0.5);
  World a = packed_world(scene);
  World b = a;
  Engine<Smooth<ConstantRestitution>> run(a.geometry, a.state, {{1.0}});
  run.set_reorder_period(2);
  run.start(0.0);
  run.run(kNever, 30000, ~0ull);
  // What a checkpoint keeps, by id, into a fresh engine.
  b.state = a.state;
  const Neighbourhoods near = run.neighbourhoods();
  Engine<Smooth<ConstantRestitution>> resumed(b.geometry, b.state, {{1.0}});
  resumed.stats = run.stats;
  resumed.restore(run.now(), near.centres(), near.reaches(), run.events());
  run.run(kNever, 60000, ~0ull);
  resumed.run(kNever, 60000, ~0ull);
  expect_same_run(run, resumed, a.state, b.state);
}

TEST(StorageOrder, EqualTimesGoToTheLowerKey) {
  EventQueue q;
  std::vector<Event> events(4);
  for (int i = 0; i < 4; ++i) events[i] = Event{1.0 + (i == 2), -1, 0, EventKind::Renew};
  q.rebuild(events, {30, 20, 0, 10});  // particle 3 has the lowest key among the times 1.0
  EXPECT_EQ(q.top(), 3);
  q.set(3, Event{5.0, -1, 0, EventKind::Renew});
  EXPECT_EQ(q.top(), 1);
  q.set(1, Event{5.0, -1, 0, EventKind::Renew});
  EXPECT_EQ(q.top(), 0);
  q.set(0, Event{5.0, -1, 0, EventKind::Renew});
  EXPECT_EQ(q.top(), 2);
  q.set(2, Event{5.0, -1, 0, EventKind::Renew});
  EXPECT_EQ(q.top(), 2);  // key 0 first among the four at 5.0
}
