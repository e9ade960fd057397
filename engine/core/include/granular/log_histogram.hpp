#pragma once
// A log-spaced histogram: free times, impulses and the gaps between repeat
// collisions are spread over many decades (observers.hpp, free_times.hpp).
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

namespace granular {

// Log-spaced histogram of positive values from 1e-12 to 1e4: free times in
// seconds, impulses per unit mass in m/s.
struct LogHistogram {
  static constexpr double kLowest = 1e-12;
  static constexpr int kDecades = 16;  // up to 1e4
  static constexpr int kPerDecade = 20;
  std::vector<std::uint64_t> counts = std::vector<std::uint64_t>(kDecades * kPerDecade + 2, 0);  // + under, over
  double sum = 0;
  std::uint64_t samples = 0;

  void add(double dt) {
    sum += dt;
    ++samples;
    ++counts[bin(dt)];
  }
  // Edges of the regular bins (the first and last counts are under- and overflow).
  static std::vector<double> edges() {
    std::vector<double> e;
    for (int k = 0; k <= kDecades * kPerDecade; ++k) e.push_back(kLowest * std::pow(10.0, double(k) / kPerDecade));
    return e;
  }
  // The count dt goes to: 1 + k where edges()[k] <= dt < edges()[k + 1], 0 below the
  // first edge (and NaN), the last past the last edge. Found from dt's binary exponent
  // and at most seven edges, not a logarithm: two free times a collision.
  static std::size_t bin(double dt) {
    static const Lookup lookup;
    const double* e = lookup.edge.data();
    if (!(dt >= e[0])) return 0;
    if (dt >= e[lookup.count - 1]) return lookup.count;
    const auto bits = std::bit_cast<std::uint64_t>(dt);
    // A binade spans 20 log10(2) = 6.02 bins: seven comparisons without a branch (the
    // bin of a random time is a coin toss), the edges padded with infinities.
    const std::size_t first = lookup.first[(bits >> 52) & 0x7ff];
    std::size_t k = first;
    for (int j = 1; j <= 7; ++j) k += dt >= e[first + j];
    return 1 + k;
  }

  double mean() const { return samples ? sum / static_cast<double>(samples) : NAN; }

 private:
  struct Lookup {
    std::vector<double> edge = LogHistogram::edges();
    std::size_t count = edge.size();  // of the edges, before the padding
    // By binary exponent: the last edge at or below the binade's lowest value.
    std::array<std::uint16_t, 2048> first{};
    Lookup() {
      for (std::size_t x = 0; x < first.size(); ++x) {
        const double lowest = std::ldexp(1.0, static_cast<int>(x) - 1023);
        std::size_t k = 0;
        while (k + 2 < count && edge[k + 1] <= lowest) ++k;
        first[x] = static_cast<std::uint16_t>(k);
      }
      edge.resize(count + 8, INFINITY);
    }
  };
};

}  // namespace granular
