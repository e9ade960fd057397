#pragma once
// What collisions leave behind for the observers: counts, the collision
// virial, the energy dissipated, the momentum each wall gives the grains, and,
// where a scene asks for free times, per-grain free times, impulses and the
// repeat collisions (a pair that met among a grain's last few collisions). Filled by the event loop; never read by it.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <vector>

#include "granular/state.hpp"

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

struct CollisionLog {
  std::uint64_t grain_grain = 0, grain_wall = 0, grain_plane = 0;
  double virial = 0;  // sum over grain-grain collisions of r_ij . dp_i (unit mass)
  Eigen::Matrix3d virial_tensor = Eigen::Matrix3d::Zero();  // Lees-Edwards: sum of r_ij dp_i^T
  double dissipated = 0;  // kinetic energy (with spin) the collisions took from the grains (unit mass)
  std::array<Vec3, 2> wall_momentum{Vec3::Zero(), Vec3::Zero()};  // given to grains by bottom, top
  double free_times_from = INFINITY;  // free times end at collisions from then on
  LogHistogram free_times;
  // From free_times_from on: every collision's impulse |dp|; of the repeat collisions (the pair met
  // among the last State::kRemembered collisions of a grain) the impulses, the free times they end
  // and the time since the pair last met; the grain-grain virial, all and of repeats.
  LogHistogram impulses, repeat_impulses, repeat_free_times, repeat_gaps;
  std::uint64_t repeats = 0;
  double counted_virial = 0, repeat_virial = 0;

  std::uint64_t collisions() const { return grain_grain + grain_wall + grain_plane; }
};

}  // namespace granular
