#pragma once
// Observers of the state at each sample rather than of collisions: they have
// no hooks, so the loop pays nothing for them (observers.hpp).
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "granular/observers.hpp"

namespace granular {

// The mean velocity profile: u_x of the grains in `bins` slabs of z over the height, summed over
// every sample of the run; at the end /statistics/velocity_profile/{z,u_x} (NaN where no grain was).
class VelocityProfile : public Observer {
 public:
  static constexpr const char* name = "velocity_profile";
  VelocityProfile() = default;
  VelocityProfile(int bins, double height)
      : sum(static_cast<std::size_t>(bins), 0.0), count(static_cast<std::size_t>(bins), 0.0), height_(height) {}
  std::vector<double> sum, count;  // u_x summed and grains counted, by slab

  template <class Self, class F>
  static void fields(Self& self, F&& f) {
    f("sum", self.sum);
    f("count", self.count);
  }
  std::array<double, 0> sample(const Sample& x) {
    const int bins = static_cast<int>(sum.size());
    const double width = height_ / bins;
    for (int i = 0; i < x.state.grains; ++i) {
      const int b = std::clamp(static_cast<int>(x.state.position_at(i, x.time).z() / width), 0, bins - 1);
      sum[b] += x.state.v(0, i);
      count[b] += 1;
    }
    return {};
  }
  template <class W>
  void statistics(const End&, W& w) const {
    std::vector<double> z, u;
    const int bins = static_cast<int>(sum.size());
    const double width = height_ / bins;
    for (int b = 0; b < bins; ++b) {
      z.push_back((b + 0.5) * width);
      u.push_back(count[b] > 0 ? sum[b] / count[b] : NAN);
    }
    w.dataset("velocity_profile/z", z);
    w.dataset("velocity_profile/u_x", u);
  }

 private:
  double height_ = 1;
};

// The granular temperature under Lees-Edwards: the sample's temperature in (sigma gamma)^2.
struct GranularTemperature : Observer {
  static constexpr const char* name = "granular_temperature";
  static constexpr std::array series{Series{"granular_temperature", "(sigma gamma)^2"}};
  std::array<double, 1> sample(const Sample& x) {
    const double scale = x.state.diameter * x.shear_rate;
    return {x.temperature / (scale * scale)};
  }
};

}  // namespace granular
