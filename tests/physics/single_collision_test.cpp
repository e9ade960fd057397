// One collision through the event loop: two grains on a collision course in
// a periodic box, and one grain against a wall hemisphere of a Couette cell.
#include <gtest/gtest.h>

#include "support.hpp"

using namespace granular;
using namespace granular::testing;

TEST(EngineCollision, RoughPairConservesMomentaAndHitsAtContact) {
  Scene scene = periodic_scene(2, 0.01, 1.0, {{"friction", 1e9}, {"beta0", 1.0}});
  World w = make_world(scene);
  State& s = w.state;
  const double sigma = s.diameter;
  s.r.col(0) = Vec3(0.3, 0.5, 0.5);
  s.r.col(1) = Vec3(0.7, 0.5 + 0.3 * sigma, 0.5);
  s.v.col(0) = Vec3(1, 0.1, 0);
  s.v.col(1) = Vec3(-1, 0, 0.2);
  s.w.col(0) = Vec3(1, 2, 3);
  s.w.col(1) = Vec3(-2, 0, 1);
  const double I = kSolidSphereQ * 0.25 * sigma * sigma;
  auto L = [&](double T) {
    Vec3 l = Vec3::Zero();
    for (int i = 0; i < 2; ++i) l += s.position_at(i, T).cross(Vec3(s.v.col(i))) + I * Vec3(s.w.col(i));
    return l;
  };
  const Vec3 P0 = s.v.col(0) + s.v.col(1);
  const double E0 = kinetic_energy(s);
  Engine<Walton<ConstantRestitution>, ObserverSet<Counts>> engine(w.geometry, s, {{1.0}, 1e9, 1.0});
  engine.start(0.0);
  const Vec3 L0 = L(0.0);
  engine.run(kNever, 1, ~0ull);
  ASSERT_EQ(engine.observers.get<Counts>().grain_grain, 1u);
  const double T = engine.now();
  EXPECT_NEAR((s.position_at(0, T) - s.position_at(1, T)).norm(), sigma, 1e-12);
  EXPECT_LT((Vec3(s.v.col(0) + s.v.col(1)) - P0).norm(), 1e-14);
  EXPECT_LT((L(T) - L0).norm(), 1e-13);
  EXPECT_NEAR(kinetic_energy(s), E0, 1e-13 * E0);  // e = 1, beta = +1
}

TEST(EngineCollision, GrainOnMovingWallHemisphere) {
  nlohmann::json j = {{"name", "wall"},
                      {"geometry",
                       {{"kind", "couette"},
                        {"box", {1.0, 1.0, 0.5}},
                        {"walls", {{"lattice", {20, 20}}, {"jitter", 0.0}, {"speed", 1.0}}}}},
                      {"grains", {{"count", 1}, {"solid_fraction", 1e-4}}},
                      {"collision", {{"restitution", 0.8}}}};
  Scene scene = scene_from_json(j, "<test>");
  // One grain of diameter 0.05 (the wall hemispheres share it) falling onto a hemisphere.
  scene.diameter = 0.05;
  World w = make_world(scene);
  State& s = w.state;
  s.r.col(0) = Vec3(0.525, 0.525, 0.3);
  s.v.col(0) = Vec3(0, 0, -1);
  using Observers = ObserverSet<Counts, WallMomentum>;
  Engine<Smooth<ConstantRestitution>, Observers> engine(w.geometry, s, {{0.8}}, std::nullopt, kDefaultSkin,
                                                        Observers(Counts{}, WallMomentum(s, 0.5 * scene.box.z())));
  engine.start(0.0);
  engine.run(kNever, 1, ~0ull);
  ASSERT_EQ(engine.stats.collisions, 1u);
  EXPECT_EQ(engine.observers.get<Counts>().grain_wall, 1u);
  // It hit the bottom wall (moving at -U): find the hemisphere and check g_n' = -e g_n.
  const double T = engine.now();
  int hit = -1;
  for (int k = s.grains; k < s.size(); ++k)
    if (std::abs((s.position_at(0, T) - s.position_at(k, T)).norm() - 0.05) < 1e-10) hit = k;
  ASSERT_GE(hit, 0);
  const Vec3 n = (s.position_at(0, T) - s.position_at(hit, T)).normalized();
  const Vec3 U = s.v.col(hit);
  EXPECT_NEAR((Vec3(s.v.col(0)) - U).dot(n), -0.8 * (Vec3(0, 0, -1) - U).dot(n), 1e-12);
  EXPECT_DOUBLE_EQ(U.x(), -1.0);  // the wall is untouched
  // The momentum the grain took is booked on the bottom wall.
  EXPECT_LT((engine.observers.get<WallMomentum>().sum[0] - (Vec3(s.v.col(0)) - Vec3(0, 0, -1))).norm(), 1e-14);
}

