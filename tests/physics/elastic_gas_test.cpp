// Elastic hard spheres in a periodic box against equilibrium results:
// Carnahan-Starling, the exact Z-Gamma identity, the Maxwell distribution,
// and energy conservation (docs/REFERENCES.md, "Hard-sphere equilibrium").
#include <gtest/gtest.h>

#include "support.hpp"

using namespace granular;
using namespace granular::testing;

namespace {

struct GasResult {
  double Z, Z_from_rate, drift_per_million;
  std::vector<double> vx;
};

GasResult run_gas(int n, double phi, std::uint64_t equilibrate, std::uint64_t collisions) {
  Scene scene = periodic_scene(n, phi);
  World w = packed_world(scene);
  Engine<Smooth<ConstantRestitution>, ObserverSet<Virial>> engine(w.geometry, w.state, {{1.0}});
  const double& virial = engine.observers.get<Virial>().sum;
  engine.start(0.0);
  engine.run(kNever, equilibrate, ~0ull);
  const double E0 = kinetic_energy(w.state);
  const double t0 = engine.now(), virial0 = virial;
  const std::uint64_t c0 = engine.stats.collisions;
  engine.run(kNever, equilibrate + collisions, ~0ull);
  const double t = engine.now() - t0;
  const double T = 2 * kinetic_energy(w.state) / (3.0 * n);
  GasResult r;
  r.Z = 1 + (virial - virial0) / (3.0 * n * T * t);
  const double gamma = 2.0 * (engine.stats.collisions - c0) / (n * t);  // collisions per grain per second
  r.Z_from_rate = 1 + gamma * scene.diameter / 6 * std::sqrt(M_PI / T);
  r.drift_per_million = std::abs(kinetic_energy(w.state) - E0) / E0 / (collisions / 1e6);
  for (int i = 0; i < n; ++i) r.vx.push_back(w.state.v(0, i) / std::sqrt(T));
  return r;
}

}  // namespace

TEST(ElasticGas, PressureAgainstCarnahanStarlingAndRateIdentity) {
  // Carnahan-Starling is within 0.3 % of simulation up to phi 0.45 (and
  // Allen & Tildesley); the finite-N effect at N = 2000 is below 0.5 %.
  for (double phi : {0.25, 0.45}) {
    GasResult r = run_gas(2000, phi, 400000, 3000000);
    EXPECT_NEAR(r.Z / carnahan_starling(phi), 1.0, 0.01) << "phi " << phi << " Z " << r.Z;
    // Exact at equilibrium: Z - 1 = (Gamma sigma / 6) sqrt(pi m / kT).
    EXPECT_NEAR((r.Z_from_rate - 1) / (r.Z - 1), 1.0, 0.01) << "phi " << phi;
    EXPECT_LT(r.drift_per_million, 1e-10);
  }
}

TEST(ElasticGas, RelaxesToMaxwellBoltzmann) {
  // Start every grain at the same speed in a random direction: far from Maxwell.
  Scene scene = periodic_scene(3000, 0.3);
  World w = packed_world(scene);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1);
  for (int i = 0; i < w.state.grains; ++i) w.state.v.col(i) = Vec3(g(rng), g(rng), g(rng)).normalized();
  Engine<Smooth<ConstantRestitution>> engine(w.geometry, w.state, {{1.0}});
  engine.start(0.0);
  engine.run(kNever, 20ull * 3000, ~0ull);  // ~13 collisions per grain
  const double T = 2 * kinetic_energy(w.state) / (3.0 * 3000);
  // Moments of the components: <v^2> = T, <v^4> = 3 T^2 for a Gaussian.
  double m2 = 0, m4 = 0;
  int count = 0;
  std::vector<double> u;
  for (int i = 0; i < 3000; ++i)
    for (int d = 0; d < 3; ++d) {
      const double x = w.state.v(d, i) / std::sqrt(T);
      m2 += x * x;
      m4 += x * x * x * x;
      u.push_back(x);
      ++count;
    }
  EXPECT_NEAR(m4 / count / std::pow(m2 / count, 2), 3.0, 0.15);  // was 1.8 at the start
  // Kolmogorov-Smirnov distance to the unit normal: 1.63/sqrt(n) is the 1 % level.
  std::sort(u.begin(), u.end());
  double ks = 0;
  for (std::size_t k = 0; k < u.size(); ++k) {
    const double F = 0.5 * std::erfc(-u[k] / std::sqrt(2.0));
    ks = std::max({ks, std::abs(F - double(k) / u.size()), std::abs(F - double(k + 1) / u.size())});
  }
  EXPECT_LT(ks, 1.63 / std::sqrt(double(u.size())));
}

TEST(ElasticGas, FreeTimesTileEachGrainsTimelineAndCostNothingWhenOff) {
  // Each grain's free times tile its timeline between its first and last
  // collision, so their mean is the inverse of the collision rate per grain,
  // 1 / Gamma with Gamma = 2 C / (N t), to within 1 / (collisions a grain).
  const int n = 1000;
  Scene scene = periodic_scene(n, 0.25);
  World w = packed_world(scene);
  Engine<Smooth<ConstantRestitution>> engine(w.geometry, w.state, {{1.0}});
  engine.start(0.0);
  engine.run(kNever, 200000, ~0ull);
  // Neither TC nor free times asked for: no grain's last collision was kept.
  for (int i = 0; i < n; ++i) ASSERT_EQ(w.state.last_collision[i], -kNever) << "grain " << i;

  // The same gas on, with the free-time observer from t0.
  const double t0 = engine.now();
  using Observers = ObserverSet<FreeTimes>;
  Engine<Smooth<ConstantRestitution>, Observers> counted(w.geometry, w.state, {{1.0}}, std::nullopt, kDefaultSkin,
                                                         Observers(FreeTimes(t0, n)));
  counted.start(t0);
  counted.run(kNever, 400000, ~0ull);  // 800 collisions a grain
  const double t = counted.now() - t0;
  const std::uint64_t collisions = counted.stats.collisions;
  const double gamma = 2.0 * double(collisions) / (n * t);
  const auto& h = counted.observers.get<FreeTimes>().free_times;
  // The first collision of each grain after t0 has no free time before it.
  EXPECT_EQ(h.samples, 2 * collisions - n);
  EXPECT_NEAR(h.mean() * gamma, 1.0, 0.01);
  std::uint64_t binned = 0;
  for (const std::uint64_t c : h.counts) binned += c;
  EXPECT_EQ(binned, h.samples);
  EXPECT_EQ(h.counts.front() + h.counts.back(), 0u);  // no free time below 1e-12 s or above 1e4 s
}
