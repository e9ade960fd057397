#pragma once
// The box the measurements live in: lengths, which sides wrap, minimum image.
#include <Eigen/Core>

#include <array>
#include <cmath>

namespace granular::analysis {

// Positions are frames of N x 3 (one row per grain).
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct Box {
  Eigen::Vector3d length{1.0, 1.0, 1.0};
  // Couette: x and y wrap, z is bounded by the walls; periodic scenes wrap all three.
  std::array<bool, 3> periodic{true, true, false};

  // The separation b - a with the nearest periodic image along wrapping sides.
  Eigen::Vector3d separation(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    Eigen::Vector3d d = b - a;
    for (int k = 0; k < 3; ++k)
      if (periodic[k]) d[k] -= length[k] * std::round(d[k] / length[k]);
    return d;
  }

  bool fully_periodic() const { return periodic[0] && periodic[1] && periodic[2]; }
  double volume() const { return length.prod(); }
};

}  // namespace granular::analysis
