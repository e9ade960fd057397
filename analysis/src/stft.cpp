#include "granular/analysis/stft.hpp"

#include "granular/analysis/real_fft.hpp"

#include <numeric>
#include <stdexcept>

namespace granular::analysis {

Stft stft(const std::vector<double>& x, double fs, int segment, int hop, double t0) {
  const int n = static_cast<int>(x.size());
  if (segment < 4 || segment > n) throw std::invalid_argument("stft: segment must be 4..N samples");
  if (hop < 1) throw std::invalid_argument("stft: hop < 1");
  if (!(fs > 0)) throw std::invalid_argument("stft: sampling rate must be positive");
  RealFft fft(segment);
  const std::vector<double> w = hamming(segment);
  const double scale = 2.0 / std::accumulate(w.begin(), w.end(), 0.0);
  const int frames = (n - segment) / hop + 1;

  Stft out;
  for (int k = 0; k < fft.bins(); ++k) out.frequency.push_back(k * fs / segment);
  out.magnitude.resize(frames, fft.bins());
  std::vector<double> seg(static_cast<std::size_t>(segment));
  for (int f = 0; f < frames; ++f) {
    const int start = f * hop;
    const double mean = std::accumulate(x.begin() + start, x.begin() + start + segment, 0.0) / segment;
    for (int j = 0; j < segment; ++j)
      seg[static_cast<std::size_t>(j)] = (x[static_cast<std::size_t>(start + j)] - mean) * w[static_cast<std::size_t>(j)];
    const auto* X = fft.forward(seg.data());
    for (int k = 0; k < fft.bins(); ++k) out.magnitude(f, k) = scale * std::abs(X[k]);
    out.time.push_back(t0 + (start + 0.5 * (segment - 1)) / fs);
  }
  return out;
}

}  // namespace granular::analysis
