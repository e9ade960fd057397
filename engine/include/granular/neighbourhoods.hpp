#pragma once
// Near-neighbour lists in the manner of Donev, Torquato & Stillinger (J.
// Comput. Phys. 202, 737, 2005): every particle owns a neighbourhood, a
// sphere (centre, reach) that contains the particle's own sphere until the
// particle's next update event. Two particles can only touch while their
// neighbourhoods overlap, so a prediction tests just the particles whose
// neighbourhoods overlap its own: about a third of a 27-cell stencil. The
// lists are a function of the centres and reaches alone (their order never
// decides anything), so a checkpoint stores only those two.
//
// An entry also names the periodic image of the partner that i sees. Positions
// wrap into the box only at a particle's own update, so between the updates
// of i and j the image that linked them is the right one: predictions need no
// minimum-image search.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "granular/geometry.hpp"
#include "granular/state.hpp"

namespace granular {

// Neighbourhoods reach this fraction of a diameter beyond contact: a wider
// skin means fewer updates but more partners per prediction.
constexpr double kDefaultSkin = 0.3;

// One list entry: the partner's index and which image of it (image_code).
struct Near {
  static constexpr int kImageBits = 5;
  static std::int32_t pack(int j, int image) { return (j << kImageBits) | image; }
  static int partner(std::int32_t entry) { return entry >> kImageBits; }
  static int image(std::int32_t entry) { return entry & ((1 << kImageBits) - 1); }
  static int opposite(int code) { return 26 - code; }  // the code of (-sx, -sy, -sz)
};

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
  // Makes i and j neighbours of each other, i seeing j through `image`.
  void link(int i, int j, int image) {
    push(i, Near::pack(j, image));
    push(j, Near::pack(i, Near::opposite(image)));
  }
  // Takes i out of every list, its own included.
  void unlink(int i);
  std::size_t bytes() const;

 private:
  void push(int i, std::int32_t entry) {
    if (count_[i] == capacity_) grow();
    list_[static_cast<std::size_t>(i) * capacity_ + count_[i]++] = entry;
  }
  void grow();

  int capacity_ = 0;
  std::vector<std::int32_t> list_, count_;
};

}  // namespace granular
