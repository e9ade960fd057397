#include "granular/cells.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace granular {

CellGrid::CellGrid(const Vec3& lo, const Vec3& extent, const std::array<bool, 3>& periodic, double min_width,
                   int particles)
    : periodic_(periodic), lo_(lo), extent_(extent) {
  for (int d = 0; d < 3; ++d) {
    n_[d] = std::max(1, static_cast<int>(std::floor(extent[d] / min_width)));
    // A periodic side needs three cells, or the 27 neighbours would repeat.
    if (periodic[d] && n_[d] < 3) throw std::invalid_argument("periodic side shorter than three contact distances");
    width_[d] = extent[d] / n_[d];
  }
  head_.assign(static_cast<std::size_t>(cells()), -1);
  next_.assign(static_cast<std::size_t>(particles), -1);
  prev_.assign(static_cast<std::size_t>(particles), -1);
  cell_.assign(static_cast<std::size_t>(particles), -1);
}

int CellGrid::locate(const Vec3& p) const {
  std::array<int, 3> k{};
  for (int d = 0; d < 3; ++d)
    k[d] = std::clamp(static_cast<int>(std::floor((p[d] - lo_[d]) / width_[d])), 0, n_[d] - 1);
  return index(k[0], k[1], k[2]);
}

void CellGrid::insert(int i, int c) {
  prev_[i] = -1;
  next_[i] = head_[c];
  if (head_[c] >= 0) prev_[head_[c]] = i;
  head_[c] = i;
  cell_[i] = c;
}

void CellGrid::remove(int i) {
  const int c = cell_[i];
  if (prev_[i] >= 0) next_[prev_[i]] = next_[i];
  else head_[c] = next_[i];
  if (next_[i] >= 0) prev_[next_[i]] = prev_[i];
  next_[i] = prev_[i] = cell_[i] = -1;
}

int CellGrid::around(int c, std::array<Around, 27>& out) const {
  // Where a neighbour cell wraps around a periodic side, its particles are
  // seen through the image one box length away: r_j + shift.
  const auto k = coords(c);
  std::array<int, 3> at{}, side{};
  Vec3 shift;
  int m = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    if (!neighbour(2, k[2] + dz, at[2], shift[2], side[2])) continue;
    for (int dy = -1; dy <= 1; ++dy) {
      if (!neighbour(1, k[1] + dy, at[1], shift[1], side[1])) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        if (!neighbour(0, k[0] + dx, at[0], shift[0], side[0])) continue;
        out[m++] = Around{index(at[0], at[1], at[2]), image_code(side[0], side[1], side[2]), shift};
      }
    }
  }
  return m;
}

}  // namespace granular
