#include "granular/analysis/frame_order.hpp"

#include <algorithm>

namespace granular::analysis {

OrderAnalysis::OrderAnalysis(OrderOptions options) : options_(std::move(options)), order_(options_.l) {
  const auto it = std::find(options_.l.begin(), options_.l.end(), 6);
  if (it != options_.l.end()) l6_ = static_cast<int>(it - options_.l.begin());
}

FrameOrder OrderAnalysis::operator()(const Positions& x, const Box& box) const {
  FrameOrder f;
  f.bonds = options_.cutoff ? neighbours_within(x, box, *options_.cutoff)
                            : nearest_neighbours(x, box, options_.neighbours);
  f.sums = order_.bond_sums(f.bonds);
  // The crystal criterion always needs q6, listed among the l's or not.
  Eigen::MatrixXcd q6;
  if (l6_ >= 0) {
    q6 = order_.per_grain(f.sums.middleCols(order_.column(l6_, -6), 13), f.bonds);
  } else {
    const BondOrder six({6});
    q6 = six.per_grain(six.bond_sums(f.bonds), f.bonds);
  }
  f.crystal = detect_crystal(q6, f.bonds, x.col(2), options_.crystal);
  f.crystal_region = order_.region(f.sums, f.bonds, f.crystal.crystalline);
  f.all = order_.region(f.sums, f.bonds);
  return f;
}

void OrderAnalysis::per_grain(const FrameOrder& frame, Eigen::MatrixXd& Q, Eigen::MatrixXd& W_hat) const {
  const Eigen::MatrixXcd q = order_.per_grain(frame.sums, frame.bonds);
  const auto nl = static_cast<long>(options_.l.size());
  Q.resize(q.rows(), nl);
  W_hat.resize(q.rows(), nl);
  for (long i = 0; i < q.rows(); ++i) {
    const Invariants v = order_.invariants(q.row(i).transpose());
    for (long k = 0; k < nl; ++k) {
      Q(i, k) = v.Q[static_cast<std::size_t>(k)];
      W_hat(i, k) = v.W_hat[static_cast<std::size_t>(k)];
    }
  }
}

}  // namespace granular::analysis
