// Homogeneous cooling in a periodic box (docs/REFERENCES.md, "Homogeneous
// cooling"): Haff's law for smooth spheres, per collision and in time, and the
// two-temperature equations of rough spheres (Huthmann & Zippelius 1997;
// Luding et al. 1998), both under molecular chaos at low density.
#include <gtest/gtest.h>

#include "support.hpp"

using namespace granular;
using namespace granular::testing;

TEST(Cooling, HaffLawSmoothSpheres) {
  const int n = 4000;
  const double phi = 0.05, e = 0.95;
  Scene scene = periodic_scene(n, phi, e);
  World w = packed_world(scene);
  Engine<Smooth<ConstantRestitution>> engine(w.geometry, w.state, {{e}});
  engine.start(0.0);
  const double T0 = 2 * kinetic_energy(w.state) / (3.0 * n);
  // Per collision per grain: d ln T / d tau = -(1 - e^2) / 3, exactly, under molecular chaos.
  const double tau_end = 6.0;
  engine.run(kNever, static_cast<std::uint64_t>(tau_end * n / 2), ~0ull);
  const double T = 2 * kinetic_energy(w.state) / (3.0 * n);
  const double tau = 2.0 * engine.stats.collisions / n;
  EXPECT_NEAR(std::log(T / T0) / tau, -(1 - e * e) / 3, 0.03 * (1 - e * e) / 3);
  // In time: T(t) = T0 / (1 + t/t0)^2, 1/t0 = (1 - e^2) Gamma_E(T0) / 6 with
  // Gamma_E = 4 n sigma^2 g(sigma+) sqrt(pi T / m) (Enskog, CS contact value).
  const double density = n / scene.box.prod(), sigma = scene.diameter;
  const double gamma_E = 4 * density * sigma * sigma * cs_contact(phi) * std::sqrt(M_PI * T0);
  const double t0 = 6 / ((1 - e * e) * gamma_E);
  EXPECT_NEAR(T / T0, 1 / std::pow(1 + engine.now() / t0, 2), 0.03);
}

TEST(Cooling, RoughSpheresTwoTemperatures) {
  const int n = 4000;
  const double phi = 0.05, e = 0.9, beta = 0.5;
  // Friction so large that Walton's rule always sticks: constant beta = beta0.
  Scene scene = periodic_scene(n, phi, e, {{"friction", 1e9}, {"beta0", beta}});
  World w = packed_world(scene);
  Walton<ConstantRestitution> rule{{e}, 1e9, beta};
  Engine<Walton<ConstantRestitution>> engine(w.geometry, w.state, rule);
  engine.start(0.0);
  const double I = kSolidSphereQ * 0.25 * scene.diameter * scene.diameter;
  auto temperatures = [&] {
    const State& s = w.state;
    return std::pair{s.v.squaredNorm() / (3.0 * n), I * s.w.squaredNorm() / (3.0 * n)};
  };
  // Integrate the equations per collision per grain (d tau = Gamma dt).
  const double q = kSolidSphereQ, eta = q * (1 + beta) / (2 * (1 + q));
  const double A = (1 - e * e) / 4 + eta * (1 - eta), B = eta * eta / q, C = (eta / q) * (1 - eta / q);
  auto [Ttr, Trot] = temperatures();
  double tau = 0;
  for (double tau_end : {1.0, 3.0, 6.0}) {
    engine.run(kNever, static_cast<std::uint64_t>(tau_end * n / 2), ~0ull);
    const double target = 2.0 * engine.stats.collisions / n;
    const int steps = 10000;
    const double h = (target - tau) / steps;
    for (int k = 0; k < steps; ++k) {  // explicit midpoint
      const double a1 = -(4.0 / 3) * (A * Ttr - B * Trot), b1 = (4.0 / 3) * (B * Ttr - C * Trot);
      const double Tm = Ttr + 0.5 * h * a1, Rm = Trot + 0.5 * h * b1;
      Ttr += h * -(4.0 / 3) * (A * Tm - B * Rm);
      Trot += h * (4.0 / 3) * (B * Tm - C * Rm);
    }
    tau = target;
    const auto [mtr, mrot] = temperatures();
    EXPECT_NEAR(mtr / Ttr, 1.0, 0.04) << "tau " << tau;
    EXPECT_NEAR(mrot / Trot, 1.0, 0.05) << "tau " << tau;
  }
}
