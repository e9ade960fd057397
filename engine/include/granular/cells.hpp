#pragma once
// Cell list: a grid of cells at least one contact distance wide, each a
// doubly linked list of its particles, so that a particle's partners are in
// the 27 cells around it and moving between cells is O(1).
#include <array>
#include <cstdint>
#include <vector>

#include "granular/geometry.hpp"

namespace granular {

class CellGrid {
 public:
  CellGrid() = default;
  // Grid over [lo, lo + extent) with cells no narrower than `min_width`.
  CellGrid(const Vec3& lo, const Vec3& extent, const std::array<bool, 3>& periodic, double min_width, int particles);

  int count(int d) const { return n_[d]; }
  int cells() const { return n_[0] * n_[1] * n_[2]; }
  int cell_of(int i) const { return cell_[i]; }
  int head(int c) const { return head_[c]; }
  int next(int i) const { return next_[i]; }
  std::array<int, 3> coords(int c) const { return {c % n_[0], (c / n_[0]) % n_[1], c / (n_[0] * n_[1])}; }
  int index(int x, int y, int z) const { return (z * n_[1] + y) * n_[0] + x; }
  // Cell containing a position (clamped to the grid).
  int locate(const Vec3& p) const;
  double lower(int d, int k) const { return lo_[d] + k * width_[d]; }
  double upper(int d, int k) const { return k + 1 == n_[d] ? lo_[d] + extent_[d] : lo_[d] + (k + 1) * width_[d]; }

  void insert(int i, int c);
  void remove(int i);
  void move(int i, int c) { remove(i); insert(i, c); }

  // Calls f(j, shift) for every particle j in the 27 cells around cell c.
  template <class F>
  void for_neighbours(int c, F&& f) const;

  // The raw lists (Engine::bytes counts them). Their order decides nothing:
  // neighbourhood lists break ties by index.
  std::vector<std::int32_t> head_, next_, prev_, cell_;

 private:
  // Cell index k along side d, wrapped if periodic: false if off the grid.
  bool neighbour(int d, int k, int& wrapped, double& shift) const {
    shift = 0;
    if (k < 0 || k >= n_[d]) {
      if (!periodic_[d]) return false;
      shift = k < 0 ? -extent_[d] : extent_[d];
      k = (k + n_[d]) % n_[d];
    }
    wrapped = k;
    return true;
  }

  std::array<int, 3> n_{1, 1, 1};
  std::array<bool, 3> periodic_{true, true, true};
  Vec3 lo_ = Vec3::Zero(), extent_ = Vec3::Ones(), width_ = Vec3::Ones();
};

template <class F>
void CellGrid::for_neighbours(int c, F&& f) const {
  // Where a neighbour cell wraps around a periodic side, its particles are
  // seen through the image one box length away: f(j, shift) gets r_j + shift.
  const auto k = coords(c);
  std::array<int, 3> at{};
  Vec3 shift;
  for (int dz = -1; dz <= 1; ++dz) {
    if (!neighbour(2, k[2] + dz, at[2], shift[2])) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      if (!neighbour(1, k[1] + dy, at[1], shift[1])) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        if (!neighbour(0, k[0] + dx, at[0], shift[0])) continue;
        for (int j = head_[index(at[0], at[1], at[2])]; j >= 0; j = next_[j]) f(j, shift);
      }
    }
  }
}

}  // namespace granular
