#include "granular/analysis/distribution.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace granular::analysis {

Moments moments(const std::vector<double>& x) {
  Moments m;
  m.count = static_cast<long>(x.size());
  if (x.empty()) return m;
  const double n = static_cast<double>(x.size());
  for (double v : x) m.mean += v;
  m.mean /= n;
  double m2 = 0, m3 = 0, m4 = 0;  // central moments, two-pass for accuracy
  for (double v : x) {
    const double d = v - m.mean, d2 = d * d;
    m2 += d2;
    m3 += d2 * d;
    m4 += d2 * d2;
  }
  m2 /= n;
  m3 /= n;
  m4 /= n;
  m.std = std::sqrt(m2);
  if (m2 > 0) {
    m.skewness = m3 / std::pow(m2, 1.5);
    m.kurtosis = m4 / (m2 * m2) - 3.0;
  }
  return m;
}

Histogram histogram(const std::vector<double>& x, int bins, double lo, double hi) {
  if (bins < 1) throw std::invalid_argument("histogram: bins < 1");
  if (x.empty()) throw std::invalid_argument("histogram: no samples");
  if (lo == hi) {
    const auto [a, b] = std::minmax_element(x.begin(), x.end());
    lo = *a;
    hi = *b;
    if (lo == hi) {  // a constant signal: one bin around it
      lo -= 0.5;
      hi += 0.5;
    }
  }
  if (!(hi > lo)) throw std::invalid_argument("histogram: hi <= lo");
  Histogram h;
  const double width = (hi - lo) / bins;
  for (int b = 0; b <= bins; ++b) h.edges.push_back(lo + b * width);
  for (int b = 0; b < bins; ++b) h.centre.push_back(lo + (b + 0.5) * width);
  std::vector<long> counts(static_cast<std::size_t>(bins), 0);
  long kept = 0;
  for (double v : x) {
    if (v < lo || v > hi) continue;
    const int b = std::min(bins - 1, static_cast<int>((v - lo) / width));  // hi goes in the last bin
    ++counts[static_cast<std::size_t>(b)];
    ++kept;
  }
  for (long c : counts) h.density.push_back(kept ? static_cast<double>(c) / (static_cast<double>(kept) * width) : 0.0);
  return h;
}

}  // namespace granular::analysis
