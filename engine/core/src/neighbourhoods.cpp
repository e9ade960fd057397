#include "granular/neighbourhoods.hpp"

#include <algorithm>

namespace granular {

void Neighbourhoods::reset(int particles) {
  sphere.assign(static_cast<std::size_t>(particles), Sphere{Vec3::Zero(), 0.0});
  // One line (15 entries), and more on demand: about eleven partners on average at phi 0.5
  // with a 0.4 skin (0.95 grains a unit volume within 1.4 diameters), so the longest lists
  // take a second line.
  stride_ = kSlots;
  list_.assign(static_cast<std::size_t>(particles) * stride_, 0);
}

void Neighbourhoods::clear_lists() {
  for (std::size_t i = 0; i < sphere.size(); ++i) block(static_cast<int>(i))[0] = 0;
}

void Neighbourhoods::unlink(int i) {
  for (const std::int32_t entry : of(i)) {
    std::int32_t* b = block(Near::partner(entry));
    std::int32_t* last = b + b[0];
    for (std::int32_t* p = b + 1; p <= last; ++p)
      if (Near::partner(*p) == i) {
        *p = *last;  // order is irrelevant: swap with the last and shorten
        --b[0];
        break;
      }
  }
  block(i)[0] = 0;
}

void Neighbourhoods::renumber(const std::vector<std::int32_t>& order, const std::vector<std::int32_t>& to) {
  ParticleArray<Sphere> moved(sphere.size());
  decltype(list_) list(list_.size());
  for (std::size_t k = 0; k < order.size(); ++k) {
    moved[k] = sphere[order[k]];
    const std::int32_t* from = block(order[k]);
    std::int32_t* b = list.data() + k * stride_;
    b[0] = from[0];
    for (int e = 1; e <= from[0]; ++e) b[e] = Near::pack(to[Near::partner(from[e])], Near::image(from[e]));
  }
  sphere = std::move(moved);
  list_ = std::move(list);
}

void Neighbourhoods::grow() {
  // A line at a time: memory per grain matters at large N.
  const int wider = stride_ + kSlots;
  const std::size_t n = list_.size() / static_cast<std::size_t>(stride_);
  decltype(list_) list(n * wider, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t* from = block(static_cast<int>(i));
    std::copy_n(from, 1 + from[0], list.data() + i * wider);
  }
  list_ = std::move(list);
  stride_ = wider;
}

std::size_t Neighbourhoods::bytes() const {
  return sizeof(Sphere) * sphere.size() + sizeof(std::int32_t) * list_.size();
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
