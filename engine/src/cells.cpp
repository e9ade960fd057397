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

}  // namespace granular
