#include "granular/neighbourhoods.hpp"

#include <algorithm>

#include "granular/permute.hpp"

namespace granular {

void Neighbourhoods::reset(int particles) {
  sphere.assign(static_cast<std::size_t>(particles), Sphere{Vec3::Zero(), 0.0});
  // A line a list: about eleven partners on average at phi 0.5 with a 0.4 skin (0.95 grains a
  // unit volume within 1.4 diameters), so only the longest lists spill; a chunk of two lines
  // holds any of them, and all chunks widen if one list outgrows that.
  list_.assign(static_cast<std::size_t>(particles) * kSlots, 0);
  chunk_slots_ = 2 * kSlots;
  spill_.clear();
  free_ = -1;
}

void Neighbourhoods::clear_lists() {
  for (std::size_t i = 0; i < sphere.size(); ++i) line(static_cast<int>(i))[0] = 0;
  spill_.clear();
  free_ = -1;
}

std::int32_t Neighbourhoods::take_chunk() {
  if (free_ >= 0) {
    const std::int32_t c = free_;
    free_ = chunk(c)[0];
    return c;
  }
  const auto c = static_cast<std::int32_t>(spill_.size() / static_cast<std::size_t>(chunk_slots_));
  spill_.resize(spill_.size() + static_cast<std::size_t>(chunk_slots_));
  return c;
}

void Neighbourhoods::free_chunk(std::int32_t c) {
  chunk(c)[0] = free_;
  free_ = c;
}

void Neighbourhoods::push_long(int i, std::int32_t entry) {
  std::int32_t* b = line(i);
  if (b[0] == kInline) {  // the list leaves its line, whole
    const std::int32_t c = take_chunk();
    std::copy_n(b + 1, kInline, chunk(c));
    b[1] = c;
  } else if (b[0] == chunk_slots_) {
    widen();
  }
  chunk(b[1])[b[0]++] = entry;
}

void Neighbourhoods::widen() {
  // A line at a time, for every chunk: lists this long are rare.
  const int wider = chunk_slots_ + kSlots;
  const std::size_t chunks = spill_.size() / static_cast<std::size_t>(chunk_slots_);
  decltype(spill_) spill(chunks * wider, 0);
  for (std::size_t c = 0; c < chunks; ++c)
    std::copy_n(spill_.data() + c * chunk_slots_, chunk_slots_, spill.data() + c * wider);
  spill_ = std::move(spill);
  chunk_slots_ = wider;
}

void Neighbourhoods::unlink(int i) {
  for (const std::int32_t entry : of(i)) {
    const int j = Near::partner(entry);
    std::int32_t* b = line(j);
    std::int32_t* first = entries(j);
    std::int32_t* last = first + b[0] - 1;
    for (std::int32_t* p = first; p <= last; ++p)
      if (Near::partner(*p) == i) {
        *p = *last;  // order is irrelevant: swap with the last and shorten
        if (--b[0] == kInline) {  // short again: back into its line
          const std::int32_t c = b[1];
          std::copy_n(chunk(c), kInline, b + 1);
          free_chunk(c);
        }
        break;
      }
  }
  std::int32_t* own = line(i);
  if (own[0] > kInline) free_chunk(own[1]);
  own[0] = 0;
}

void Neighbourhoods::renumber(const std::vector<std::int32_t>& order, const std::vector<std::int32_t>& to) {
  // Lines and spheres move in place; a long list keeps its chunk, whose number its line carries.
  permute_in_place(order, [&](std::size_t a, std::size_t b) {
    std::swap(sphere[a], sphere[b]);
    std::swap_ranges(line(static_cast<int>(a)), line(static_cast<int>(a)) + kSlots, line(static_cast<int>(b)));
  });
  for (std::size_t k = 0; k < order.size(); ++k) {
    std::int32_t* e = entries(static_cast<int>(k));
    for (std::int32_t* end = e + line(static_cast<int>(k))[0]; e != end; ++e)
      *e = Near::pack(to[Near::partner(*e)], Near::image(*e));
  }
}

std::size_t Neighbourhoods::long_lists() const {
  std::size_t n = 0;
  for (std::size_t i = 0; i < sphere.size(); ++i) n += line(static_cast<int>(i))[0] > kInline;
  return n;
}

std::size_t Neighbourhoods::bytes() const {
  return sizeof(Sphere) * sphere.size() + sizeof(std::int32_t) * (list_.size() + spill_.capacity());
}

Eigen::Matrix3Xd Neighbourhoods::centres() const {
  Eigen::Matrix3Xd c(3, static_cast<Eigen::Index>(sphere.size()));
  for (std::size_t i = 0; i < sphere.size(); ++i) c.col(static_cast<Eigen::Index>(i)) = sphere[i].centre;
  return c;
}

Eigen::VectorXd Neighbourhoods::reaches() const {
  Eigen::VectorXd r(static_cast<Eigen::Index>(sphere.size()));
  for (std::size_t i = 0; i < sphere.size(); ++i) r[static_cast<Eigen::Index>(i)] = sphere[i].reach;
  return r;
}

}  // namespace granular
