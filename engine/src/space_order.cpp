#include "granular/space_order.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace granular {
namespace {

template <class Matrix>
void permute_columns(Matrix& m, const std::vector<int>& order) {
  const Matrix copy = m;
  for (std::size_t k = 0; k < order.size(); ++k) m.col(static_cast<Eigen::Index>(k)) = copy.col(order[k]);
}

}  // namespace

void order_grains_by_space(World& world, double cell_width) {
  State& s = world.state;
  const Vec3& box = world.geometry.box;
  std::array<long, 3> n{};
  for (int d = 0; d < 3; ++d) n[d] = std::max(1L, static_cast<long>(box[d] / cell_width));
  auto key = [&](int i) {
    std::array<long, 3> k{};
    for (int d = 0; d < 3; ++d)
      k[d] = std::clamp(static_cast<long>(std::floor(s.r(d, i) / box[d] * n[d])), 0L, n[d] - 1);
    return (k[2] * n[1] + k[1]) * n[0] + k[0];
  };
  std::vector<long> keys(static_cast<std::size_t>(s.grains));
  for (int i = 0; i < s.grains; ++i) keys[i] = key(i);
  std::vector<int> order(static_cast<std::size_t>(s.grains));
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return keys[a] < keys[b]; });
  // Walls are the columns after the grains: they stay where they are.
  std::vector<int> all(order);
  for (int i = s.grains; i < s.size(); ++i) all.push_back(i);
  permute_columns(s.r, all);
  permute_columns(s.v, all);
  permute_columns(s.image, all);
  if (s.has_spin()) permute_columns(s.w, order);
  Eigen::VectorXd t = s.t, last = s.last_collision;
  std::vector<std::uint32_t> counter = s.counter;
  for (std::size_t k = 0; k < order.size(); ++k) {
    s.t[k] = t[order[k]];
    s.last_collision[k] = last[order[k]];
    s.counter[k] = counter[order[k]];
  }
}

}  // namespace granular
