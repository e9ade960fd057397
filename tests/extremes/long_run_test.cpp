// 1e8 collisions of an elastic gas at phi 0.6: the largest overlap stays at
// round-off, does not grow with the run, and the energy stays put.
#include "extremes.hpp"

using namespace granular;
using namespace granular::extremes;

TEST(LongRun, HundredMillionCollisionsAtPhi060) {
  Row row("periodic, phi 0.6, e = 1, 1e8 collisions");
  const Scene scene = scene_from_json(periodic(1000, 0.6), "<extremes>");
  World w = initial_world(scene);
  // Ten blocks of 1e7, each checked; the worst of the first and the last
  // halves compared, so that a slow growth shows.
  std::vector<double> overlaps;
  Result total;
  total.ended = true;
  const double E0 = kinetic_energy(w.state);
  Engine<Smooth<ConstantRestitution>> engine(w.geometry, w.state, {{1.0}});
  engine.start(0.0);
  for (int b = 1; b <= 10; ++b) {
    const StopReason why = engine.run(kNever, b * 10000000ull, 100000000ull);
    total.ended = total.ended && why == StopReason::Collisions;
    const Invariants inv = check(w, scene.diameter, engine.now());
    total.finite = total.finite && inv.finite;
    total.worst_outside = std::max(total.worst_outside, inv.outside);
    overlaps.push_back(inv.overlap);
  }
  total.collisions = engine.stats.collisions;
  total.worst_overlap = *std::max_element(overlaps.begin(), overlaps.end());
  total.energy_drift = (kinetic_energy(w.state) - E0) / E0;
  expect_invariants(total);
  EXPECT_EQ(total.collisions, 100000000u);
  EXPECT_LT(std::abs(total.energy_drift), 1e-8);
  const double first = *std::max_element(overlaps.begin(), overlaps.begin() + 5);
  const double last = *std::max_element(overlaps.begin() + 5, overlaps.end());
  EXPECT_LE(last, std::max(10 * first, 1e-12)) << "the overlap grows with the run";
  row.set(total,
          "no overlap growth (worst of the first / last 5e7: " + short_number(first) + " / " + short_number(last) + ")",
          "1000");
}
