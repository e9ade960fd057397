#pragma once
// Near-neighbour lists in the manner of Donev, Torquato & Stillinger (J.
// Comput. Phys. 202, 737, 2005): every particle owns a neighbourhood, a
// sphere (centre, reach) that contains the particle's own sphere until the
// particle's next update event. Two particles can only touch while their
// neighbourhoods overlap, so a prediction tests just the particles whose
// neighbourhoods overlap its own: about a third of a 27-cell stencil. The
// lists are a function of the centres and reaches alone (their order never
// decides anything), so a checkpoint stores only those two.
// docs/REFERENCES.md, "Neighbourhood lists".
//
// An entry also names the periodic image of the partner that i sees. Positions
// wrap into the box only at a particle's own update, so between the updates
// of i and j the image that linked them is the right one: predictions need no
// minimum-image search.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "granular/cache_line.hpp"
#include "granular/geometry.hpp"
#include "granular/state.hpp"

namespace granular {

// Neighbourhoods reach this fraction of a diameter beyond contact: a wider
// skin means fewer updates but more partners per prediction.
constexpr double kDefaultSkin = 0.4;

// One list entry: the partner's index and which image of it (image_code).
struct Near {
  static constexpr int kImageBits = 5;
  static std::int32_t pack(int j, int image) { return (j << kImageBits) | image; }
  static int partner(std::int32_t entry) { return entry >> kImageBits; }
  static int image(std::int32_t entry) { return entry & ((1 << kImageBits) - 1); }
  static int opposite(int code) { return 26 - code; }  // the code of (-sx, -sy, -sz)
};

// A particle's neighbourhood, in half a cache line: the scans of a list
// update read one per candidate.
struct alignas(32) Sphere {
  Vec3 centre;  // where the particle was at its last update
  double reach;  // radius of its neighbourhood
};

class Neighbourhoods {
 public:
  // Room for `particles`, every list empty.
  void reset(int particles);
  void clear_lists();

  ParticleArray<Sphere> sphere;
  Eigen::Matrix3Xd centres() const;
  Eigen::VectorXd reaches() const;

  std::span<const std::int32_t> of(int i) const {
    const std::int32_t* b = block(i);
    return {b + 1, static_cast<std::size_t>(b[0])};
  }
  // Makes i and j neighbours of each other, i seeing j through `image`.
  void link(int i, int j, int image) {
    push(i, Near::pack(j, image));
    push(j, Near::pack(i, Near::opposite(image)));
  }
  // Takes i out of every list, its own included.
  void unlink(int i);
  // The particles stored again: the new k is the old order[k], old i the new to[i].
  void renumber(const std::vector<std::int32_t>& order, const std::vector<std::int32_t>& to);
  std::size_t bytes() const;

 private:
  // A list is its length and then its entries, in cache lines of its own:
  // a typical list (nine entries) is one line, where a length kept apart
  // would cost a second line at every partner an update touches.
  static constexpr int kSlots = kCacheLine / sizeof(std::int32_t);
  std::int32_t* block(int i) { return list_.data() + static_cast<std::size_t>(i) * stride_; }
  const std::int32_t* block(int i) const { return list_.data() + static_cast<std::size_t>(i) * stride_; }
  void push(int i, std::int32_t entry) {
    std::int32_t* b = block(i);
    if (b[0] == stride_ - 1) {
      grow();
      b = block(i);
    }
    b[1 + b[0]++] = entry;
  }
  void grow();

  int stride_ = 0;  // slots per list: its length and stride_ - 1 entries
  ParticleArray<std::int32_t> list_;
};

}  // namespace granular
