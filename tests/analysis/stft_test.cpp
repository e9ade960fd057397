// The short-time Fourier transform of a steady sinusoid and of a chirp.
#include "granular/analysis/stft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace granular::analysis;

namespace {
using std::numbers::pi;
}

TEST(Stft, SteadySinusoidHasItsAmplitude) {
  const double fs = 200.0, a = 2.0;
  const int segment = 256;
  const double f0 = 13 * fs / segment;  // on a bin: no scalloping
  std::vector<double> x(4000);
  for (std::size_t j = 0; j < x.size(); ++j) x[j] = 5.0 + a * std::cos(2 * pi * f0 * j / fs);
  const Stft s = stft(x, fs, segment, 64, 10.0);
  ASSERT_EQ(s.time.size(), static_cast<std::size_t>((4000 - segment) / 64 + 1));
  EXPECT_NEAR(s.time.front(), 10.0 + 127.5 / fs, 1e-12);
  for (long f = 0; f < s.magnitude.rows(); ++f) {
    Eigen::Index k;
    s.magnitude.row(f).maxCoeff(&k);
    EXPECT_EQ(k, 13);
    EXPECT_NEAR(s.magnitude(f, 13), a, 0.01 * a);
    // The mean is removed before windowing; what is left at f = 0 is the
    // window's leakage from the line (Hamming sidelobes, below -40 dB).
    EXPECT_LT(s.magnitude(f, 0), 1e-3 * a);
  }
}

TEST(Stft, ChirpPeakFollowsTheInstantaneousFrequency) {
  // f(t) = 5 + t Hz over 20 s.
  const double fs = 200.0, f0 = 5.0, rate = 1.0;
  std::vector<double> x(4000);
  for (std::size_t j = 0; j < x.size(); ++j) {
    const double t = j / fs;
    x[j] = std::sin(2 * pi * (f0 * t + 0.5 * rate * t * t));
  }
  const int segment = 256;
  const Stft s = stft(x, fs, segment, 32);
  const double df = fs / segment;
  double first = 0, last = 0;
  for (long f = 0; f < s.magnitude.rows(); ++f) {
    Eigen::Index k;
    s.magnitude.row(f).maxCoeff(&k);
    EXPECT_NEAR(s.frequency[k], f0 + rate * s.time[f], 1.01 * df) << "at t = " << s.time[f];
    if (f == 0) first = s.frequency[k];
    last = s.frequency[k];
  }
  EXPECT_GT(last - first, 15.0);
}