// Two grains closing through the corner of the box, so that each sees the
// other through an image along x, y and z, and both first leave their
// neighbourhoods (wrapping into the box) before they are linked: the pair
// must meet at the time of free flight and exchange velocities (e = 1).
TEST(EngineCollision, PairThroughTheCornerImageHitsOnTime) {
  Scene scene = periodic_scene(2, 0.01);
  World w = make_world(scene);
  State& s = w.state;
  const double sigma = s.diameter, gap = 0.3;
  const double a = gap / std::sqrt(3.0);  // the separation along each side
  s.r.col(0) = Vec3(0.05, 0.05, 0.05);
  s.r.col(1) = Vec3(1.05 - a, 1.05 - a, 1.05 - a);
  s.v.col(0) = Vec3(-0.5, -0.5, -0.5);
  s.v.col(1) = Vec3(0.5, 0.5, 0.5);
  Engine<Smooth<ConstantRestitution>, ObserverSet<Counts>> engine(w.geometry, s, {{1.0}});
  engine.start(0.0);
  engine.run(kNever, 1, ~0ull);
  ASSERT_EQ(engine.observers.get<Counts>().grain_grain, 1u);
  EXPECT_GE(engine.stats.neighbourhood_updates, 2u);  // both renewed before they met
  EXPECT_NEAR(engine.now(), (gap - sigma) / std::sqrt(3.0), 1e-13);
  const double T = engine.now();
  EXPECT_NEAR(w.geometry.minimum_image(s.position_at(0, T) - s.position_at(1, T)).norm(), sigma, 1e-12);
  EXPECT_LT((Vec3(s.v.col(0)) - Vec3(0.5, 0.5, 0.5)).norm(), 1e-14);
  EXPECT_LT((Vec3(s.v.col(1)) - Vec3(-0.5, -0.5, -0.5)).norm(), 1e-14);
}

TEST(EngineCollision, ALonePairMeetsAgainAndAgain) {
  // Two grains alone in a periodic box meet head on, then again through the images: every
  // collision after the first is a repeat, and an elastic head-on impulse is the closing speed.
  Scene scene = periodic_scene(2, 0.01);
  World w = make_world(scene);
  State& s = w.state;
  s.r.col(0) = Vec3(0.3, 0.5, 0.5);
  s.r.col(1) = Vec3(0.7, 0.5, 0.5);
  s.v.col(0) = Vec3(0.5, 0, 0);
  s.v.col(1) = Vec3(-0.5, 0, 0);
  using Observers = ObserverSet<FreeTimes>;
  Engine<Smooth<ConstantRestitution>, Observers> engine(w.geometry, s, {{1.0}}, std::nullopt, kDefaultSkin,
                                                        Observers(FreeTimes(0, s.grains)));
  const FreeTimes& log = engine.observers.get<FreeTimes>();
  engine.start(0.0);
  engine.run(kNever, 5, ~0ull);
  EXPECT_EQ(log.impulses.samples, 5u);
  EXPECT_EQ(log.repeats, 4u);
  EXPECT_NEAR(log.impulses.sum, 5 * 1.0, 1e-12);
  EXPECT_EQ(log.repeat_free_times.samples, 8u);  // both grains' free times
  EXPECT_EQ(log.free_times.samples, 8u);
  EXPECT_NEAR(log.counted_virial, 5 * s.diameter * 1.0, 1e-12);
  EXPECT_NEAR(log.repeat_virial, 4 * s.diameter * 1.0, 1e-12);
}
