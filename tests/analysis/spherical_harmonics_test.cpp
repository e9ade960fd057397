// Y_lm against the standard library's sph_legendre and closed forms.
#include "granular/analysis/spherical_harmonics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace granular::analysis;

namespace {
using std::numbers::pi;
}

TEST(SphericalHarmonics, MatchStdSphLegendreWithCondonShortley) {
  SphericalHarmonics y(10);
  std::vector<std::complex<double>> out(y.size());
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d d(g(rng), g(rng), g(rng));
    const double theta = std::acos(d.z() / d.norm()), phi = std::atan2(d.y(), d.x());
    y.evaluate(3.7 * d, out.data());  // the length does not matter
    for (int l = 0; l <= 10; ++l)
      for (int m = 0; m <= l; ++m) {
        // std::sph_legendre(l, m, theta) = Y_lm(theta, 0), phase (-1)^m included.
        const std::complex<double> ref = std::sph_legendre(l, m, theta) * std::polar(1.0, m * phi);
        EXPECT_NEAR(std::abs(out[SphericalHarmonics::index(l, m)] - ref), 0.0, 1e-12);
        const std::complex<double> neg = (m % 2 ? -1.0 : 1.0) * std::conj(ref);
        EXPECT_NEAR(std::abs(out[SphericalHarmonics::index(l, -m)] - neg), 0.0, 1e-12);
      }
  }
}

TEST(SphericalHarmonics, ClosedFormsForLowL) {
  SphericalHarmonics y(2);
  std::vector<std::complex<double>> out(y.size());
  const double theta = 0.7, phi = 1.9;
  y.evaluate({std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)}, out.data());
  EXPECT_NEAR(out[0].real(), 0.5 / std::sqrt(pi), 1e-14);
  // Y_11 = -sqrt(3 / 8 pi) sin(theta) e^{i phi}: the minus sign is Condon-Shortley's.
  const std::complex<double> y11 = -std::sqrt(3.0 / (8 * pi)) * std::sin(theta) * std::polar(1.0, phi);
  EXPECT_NEAR(std::abs(out[SphericalHarmonics::index(1, 1)] - y11), 0.0, 1e-14);
  EXPECT_NEAR(out[SphericalHarmonics::index(1, 0)].real(), std::sqrt(3.0 / (4 * pi)) * std::cos(theta), 1e-14);
  const std::complex<double> y22 = 0.25 * std::sqrt(15.0 / (2 * pi)) * std::pow(std::sin(theta), 2) *
                                   std::polar(1.0, 2 * phi);
  EXPECT_NEAR(std::abs(out[SphericalHarmonics::index(2, 2)] - y22), 0.0, 1e-14);
}

TEST(SphericalHarmonics, AdditionTheorem) {
  // sum_m |Y_lm|^2 = (2l + 1) / (4 pi) in every direction.
  SphericalHarmonics y(10);
  std::vector<std::complex<double>> out(y.size());
  y.evaluate({0.3, -0.2, 0.9}, out.data());
  for (int l = 0; l <= 10; ++l) {
    double s = 0;
    for (int m = -l; m <= l; ++m) s += std::norm(out[SphericalHarmonics::index(l, m)]);
    EXPECT_NEAR(s, (2 * l + 1) / (4 * pi), 1e-12);
  }
}
