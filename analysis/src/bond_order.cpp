#include "granular/analysis/bond_order.hpp"

#include "granular/analysis/spherical_harmonics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace granular::analysis {

BondOrder::BondOrder(std::vector<int> l) : l_(std::move(l)) {
  if (l_.empty()) throw std::invalid_argument("bond order: no l given");
  for (int v : l_) {
    if (v < 1) throw std::invalid_argument("bond order: l must be >= 1");
    start_.push_back(columns_);
    columns_ += 2 * v + 1;
    lmax_ = std::max(lmax_, v);
    w_.emplace_back(v);
  }
}

Eigen::MatrixXcd BondOrder::bond_sums(const NeighbourList& bonds) const {
  const long n = bonds.grains();
  Eigen::MatrixXcd sums = Eigen::MatrixXcd::Zero(n, columns_);
  SphericalHarmonics harmonics(lmax_);
  std::vector<std::complex<double>> y(static_cast<std::size_t>(harmonics.size()));
  for (long i = 0; i < n; ++i)
    for (long b = bonds.offset[static_cast<std::size_t>(i)]; b < bonds.offset[static_cast<std::size_t>(i) + 1]; ++b) {
      harmonics.evaluate(bonds.bond[static_cast<std::size_t>(b)], y.data());
      for (std::size_t k = 0; k < l_.size(); ++k)
        for (int m = -l_[k]; m <= l_[k]; ++m)
          sums(i, start_[k] + m + l_[k]) += y[static_cast<std::size_t>(SphericalHarmonics::index(l_[k], m))];
    }
  return sums;
}

Eigen::MatrixXcd BondOrder::per_grain(const Eigen::MatrixXcd& sums, const NeighbourList& bonds) const {
  Eigen::MatrixXcd q = sums;
  for (long i = 0; i < q.rows(); ++i) {
    const long c = bonds.count(i);
    if (c > 0) q.row(i) /= static_cast<double>(c);
  }
  return q;
}

Invariants BondOrder::invariants(const Eigen::VectorXcd& q) const {
  Invariants out;
  out.l = l_;
  for (std::size_t k = 0; k < l_.size(); ++k) {
    const int l = l_[k];
    const auto block = q.segment(start_[k], 2 * l + 1);
    const double norm2 = block.squaredNorm();
    out.Q.push_back(std::sqrt(4.0 * std::numbers::pi / (2 * l + 1) * norm2));
    const Eigen::VectorXcd copy = block;  // contiguous for the 3j sum
    const double w = w_[k](copy.data());
    out.W.push_back(w);
    // Below round-off the ratio means nothing (e.g. W4-hat of an icosahedron).
    out.W_hat.push_back(norm2 > 1e-24 ? w / std::pow(norm2, 1.5) : std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

Eigen::VectorXcd BondOrder::region_sum(const Eigen::MatrixXcd& sums, const NeighbourList& bonds,
                                       const std::vector<char>& member, long& bond_count) const {
  Eigen::VectorXcd total = Eigen::VectorXcd::Zero(columns_);
  for (long i = 0; i < sums.rows(); ++i) {
    if (!member.empty() && !member[static_cast<std::size_t>(i)]) continue;
    total += sums.row(i).transpose();
    bond_count += bonds.count(i);
  }
  return total;
}

Invariants BondOrder::region(const Eigen::MatrixXcd& sums, const NeighbourList& bonds,
                             const std::vector<char>& member) const {
  long count = 0;
  Eigen::VectorXcd q = region_sum(sums, bonds, member, count);
  if (count > 0) q /= static_cast<double>(count);
  return invariants(q);
}

Invariants shell_invariants(const std::vector<Eigen::Vector3d>& shell, const std::vector<int>& l) {
  NeighbourList one;
  one.bond = shell;
  one.index.assign(shell.size(), 0);
  one.offset.push_back(static_cast<long>(shell.size()));
  const BondOrder order(l);
  return order.region(order.bond_sums(one), one);
}

}  // namespace granular::analysis
