#pragma once
// The cell a scene lives in: box sides, which sides are periodic, and, for a
// Couette cell, the flat backstops behind the walls and the wall velocities.
#include <array>

#include "granular/state.hpp"

namespace granular {

// A periodic image as one small number: the box shift (sx, sy, sz), each
// in {-1, 0, 1}, coded 0 to 26; 26 - code is the opposite shift.
inline int image_code(int sx, int sy, int sz) { return (sx + 1) + 3 * (sy + 1) + 9 * (sz + 1); }

struct Geometry {
  Vec3 box{1, 1, 1};
  std::array<bool, 3> periodic{true, true, true};
  // Couette only: grain centres stay in [z_min, z_max]; the planes there move
  // with the wall velocities (bottom, top).
  bool planes = false;
  double z_min = 0, z_max = 0;
  std::array<Vec3, 2> wall_velocity{Vec3::Zero(), Vec3::Zero()};

  // Shortest periodic image of a separation.
  Vec3 minimum_image(Vec3 d) const {
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      if (d[k] > 0.5 * box[k]) d[k] -= box[k];
      else if (d[k] < -0.5 * box[k]) d[k] += box[k];
    }
    return d;
  }
  // Brings a position back into the box along the periodic sides.
  template <class Position, class Image>
  void wrap(Position&& r, Image&& image) const {
    wrap_periodic(r, image, box, periodic);
  }
};

}  // namespace granular
