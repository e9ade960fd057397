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
  // Eight slots: a cell holds two or three grains in a dense shear flow, and
  // at most nine hard spheres fit in a cube of 1.3 diameters; grow() covers the rest.
  capacity_ = 8;
  member_.assign(static_cast<std::size_t>(cells()) * capacity_, -1);
  size_.assign(static_cast<std::size_t>(cells()), 0);
  slot_.assign(static_cast<std::size_t>(particles), -1);
  cell_.assign(static_cast<std::size_t>(particles), -1);
}

int CellGrid::locate(const Vec3& p) const {
  std::array<int, 3> k{};
  for (int d = 0; d < 3; ++d)
    k[d] = std::clamp(static_cast<int>(std::floor((p[d] - lo_[d]) / width_[d])), 0, n_[d] - 1);
  return index(k[0], k[1], k[2]);
}

void CellGrid::insert(int i, int c) {
  if (size_[c] == capacity_) grow();
  slot_[i] = size_[c]++;
  member_[static_cast<std::size_t>(c) * capacity_ + slot_[i]] = i;
  cell_[i] = c;
}

void CellGrid::remove(int i) {
  // The cell's last member takes i's slot.
  const int c = cell_[i];
  std::int32_t* first = member_.data() + static_cast<std::size_t>(c) * capacity_;
  const int last = first[--size_[c]];
  first[slot_[i]] = last;
  slot_[last] = slot_[i];
  slot_[i] = cell_[i] = -1;
}

void CellGrid::grow() {
  const int wider = capacity_ + 4;
  std::vector<std::int32_t> member(size_.size() * static_cast<std::size_t>(wider), -1);
  for (std::size_t c = 0; c < size_.size(); ++c)
    std::copy_n(member_.begin() + c * capacity_, size_[c], member.begin() + c * wider);
  member_ = std::move(member);
  capacity_ = wider;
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
