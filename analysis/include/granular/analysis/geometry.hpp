#pragma once
// The box the measurements live in: lengths, which sides wrap, and the one
// minimum image of the analysis (MinimumImage; everything else calls it).
#include <Eigen/Core>

#include <array>
#include <cmath>

namespace granular::analysis {

// Positions are frames of N x 3 (one row per grain), as the files hold them. Row-major,
// so the bytes are those of the engine's 3 x N column-major Matrix3Xd: x y z of grain 0,
// then of grain 1, ...; neither side transposes.
using Positions = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;

// The nearest periodic image of a separation: along a periodic side of length L,
// d - L nearbyint(d (1 / L)); along a bounded side length = inverse = 0, which
// leaves d unchanged without a branch (loops over it vectorise). A separation
// of exactly half a side keeps either image (nearbyint rounds ties to even).
// The sides do not slide: a Lees-Edwards box is not one of these (box_of).
struct MinimumImage {
  std::array<double, 3> length{}, inverse{};

  double operator()(int k, double d) const { return d - length[k] * std::nearbyint(d * inverse[k]); }
  Eigen::Vector3d operator()(Eigen::Vector3d d) const {
    for (int k = 0; k < 3; ++k) d[k] = (*this)(k, d[k]);
    return d;
  }
};

struct Box {
  Eigen::Vector3d length{1.0, 1.0, 1.0};
  // Couette: x and y wrap, z is bounded by the walls; periodic scenes wrap all three.
  std::array<bool, 3> periodic{true, true, false};

  MinimumImage minimum_image() const {
    MinimumImage m;
    for (int k = 0; k < 3; ++k)
      if (periodic[k]) {
        m.length[k] = length[k];
        m.inverse[k] = 1.0 / length[k];
      }
    return m;
  }

  // The separation b - a with the nearest periodic image along wrapping sides.
  Eigen::Vector3d separation(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    return minimum_image()(b - a);
  }

  bool fully_periodic() const { return periodic[0] && periodic[1] && periodic[2]; }
  double volume() const { return length.prod(); }
};

}  // namespace granular::analysis
