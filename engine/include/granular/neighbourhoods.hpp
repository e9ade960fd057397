#pragma once
// Near-neighbour lists in the manner of Donev, Torquato & Stillinger (J.
// Comput. Phys. 202, 737, 2005): every particle owns a neighbourhood, a
// sphere (centre, reach) that contains the particle's own sphere until the
// particle's next update event. Two particles can only touch while their
// neighbourhoods overlap, so a prediction tests just the particles whose
// neighbourhoods overlap its own: about a third of a 27-cell stencil. The
// lists are a function of the centres and reaches alone (their order never
// decides anything), so a checkpoint stores only those two.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "granular/state.hpp"

namespace granular {

// Neighbourhoods reach this fraction of a diameter beyond contact: a wider
// skin means fewer updates but more partners per prediction.
constexpr double kDefaultSkin = 0.3;

class Neighbourhoods {
 public:
  // Room for `particles`, every list empty.
  void reset(int particles);
  void clear_lists() { std::fill(count_.begin(), count_.end(), 0); }

  Eigen::Matrix3Xd centre;  // where the particle was at its last update
  Eigen::VectorXd reach;    // radius of its neighbourhood

  std::span<const std::int32_t> of(int i) const {
    return {list_.data() + static_cast<std::size_t>(i) * capacity_, static_cast<std::size_t>(count_[i])};
  }
  // Makes i and j neighbours of each other.
  void link(int i, int j) {
    push(i, j);
    push(j, i);
  }
  // Takes i out of every list, its own included.
  void unlink(int i);
  std::size_t bytes() const;

 private:
  void push(int i, int j) {
    if (count_[i] == capacity_) grow();
    list_[static_cast<std::size_t>(i) * capacity_ + count_[i]++] = j;
  }
  void grow();

  int capacity_ = 0;
  std::vector<std::int32_t> list_, count_;
};

}  // namespace granular
