#include "granular/analysis/slab_volume.hpp"

#include <algorithm>
#include <numbers>

namespace granular::analysis {
namespace {

// Cap of height h (0 <= h <= 2r) of a ball of radius r.
double cap_volume(double r, double h) {
  h = std::clamp(h, 0.0, 2.0 * r);
  return std::numbers::pi * h * h * (3.0 * r - h) / 3.0;
}

}  // namespace

double ball_volume_in_slab(double r, double z0, double zlo, double zhi) {
  const double ball = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double below = cap_volume(r, r - (z0 - zlo));
  const double above = cap_volume(r, r - (zhi - z0));
  return std::max(0.0, ball - below - above);
}

double shell_volume_in_slab(double r1, double r2, double z0, double zlo, double zhi) {
  return ball_volume_in_slab(r2, z0, zlo, zhi) - ball_volume_in_slab(r1, z0, zlo, zhi);
}

}  // namespace granular::analysis
