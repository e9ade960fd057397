#include "granular/analysis/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace granular::analysis {
namespace {

// A uniform grid of cells over the grains; bounded sides span the data.
class CellGrid {
 public:
  CellGrid(const Positions& x, const Box& box, double cell_size) : x_(x), box_(box) {
    for (int k = 0; k < 3; ++k) {
      if (box.periodic[k]) {
        lo_[k] = 0.0;
        span_[k] = box.length[k];
      } else {
        lo_[k] = x.rows() ? x.col(k).minCoeff() : 0.0;
        span_[k] = std::max(x.rows() ? x.col(k).maxCoeff() - lo_[k] : 0.0, 1e-12);
      }
      n_[k] = std::clamp(static_cast<int>(span_[k] / cell_size), 1, 256);
      size_[k] = span_[k] / n_[k];
    }
    head_.assign(static_cast<std::size_t>(n_[0] * n_[1] * n_[2]), -1);
    next_.assign(static_cast<std::size_t>(x.rows()), -1);
    for (long i = 0; i < x.rows(); ++i) {
      const auto c = cell_of(x.row(i).transpose());
      const std::size_t id = flat(c[0], c[1], c[2]);
      next_[static_cast<std::size_t>(i)] = head_[id];
      head_[id] = i;
    }
  }

  // Calls f(j, separation) for every j != i closer than r.
  template <class F>
  void for_each_within(long i, double r, F&& f) const {
    const Eigen::Vector3d a = x_.row(i).transpose();
    const auto c = cell_of(a);
    std::array<std::vector<int>, 3> range;
    for (int k = 0; k < 3; ++k) {
      const int s = static_cast<int>(std::ceil(r / size_[k]));
      if (box_.periodic[k] && 2 * s + 1 >= n_[k]) {
        for (int m = 0; m < n_[k]; ++m) range[k].push_back(m);  // every cell once
      } else {
        for (int m = c[k] - s; m <= c[k] + s; ++m) {
          if (box_.periodic[k]) range[k].push_back((m % n_[k] + n_[k]) % n_[k]);
          else if (m >= 0 && m < n_[k]) range[k].push_back(m);
        }
      }
    }
    const double r2 = r * r;
    for (int cx : range[0])
      for (int cy : range[1])
        for (int cz : range[2])
          for (long j = head_[flat(cx, cy, cz)]; j >= 0; j = next_[static_cast<std::size_t>(j)]) {
            if (j == i) continue;
            const Eigen::Vector3d d = box_.separation(a, x_.row(j).transpose());
            if (d.squaredNorm() < r2) f(j, d);
          }
  }

 private:
  std::array<int, 3> cell_of(const Eigen::Vector3d& p) const {
    std::array<int, 3> c{};
    for (int k = 0; k < 3; ++k) {
      double u = p[k] - lo_[k];
      if (box_.periodic[k]) u -= span_[k] * std::floor(u / span_[k]);
      c[k] = std::clamp(static_cast<int>(u / size_[k]), 0, n_[k] - 1);
    }
    return c;
  }
  std::size_t flat(int a, int b, int c) const {
    return static_cast<std::size_t>((a * n_[1] + b) * n_[2] + c);
  }

  const Positions& x_;
  const Box& box_;
  std::array<double, 3> lo_{}, span_{}, size_{};
  std::array<int, 3> n_{};
  std::vector<long> head_, next_;
};

struct Candidate {
  double r2;
  int j;
  Eigen::Vector3d d;
};

void append(NeighbourList& out, std::vector<Candidate>& c, std::size_t keep) {
  std::sort(c.begin(), c.end(), [](const Candidate& a, const Candidate& b) {
    return a.r2 < b.r2 || (a.r2 == b.r2 && a.j < b.j);
  });
  for (std::size_t m = 0; m < std::min(keep, c.size()); ++m) {
    out.index.push_back(c[m].j);
    out.bond.push_back(c[m].d);
  }
  out.offset.push_back(static_cast<long>(out.index.size()));
}

double shortest_periodic_half(const Box& box) {
  double h = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k)
    if (box.periodic[k]) h = std::min(h, 0.5 * box.length[k]);
  return h;
}

}  // namespace

NeighbourList nearest_neighbours(const Positions& x, const Box& box, int k) {
  const long n = x.rows();
  if (k < 1 || k >= n) throw std::invalid_argument("neighbours: need 1 <= k < N");
  // A radius that holds about 2k grains at the mean density; grown per grain if short.
  Eigen::Vector3d span;
  for (int d = 0; d < 3; ++d)
    span[d] = box.periodic[d] ? box.length[d] : std::max(x.col(d).maxCoeff() - x.col(d).minCoeff(), 1e-12);
  const double r0 = std::cbrt(3.0 * 2.0 * k * span.prod() / (4.0 * std::numbers::pi * static_cast<double>(n)));
  // Beyond half a periodic side the search still visits every cell once, so the
  // nearest image of each grain is found; no separation exceeds |span|.
  const double r_all = span.norm();
  const CellGrid grid(x, box, r0);

  NeighbourList out;
  out.index.reserve(static_cast<std::size_t>(n * k));
  out.bond.reserve(static_cast<std::size_t>(n * k));
  std::vector<Candidate> c;
  for (long i = 0; i < n; ++i) {
    double r = r0;
    for (;;) {
      c.clear();
      grid.for_each_within(i, r, [&](long j, const Eigen::Vector3d& d) {
        c.push_back({d.squaredNorm(), static_cast<int>(j), d});
      });
      if (static_cast<int>(c.size()) >= k || r > r_all) break;
      r *= 1.5;
    }
    append(out, c, static_cast<std::size_t>(k));
  }
  return out;
}

NeighbourList neighbours_within(const Positions& x, const Box& box, double cutoff) {
  if (!(cutoff > 0)) throw std::invalid_argument("neighbours: cutoff must be positive");
  if (cutoff > shortest_periodic_half(box))
    throw std::invalid_argument("neighbours: cutoff exceeds half the shortest periodic side");
  const CellGrid grid(x, box, cutoff);
  NeighbourList out;
  std::vector<Candidate> c;
  for (long i = 0; i < x.rows(); ++i) {
    c.clear();
    grid.for_each_within(i, cutoff, [&](long j, const Eigen::Vector3d& d) {
      c.push_back({d.squaredNorm(), static_cast<int>(j), d});
    });
    append(out, c, c.size());
  }
  return out;
}

}  // namespace granular::analysis
