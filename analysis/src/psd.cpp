#include "granular/analysis/psd.hpp"

#include "granular/analysis/real_fft.hpp"

#include <algorithm>
#include <complex>
#include <numeric>
#include <stdexcept>

namespace granular::analysis {

Spectrum welch(const std::vector<double>& x, double fs, int segments) {
  if (segments < 1) throw std::invalid_argument("psd: segments < 1");
  if (!(fs > 0)) throw std::invalid_argument("psd: sampling rate must be positive");
  const int n = static_cast<int>(x.size());
  const int length = segments == 1 ? n : 2 * n / (segments + 1);
  if (length < 4) throw std::invalid_argument("psd: too few samples for the segments asked");
  const int hop = std::max(1, length / 2);

  RealFft fft(length);
  const std::vector<double> w = hamming(length);
  const double w2 = std::inner_product(w.begin(), w.end(), w.begin(), 0.0);

  Spectrum s;
  s.segment_length = length;
  s.df = fs / length;
  const int bins = fft.bins();
  s.power.assign(static_cast<std::size_t>(bins), 0.0);
  for (int k = 0; k < bins; ++k) s.frequency.push_back(k * s.df);

  std::vector<double> seg(static_cast<std::size_t>(length));
  for (int start = 0; start + length <= n; start += hop) {
    const double mean = std::accumulate(x.begin() + start, x.begin() + start + length, 0.0) / length;
    for (int j = 0; j < length; ++j)
      seg[static_cast<std::size_t>(j)] = (x[static_cast<std::size_t>(start + j)] - mean) * w[static_cast<std::size_t>(j)];
    const auto* X = fft.forward(seg.data());
    for (int k = 0; k < bins; ++k) {
      const bool edge = k == 0 || (length % 2 == 0 && k == length / 2);
      s.power[static_cast<std::size_t>(k)] += (edge ? 1.0 : 2.0) * std::norm(X[k]) / (fs * w2);
    }
    ++s.segments;
    if (segments == 1) break;
  }
  for (double& p : s.power) p /= s.segments;
  return s;
}

}  // namespace granular::analysis
