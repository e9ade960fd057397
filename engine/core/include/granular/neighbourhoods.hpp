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

  // A select, not a branch: both words are there to read whatever the length.
  std::span<const std::int32_t> of(int i) const {
    const std::int32_t* b = line(i);
    const std::int32_t* first = b[0] <= kInline ? b + 1 : chunk(b[1]);
    return {first, static_cast<std::size_t>(b[0])};
  }
  // Asks for i's list line (the look-ahead's: the entries of a spilled list are not fetched).
  void prefetch(int i) const { __builtin_prefetch(line(i)); }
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
  // Lists that do not fit their line (each in a chunk of its own).
  std::size_t long_lists() const;

 private:
  // A list is a cache line of its own: its length and up to kInline entries,
  // so a typical list (eleven entries) costs one line however long the
  // longest is. A longer list moves whole into a chunk of the spill pool
  // (its line keeps the length and the chunk's number), so it stays one
  // span; it moves back when it is short again. Moves keep the entries'
  // order, so every list reads as it would in one block of its own.
  static constexpr int kSlots = kCacheLine / sizeof(std::int32_t);
  static constexpr int kInline = kSlots - 1;
  std::int32_t* line(int i) { return list_.data() + static_cast<std::size_t>(i) * kSlots; }
  const std::int32_t* line(int i) const { return list_.data() + static_cast<std::size_t>(i) * kSlots; }
  std::int32_t* chunk(std::int32_t c) { return spill_.data() + static_cast<std::size_t>(c) * chunk_slots_; }
  const std::int32_t* chunk(std::int32_t c) const { return spill_.data() + static_cast<std::size_t>(c) * chunk_slots_; }
  std::int32_t* entries(int i) { return line(i)[0] <= kInline ? line(i) + 1 : chunk(line(i)[1]); }
  void push(int i, std::int32_t entry) {
    std::int32_t* b = line(i);
    if (b[0] < kInline) b[1 + b[0]++] = entry;
    else push_long(i, entry);
  }
  void push_long(int i, std::int32_t entry);
  std::int32_t take_chunk();
  void free_chunk(std::int32_t c);
  void widen();

  ParticleArray<std::int32_t> list_;  // kSlots a particle
  ParticleArray<std::int32_t> spill_;  // chunks of chunk_slots_ entries; a free one's first slot links the next
  int chunk_slots_ = 2 * kSlots;
  std::int32_t free_ = -1;  // the first free chunk, or -1
};

}  // namespace granular
