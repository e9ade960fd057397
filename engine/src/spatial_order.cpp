#include "granular/spatial_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace granular {

namespace {

// The bits of x (10 of them) spread to every third bit.
std::uint32_t spread(std::uint32_t x) {
  x &= 0x3ff;
  x = (x | (x << 16)) & 0x030000ff;
  x = (x | (x << 8)) & 0x0300f00f;
  x = (x | (x << 4)) & 0x030c30c3;
  x = (x | (x << 2)) & 0x09249249;
  return x;
}

template <class Matrix>
void permute_columns(Matrix& m, const std::vector<int>& order) {
  if (m.cols() == 0) return;
  const Matrix old = m;
  for (int k = 0; k < static_cast<int>(order.size()); ++k) m.col(k) = old.col(order[k]);
}

}  // namespace

void order_by_space(World& world, double cell) {
  State& s = world.state;
  const Geometry& g = world.geometry;
  const int n = s.grains;
  std::vector<std::uint32_t> key(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    std::uint32_t code = 0;
    for (int d = 0; d < 3; ++d) {
      const double lo = d == 2 && g.planes ? g.z_min : 0.0;
      const int c = std::clamp(static_cast<int>(std::floor((s.r(d, i) - lo) / cell)), 0, 1023);
      code |= spread(static_cast<std::uint32_t>(c)) << d;
    }
    key[static_cast<std::size_t>(i)] = code;
  }
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });

  // Only the grain columns move; walls stay where they are, after the grains.
  auto grains = [n](auto& m) { return m.leftCols(n); };
  Eigen::Matrix3Xd r = grains(s.r), v = grains(s.v);
  permute_columns(r, order);
  permute_columns(v, order);
  grains(s.r) = r;
  grains(s.v) = v;
  permute_columns(s.w, order);
  Image3 image = grains(s.image);
  permute_columns(image, order);
  grains(s.image) = image;
  Eigen::VectorXd t = s.t.head(n), last = s.last_collision;
  std::vector<std::uint32_t> counter(s.counter.begin(), s.counter.begin() + n);
  for (int k = 0; k < n; ++k) {
    s.t[k] = t[order[k]];
    s.last_collision[k] = last[order[k]];
    s.counter[static_cast<std::size_t>(k)] = counter[static_cast<std::size_t>(order[k])];
  }
}

}  // namespace granular
