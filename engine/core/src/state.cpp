#include "granular/state.hpp"

#include <limits>

namespace granular {

void State::resize(int n_grains, int n_walls, bool spin) {
  grains = n_grains;
  const int n = n_grains + n_walls;
  r.setZero(3, n);
  v.setZero(3, n);
  w.setZero(3, spin ? n_grains : 0);
  t.setZero(n);
  image.setZero(3, n);
  counter.assign(static_cast<std::size_t>(n), 0);
  last_collision.setConstant(n_grains, -std::numeric_limits<double>::infinity());
}

}  // namespace granular
