#pragma once
// What collisions leave behind for the observers: counts, the collision
// virial, the momentum each wall gives the grains, and per-particle free
// times. Filled by the event loop; never read by it.
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "granular/state.hpp"

namespace granular {

// Log-spaced histogram of the times between successive collisions of a grain.
struct FreeTimeHistogram {
  static constexpr double kLowest = 1e-12;  // seconds
  static constexpr int kDecades = 16;       // up to 1e4 s
  static constexpr int kPerDecade = 20;
  std::vector<std::uint64_t> counts = std::vector<std::uint64_t>(kDecades * kPerDecade + 2, 0);  // + under, over
  double sum = 0;
  std::uint64_t samples = 0;

  void add(double dt) {
    sum += dt;
    ++samples;
    const double x = std::log10(dt / kLowest) * kPerDecade;
    if (!(x >= 0)) ++counts.front();
    else if (x >= kDecades * kPerDecade) ++counts.back();
    else ++counts[1 + static_cast<std::size_t>(x)];
  }
  // Edges of the regular bins (the first and last counts are under- and overflow).
  static std::vector<double> edges() {
    std::vector<double> e;
    for (int k = 0; k <= kDecades * kPerDecade; ++k) e.push_back(kLowest * std::pow(10.0, double(k) / kPerDecade));
    return e;
  }
  double mean() const { return samples ? sum / static_cast<double>(samples) : NAN; }
};

struct CollisionLog {
  std::uint64_t grain_grain = 0, grain_wall = 0, grain_plane = 0;
  double virial = 0;  // sum over grain-grain collisions of r_ij . dp_i (unit mass)
  std::array<Vec3, 2> wall_momentum{Vec3::Zero(), Vec3::Zero()};  // given to grains by bottom, top
  double free_times_from = INFINITY;  // free times end at collisions from then on
  FreeTimeHistogram free_times;

  std::uint64_t collisions() const { return grain_grain + grain_wall + grain_plane; }
};

}  // namespace granular
