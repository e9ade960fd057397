#include "granular/neighbourhoods.hpp"

namespace granular {

void Neighbourhoods::reset(int particles) {
  centre.setZero(3, particles);
  reach.setZero(particles);
  capacity_ = 16;  // grows on demand; a dense packing needs about 14 with a 0.1 skin
  list_.assign(static_cast<std::size_t>(particles) * capacity_, -1);
  count_.assign(static_cast<std::size_t>(particles), 0);
}

void Neighbourhoods::unlink(int i) {
  for (const std::int32_t entry : of(i)) {
    const int j = Near::partner(entry);
    std::int32_t* first = list_.data() + static_cast<std::size_t>(j) * capacity_;
    std::int32_t* last = first + count_[j] - 1;
    for (std::int32_t* p = first; p <= last; ++p)
      if (Near::partner(*p) == i) {
        *p = *last;  // order is irrelevant: swap with the last and shorten
        --count_[j];
        break;
      }
  }
  count_[i] = 0;
}

void Neighbourhoods::grow() {
  const int wider = capacity_ + 8;  // a little at a time: memory per grain matters at large N
  std::vector<std::int32_t> list(count_.size() * static_cast<std::size_t>(wider), -1);
  for (std::size_t i = 0; i < count_.size(); ++i)
    for (int k = 0; k < count_[i]; ++k) list[i * wider + k] = list_[i * capacity_ + k];
  list_ = std::move(list);
  capacity_ = wider;
}

std::size_t Neighbourhoods::bytes() const {
  return sizeof(double) * (centre.size() + reach.size()) + sizeof(std::int32_t) * (list_.size() + count_.size());
}

}  // namespace granular
