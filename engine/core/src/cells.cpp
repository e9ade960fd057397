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
  member_[static_cast<std::size_t>(c) * capacity_ + size_[c]++] = i;
  cell_[i] = c;
}

void CellGrid::remove(int i) {
  // The cell's last member takes i's slot, found by a scan of the few
  // members (a slot kept per particle would be 4 bytes a grain more).
  const int c = cell_[i];
  std::int32_t* first = member_.data() + static_cast<std::size_t>(c) * capacity_;
  std::int32_t* at = first;
  while (*at != i) ++at;
  *at = first[--size_[c]];
  cell_[i] = -1;
}

void CellGrid::grow() {
  const int wider = capacity_ + 4;
  std::vector<std::int32_t> member(size_.size() * static_cast<std::size_t>(wider), -1);
  for (std::size_t c = 0; c < size_.size(); ++c)
    std::copy_n(member_.begin() + c * capacity_, size_[c], member.begin() + c * wider);
  member_ = std::move(member);
  capacity_ = wider;
}

namespace {

// The bits of x spread to every third place: one coordinate of a Morton code.
std::uint64_t spread(std::uint64_t x) {
  x &= 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}

}  // namespace

std::vector<std::int32_t> CellGrid::curve() const {
  std::vector<std::pair<std::uint64_t, std::int32_t>> code(static_cast<std::size_t>(cells()));
  for (int c = 0; c < cells(); ++c) {
    const auto k = coords(c);
    code[c] = {spread(k[0]) | spread(k[1]) << 1 | spread(k[2]) << 2, c};
  }
  std::sort(code.begin(), code.end());
  std::vector<std::int32_t> order;
  order.reserve(code.size());
  for (const auto& [key, c] : code) order.push_back(c);
  return order;
}

void CellGrid::renumber(const std::vector<std::int32_t>& order, const std::vector<std::int32_t>& to) {
  for (std::size_t c = 0; c < size_.size(); ++c)
    for (int s = 0; s < size_[c]; ++s) {
      std::int32_t& m = member_[c * capacity_ + s];
      m = to[m];
    }
  std::vector<std::int32_t> cell(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) cell[k] = cell_[order[k]];
  cell_ = std::move(cell);
}

void CellGrid::set_slide(double lo, double hi) {
  if (!periodic_[2] || !(hi >= lo)) throw std::invalid_argument("a sliding z side must be periodic, with lo <= hi");
  const int columns = 4 + static_cast<int>(std::ceil((hi - lo) / width_[0]));
  if (n_[0] < columns || 18 + 3 * columns > kMostAround)
    throw std::invalid_argument(
        "too few cells along x, or too wide a slide, for the cells seen across a sliding z side");
  sliding_ = true;
  slide_lo_ = lo;
  slide_hi_ = hi;
}

int CellGrid::around(int c, std::array<Around, kMostAround>& out) const {
  // Where a neighbour cell wraps around a periodic side, its particles are
  // seen through the image one box length away: r_j + shift.
  const auto k = coords(c);
  std::array<int, 3> at{}, side{};
  Vec3 shift;
  int m = 0;
  for (int dz = -1; dz <= 1; ++dz) {
    if (!neighbour(2, k[2] + dz, at[2], shift[2], side[2])) continue;
    if (sliding_ && side[2] != 0) {
      m = across_slide(k, at[2], side[2], shift[2], out, m);
      continue;
    }
    for (int dy = -1; dy <= 1; ++dy) {
      if (!neighbour(1, k[1] + dy, at[1], shift[1], side[1])) continue;
      for (int dx = -1; dx <= 1; ++dx) {
        if (!neighbour(0, k[0] + dx, at[0], shift[0], side[0])) continue;
        out[m++] = Around{index(at[0], at[1], at[2]), image_code(side[0], side[1], side[2]), shift, 0.0};
      }
    }
  }
  return m;
}

int CellGrid::across_slide(const std::array<int, 3>& k, int layer, int sz, double shift_z,
                           std::array<Around, kMostAround>& out, int m) const {
  // The image on side sz sits at x_j + sx Lx + sz offset: a partner of a particle
  // in column k[0] has x_j within a cell of that column, minus sz offset.
  const double w = width_[0];
  const double least = std::min(-sz * slide_lo_, -sz * slide_hi_), most = std::max(-sz * slide_lo_, -sz * slide_hi_);
  const int first = static_cast<int>(std::floor(k[0] - 1 + least / w));
  const int last = static_cast<int>(std::floor(k[0] + 2 + most / w));
  const double middle = 0.5 * sz * (slide_lo_ + slide_hi_), slack = 0.5 * (slide_hi_ - slide_lo_);
  std::array<int, 3> at{0, 0, layer}, side{0, 0, sz};
  Vec3 shift(0, 0, shift_z);
  for (int dy = -1; dy <= 1; ++dy) {
    if (!neighbour(1, k[1] + dy, at[1], shift[1], side[1])) continue;
    for (int x = first; x <= last; ++x) {
      side[0] = x < 0 ? -1 : x >= n_[0] ? 1 : 0;
      at[0] = x - side[0] * n_[0];
      shift[0] = side[0] * extent_[0] + middle;
      out[m++] = Around{index(at[0], at[1], at[2]), image_code(side[0], side[1], side[2]), shift, slack};
    }
  }
  return m;
}

CellGrid make_cells(const Geometry& g, double diameter, double width, int particles) {
  Vec3 lo = Vec3::Zero(), extent = g.box;
  if (!g.periodic[2]) {
    lo.z() = -0.5 * diameter;
    extent.z() = g.box.z() + diameter;
  }
  return CellGrid(lo, extent, g.periodic, width, particles);
}

}  // namespace granular
