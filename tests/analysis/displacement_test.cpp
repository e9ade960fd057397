// Mean square displacement of synthetic motions with known laws:
// ballistic <dz^2> = <v^2> tau^2 (slope 2), random walk <dz^2> = s^2 k (slope 1).
#include "granular/analysis/displacement.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace granular::analysis;

namespace {

// Least-squares slope of log msd against log lag.
double log_slope(const std::vector<int>& lag, const std::vector<double>& msd) {
  double su = 0, sv = 0, suu = 0, suv = 0;
  const double n = static_cast<double>(lag.size());
  for (std::size_t k = 0; k < lag.size(); ++k) {
    const double u = std::log(lag[k]), v = std::log(msd[k]);
    su += u;
    sv += v;
    suu += u * u;
    suv += u * v;
  }
  return (n * suv - su * sv) / (n * suu - su * su);
}

}  // namespace

TEST(Msd, BallisticAndDiffusiveSplitByClass) {
  std::mt19937_64 rng(31);
  std::normal_distribution<double> g;
  const int frames = 400, grains = 400, max_lag = 100;
  // Even grains fly straight (class 0), odd grains random-walk (class 1).
  Eigen::MatrixXd z(frames, grains);
  std::vector<double> v(grains);
  for (int i = 0; i < grains; ++i) {
    v[i] = g(rng);
    z(0, i) = g(rng);
  }
  for (int t = 1; t < frames; ++t)
    for (int i = 0; i < grains; ++i) z(t, i) = z(t - 1, i) + (i % 2 ? 0.1 * g(rng) : 0.01 * v[i]);
  const std::vector<int> origins = spread_origins(frames, 50, max_lag);
  ASSERT_EQ(origins.size(), 50u);
  std::vector<std::vector<int>> classes(origins.size(), std::vector<int>(grains));
  for (auto& row : classes)
    for (int i = 0; i < grains; ++i) row[i] = i % 2;
  const MsdResult r = msd_by_class(z, origins, classes, 2, max_lag);

  EXPECT_NEAR(log_slope(r.lag, r.msd[0]), 2.0, 1e-9);  // exact: dz = 0.01 v k
  EXPECT_NEAR(log_slope(r.lag, r.msd[1]), 1.0, 0.05);
  // Amplitudes: <v^2> (0.01)^2 k^2 and 0.01 k.
  double v2 = 0;
  for (int i = 0; i < grains; i += 2) v2 += v[i] * v[i];
  v2 /= grains / 2;
  EXPECT_NEAR(r.msd[0][9], v2 * 1e-4 * 100, 1e-12);
  EXPECT_NEAR(r.msd[1][49] / (0.01 * 50), 1.0, 0.1);
  EXPECT_EQ(r.samples[0][0], 50L * grains / 2);
}

TEST(Msd, OriginsNearTheEndUseOnlyTheLagsThatFit) {
  Eigen::MatrixXd z(5, 1);
  z << 0, 1, 2, 3, 4;
  const MsdResult r = msd_by_class(z, {0, 3}, {{0}, {0}}, 1, 3);
  EXPECT_EQ(r.samples[0][0], 2);  // lag 1 from both origins
  EXPECT_EQ(r.samples[0][1], 1);  // lag 2 only from origin 0
  EXPECT_DOUBLE_EQ(r.msd[0][2], 9.0);
}

TEST(Msd, NegativeClassIsLeftOut) {
  Eigen::MatrixXd z = Eigen::MatrixXd::Zero(4, 2);
  z.col(1) << 0, 5, 10, 15;
  const MsdResult r = msd_by_class(z, {0}, {{0, -1}}, 1, 2);
  EXPECT_DOUBLE_EQ(r.msd[0][1], 0.0);
}
