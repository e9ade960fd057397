// Power spectra of signals whose spectrum is known.
#include "granular/analysis/psd.hpp"

#include "granular/analysis/power_law.hpp"
#include "granular/analysis/real_fft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace granular::analysis;

namespace {

using std::numbers::pi;

std::vector<double> white(long n, double sd, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sd);
  std::vector<double> x(static_cast<std::size_t>(n));
  for (double& v : x) v = g(rng);
  return x;
}

double integral(const Spectrum& s) {
  double total = 0;
  for (double p : s.power) total += p * s.df;
  return total;
}

double variance(const std::vector<double>& x) {
  double m = 0, v = 0;
  for (double a : x) m += a;
  m /= x.size();
  for (double a : x) v += (a - m) * (a - m);
  return v / x.size();
}

}  // namespace

TEST(Psd, ParsevalIsExactForTheWindowWeightedVarianceEvenAndOdd) {
  for (long n : {4096L, 4095L}) {
    std::vector<double> x = white(n, 1.3, 51);
    for (double& v : x) v += 7.0;  // the mean is removed
    const Spectrum s = periodogram(x, 50.0);
    const std::vector<double> w = hamming(static_cast<int>(n));
    double m = 0;
    for (double v : x) m += v;
    m /= n;
    double num = 0, den = 0;
    for (long j = 0; j < n; ++j) {
      num += std::pow((x[j] - m) * w[j], 2);
      den += w[j] * w[j];
    }
    EXPECT_NEAR(integral(s), num / den, 1e-10 * num / den);
    EXPECT_NEAR(integral(s) / variance(x), 1.0, 0.05);
    EXPECT_EQ(s.frequency.size(), static_cast<std::size_t>(n / 2 + 1));
    EXPECT_NEAR(s.frequency[1], 50.0 / n, 1e-12);
  }
}

TEST(Psd, WelchIntegratesToTheVariance) {
  const std::vector<double> x = white(1 << 15, 0.7, 52);
  const Spectrum s = welch(x, 100.0, 8);
  EXPECT_EQ(s.segments, 8);
  EXPECT_EQ(s.segment_length, 2 * (1 << 15) / 9);
  EXPECT_NEAR(integral(s) / variance(x), 1.0, 0.03);
}

TEST(Psd, SinusoidLineAtItsFrequency) {
  const double fs = 200.0, f0 = 12.5, a = 1.5;
  std::vector<double> x = white(8192, 0.1, 53);
  for (std::size_t j = 0; j < x.size(); ++j) x[j] += a * std::sin(2 * pi * f0 * j / fs + 0.3);
  const Spectrum s = periodogram(x, fs);
  const auto peak = std::max_element(s.power.begin(), s.power.end()) - s.power.begin();
  EXPECT_NEAR(s.frequency[peak], f0, s.df);
  // The line holds the sinusoid's variance a^2 / 2.
  double line = 0;
  for (long k = peak - 6; k <= peak + 6; ++k) line += s.power[k] * s.df;
  EXPECT_NEAR(line / (a * a / 2), 1.0, 0.02);
}

TEST(Psd, WhiteNoiseIsFlatAtTwoSigmaSquaredOverFs) {
  const double fs = 200.0, sd = 2.0;
  const Spectrum s = welch(white(1 << 16, sd, 54), fs, 16);
  const PowerLawFit fit = fit_power_law(s.frequency, s.power, 1.0, 90.0);
  EXPECT_NEAR(fit.slope, 0.0, 0.03);
  EXPECT_LT(std::abs(fit.slope), 4 * fit.slope_error + 0.01);
  double mean = 0;
  int n = 0;
  for (std::size_t k = 0; k < s.power.size(); ++k)
    if (s.frequency[k] > 1.0 && s.frequency[k] < 90.0) {
      mean += s.power[k];
      ++n;
    }
  EXPECT_NEAR(mean / n / (2 * sd * sd / fs), 1.0, 0.02);
}

TEST(Psd, RandomWalkFallsAsInverseSquare) {
  std::vector<double> x = white(1 << 16, 1.0, 55);
  for (std::size_t j = 1; j < x.size(); ++j) x[j] += x[j - 1];
  for (const Spectrum& s : {periodogram(x, 1.0), welch(x, 1.0, 8)}) {
    const PowerLawFit fit = fit_power_law(s.frequency, s.power, 2e-3, 3e-2);
    EXPECT_GT(fit.points, 20);
    EXPECT_LT(fit.slope_error, 0.1);
    // The fit says so: -2 lies within its own uncertainty (or 0.05 of it).
    EXPECT_LT(std::abs(fit.slope + 2.0), std::max(3 * fit.slope_error, 0.05)) << fit.slope << " +- " << fit.slope_error;
  }
}

TEST(Psd, Ar1FollowsItsLorentzian) {
  // x_t = a x_{t-1} + e_t: S(f) = 2 s^2 / (fs (1 - 2 a cos(2 pi f / fs) + a^2)), one-sided.
  const double a = 0.9, sd = 1.0, fs = 1.0;
  std::vector<double> x = white(1 << 17, sd, 56);
  for (std::size_t j = 1; j < x.size(); ++j) x[j] += a * x[j - 1];
  const Spectrum s = welch(x, fs, 64);
  auto theory = [&](double f) { return 2 * sd * sd / (fs * (1 - 2 * a * std::cos(2 * pi * f / fs) + a * a)); };
  // Band averages over log-spaced bands from below the corner (0.017) to Nyquist.
  double all = 0;
  int bins = 0;
  for (double lo = 2e-3; lo < 0.5; lo *= 2) {
    double ratio = 0;
    int n = 0;
    for (std::size_t k = 1; k < s.power.size(); ++k)
      if (s.frequency[k] >= lo && s.frequency[k] < 2 * lo) {
        ratio += s.power[k] / theory(s.frequency[k]);
        ++n;
      }
    ASSERT_GT(n, 0);
    // Each bin is an average of 64 periodograms (relative noise 1/8); windowed
    // neighbours are correlated, so allow 4 sigma of n/2 independent bins.
    EXPECT_NEAR(ratio / n, 1.0, 4.0 / std::sqrt(n * s.segments / 2.0)) << "band from " << lo;
    all += ratio;
    bins += n;
  }
  EXPECT_NEAR(all / bins, 1.0, 0.01);
}
