// Least-squares power-law fits in log-log against exact and noisy power laws.
#include "granular/analysis/power_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace granular::analysis;

TEST(PowerLaw, ExactLawGivesItsSlopeOnlyInsideTheBand) {
  std::vector<double> f, p;
  for (int k = 1; k <= 1000; ++k) {
    f.push_back(0.1 * k);
    p.push_back(f.back() < 30 ? 3.0 * std::pow(f.back(), -0.6) : 1e3 * std::pow(f.back(), -2.0));
  }
  const PowerLawFit low = fit_power_law(f, p, 0.5, 4.0);
  EXPECT_NEAR(low.slope, -0.6, 1e-12);
  EXPECT_NEAR(low.log10_amplitude, std::log10(3.0), 1e-12);
  EXPECT_NEAR(low.slope_error, 0.0, 1e-10);
  EXPECT_EQ(low.points, 36);
  EXPECT_NEAR(fit_power_law(f, p, 30.0, 100.0).slope, -2.0, 1e-12);
}

TEST(PowerLaw, ErrorMatchesTheScatter) {
  // Scatter of s in log10 P: the slope error is s / sqrt(sum (u - mean u)^2).
  std::mt19937_64 rng(61);
  std::normal_distribution<double> g(0.0, 0.2);
  std::vector<double> f, p;
  for (int k = 1; k <= 2000; ++k) {
    f.push_back(k * 0.05);
    p.push_back(std::pow(f.back(), -1.3) * std::pow(10.0, g(rng)));
  }
  const PowerLawFit fit = fit_power_law(f, p, 1.0, 100.0);
  double mu = 0, suu = 0;
  std::vector<double> u;
  for (double v : f)
    if (v >= 1.0 && v <= 100.0) u.push_back(std::log10(v));
  for (double v : u) mu += v / u.size();
  for (double v : u) suu += (v - mu) * (v - mu);
  EXPECT_NEAR(fit.slope_error, 0.2 / std::sqrt(suu), 0.1 * 0.2 / std::sqrt(suu));
  EXPECT_LT(std::abs(fit.slope + 1.3), 3 * fit.slope_error);
}

TEST(PowerLaw, ABandThatMissesTheSpectrumGivesNaN) {
  const PowerLawFit fit = fit_power_law({1, 2, 3}, {1, 1, 1}, 10, 20);
  EXPECT_EQ(fit.points, 0);
  EXPECT_TRUE(std::isnan(fit.slope));
}
