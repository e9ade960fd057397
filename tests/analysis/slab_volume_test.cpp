// The exact volume of a ball inside a slab: limits and a Monte Carlo check.
#include "granular/analysis/slab_volume.hpp"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

using namespace granular::analysis;

namespace {
using std::numbers::pi;
}

TEST(SlabVolume, BallFarFromTheWallsIsWhole) {
  EXPECT_NEAR(ball_volume_in_slab(1.0, 5.0, 0.0, 10.0), 4.0 / 3.0 * pi, 1e-12);
}

TEST(SlabVolume, BallCentredOnAWallIsHalf) {
  EXPECT_NEAR(ball_volume_in_slab(1.0, 0.0, 0.0, 10.0), 2.0 / 3.0 * pi, 1e-12);
  EXPECT_NEAR(ball_volume_in_slab(1.0, 10.0, 0.0, 10.0), 2.0 / 3.0 * pi, 1e-12);
}

TEST(SlabVolume, BallWiderThanTheSlabIsACylinderSlice) {
  // A ball of radius r centred in a slab of thickness 2h: pi (2 r^2 h - 2 h^3 / 3).
  const double r = 3.0, h = 0.5;
  EXPECT_NEAR(ball_volume_in_slab(r, 0.0, -h, h), pi * (2 * r * r * h - 2 * h * h * h / 3), 1e-12);
}

TEST(SlabVolume, OutsideTheSlabIsZeroAndShellsAdd) {
  EXPECT_NEAR(ball_volume_in_slab(1.0, -3.0, 0.0, 1.0), 0.0, 1e-12);
  const double a = shell_volume_in_slab(0.2, 0.5, 0.1, 0.0, 1.0);
  const double b = shell_volume_in_slab(0.5, 0.9, 0.1, 0.0, 1.0);
  EXPECT_NEAR(a + b, shell_volume_in_slab(0.2, 0.9, 0.1, 0.0, 1.0), 1e-12);
}

TEST(SlabVolume, MatchesMonteCarloWhenBothWallsCut) {
  const double r = 0.8, z0 = 0.3, zlo = 0.0, zhi = 1.0;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-r, r);
  long inside = 0;
  const long n = 2'000'000;
  for (long k = 0; k < n; ++k) {
    const double x = u(rng), y = u(rng), z = u(rng);
    if (x * x + y * y + z * z < r * r && z0 + z > zlo && z0 + z < zhi) ++inside;
  }
  const double cube = 8 * r * r * r;
  const double estimate = cube * inside / n;
  const double error = cube * std::sqrt(static_cast<double>(inside)) / n;
  EXPECT_NEAR(ball_volume_in_slab(r, z0, zlo, zhi), estimate, 5 * error);
}
