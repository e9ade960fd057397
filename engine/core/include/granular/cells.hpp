#pragma once
// Cell list: a grid of cells at least one contact distance wide, so that a
// particle's partners are in the 27 cells around it. Each cell keeps its
// particles' indices side by side in a fixed number of slots (more when a
// cell fills), so a scan loads a cell's members at once, not one dependent
// load per member as a linked list would; a move scans the few members of
// the cell left for the slot to free.
#include <array>
#include <cstdint>
#include <span>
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
  int capacity() const { return capacity_; }  // slots a cell: the most members it has
  // The particles in cell c, in no particular order.
  std::span<const std::int32_t> members(int c) const {
    return {member_.data() + static_cast<std::size_t>(c) * capacity_, static_cast<std::size_t>(size_[c])};
  }
  std::array<int, 3> coords(int c) const { return {c % n_[0], (c / n_[0]) % n_[1], c / (n_[0] * n_[1])}; }
  int index(int x, int y, int z) const { return (z * n_[1] + y) * n_[0] + x; }
  // Cell containing a position (clamped to the grid).
  int locate(const Vec3& p) const;
  double lower(int d, int k) const { return lo_[d] + k * width_[d]; }
  double upper(int d, int k) const { return k + 1 == n_[d] ? lo_[d] + extent_[d] : lo_[d] + (k + 1) * width_[d]; }

  void insert(int i, int c);
  void remove(int i);
  void move(int i, int c) {
    remove(i);
    insert(i, c);
  }

  // Lees-Edwards: the images across z are displaced along x by +-offset, for
  // an offset somewhere in [lo, hi] (the span of one epoch of the engine).
  // The cells seen across z follow the offset: up to 4 + ceil((hi - lo) / width)
  // of them along x instead of 3, which needs at least that many along x.
  void set_slide(double lo, double hi);

  // One cell around another: its index, and the image its particles are seen
  // through from there (the box shift, and its image_code of geometry.hpp).
  // Across a sliding z side the shift is that of the middle of the offset's
  // span, and `slack` is half the span: the x distance is uncertain by that much.
  struct Around {
    int cell, image;
    Vec3 shift;
    double slack;
  };
  // 27 in a fixed grid; across a sliding side 3 x 6 cells instead of 3 x 3.
  static constexpr int kMostAround = 36;
  // The cells around cell c (27, fewer along a wall): fills `out`, returns how many.
  int around(int c, std::array<Around, kMostAround>& out) const;

  // Calls f(j, shift, image) for every particle j in the cells around cell c.
  template <class F>
  void for_neighbours(int c, F&& f) const {
    std::array<Around, kMostAround> cells;
    const int m = around(c, cells);
    for (int k = 0; k < m; ++k)
      for (const std::int32_t j : members(cells[k].cell)) f(j, cells[k].shift, cells[k].image);
  }

  // For the engine's look-ahead: f(cell) for the cells about c, wrapped where
  // periodic, without their images (across a sliding side, the cells straight
  // across: a guess, as a prefetch may be); asking for a cell's members and
  // for a particle's cell.
  template <class F>
  void for_cells_about(int c, F&& f) const {
    const auto k = coords(c);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = wrapped(2, k[2] + dz);
      if (z < 0) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = wrapped(1, k[1] + dy);
        if (y < 0) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = wrapped(0, k[0] + dx);
          if (x >= 0) f(index(x, y, z));
        }
      }
    }
  }
  void prefetch_cell(int c) const {
    __builtin_prefetch(&size_[c]);
    __builtin_prefetch(member_.data() + static_cast<std::size_t>(c) * capacity_);
  }
  void prefetch_cell_of(int i) const { __builtin_prefetch(&cell_[i]); }

  // The cells along a Morton (Z-order) curve: cells near each other on it are near in space.
  std::vector<std::int32_t> curve() const;
  // The particles stored again: the new k is the old order[k], old i the new to[i].
  void renumber(const std::vector<std::int32_t>& order, const std::vector<std::int32_t>& to);

  // Memory of the grid's arrays. The order of a cell's members decides
  // nothing: neighbourhood lists break ties by index.
  std::size_t bytes() const { return sizeof(std::int32_t) * (member_.size() + size_.size() + cell_.size()); }

 private:
  void grow();
  // around()'s cells in the z layer `layer` across a sliding side sz: appends from out[m], returns the new count.
  int across_slide(const std::array<int, 3>& k, int layer, int sz, double shift_z, std::array<Around, kMostAround>& out,
                   int m) const;

  // Cell index k along side d, wrapped if periodic; -1 off the grid.
  int wrapped(int d, int k) const {
    if (k >= 0 && k < n_[d]) return k;
    return periodic_[d] ? (k + n_[d]) % n_[d] : -1;
  }
  // Cell index k along side d, wrapped if periodic: false if off the grid.
  bool neighbour(int d, int k, int& wrapped, double& shift, int& side) const {
    shift = 0;
    side = 0;
    if (k < 0 || k >= n_[d]) {
      if (!periodic_[d]) return false;
      side = k < 0 ? -1 : 1;
      shift = side * extent_[d];
      k = (k + n_[d]) % n_[d];
    }
    wrapped = k;
    return true;
  }

  std::array<int, 3> n_{1, 1, 1};
  std::array<bool, 3> periodic_{true, true, true};
  bool sliding_ = false;
  double slide_lo_ = 0, slide_hi_ = 0;
  Vec3 lo_ = Vec3::Zero(), extent_ = Vec3::Ones(), width_ = Vec3::Ones();
  int capacity_ = 0;  // slots per cell
  std::vector<std::int32_t> member_;  // cell c's members in slots [c capacity_, c capacity_ + size_[c])
  std::vector<std::int32_t> size_;  // members per cell
  std::vector<std::int32_t> cell_;  // per particle: its cell, or -1
};

// Cells cover the box and are at least `width` wide; along a walled z they
// reach half a diameter beyond each wall plane, so the wall hemispheres
// (centres in the planes) are inside.
CellGrid make_cells(const Geometry& g, double diameter, double width, int particles);

}  // namespace granular
