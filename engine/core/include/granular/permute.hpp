#pragma once
// A storage reordering done in place: record k takes what record order[k]
// held, walking each cycle of the permutation with swaps. A copy into a new
// array would map fresh pages at every reordering (the programs fix glibc's
// mmap threshold at 128 KiB, stage.cpp) and fault them in again.
#include <cstdint>
#include <vector>

namespace granular {

// `swap(a, b)` exchanges records a and b; order is a permutation of 0..n-1.
template <class Swap>
void permute_in_place(const std::vector<std::int32_t>& order, Swap swap) {
  const std::size_t n = order.size();
  std::vector<bool> done(n, false);
  for (std::size_t start = 0; start < n; ++start) {
    if (done[start]) continue;
    for (std::size_t k = start;;) {
      done[k] = true;
      const auto j = static_cast<std::size_t>(order[k]);
      if (j == start) break;
      swap(k, j);
      k = j;
    }
  }
}

}  // namespace granular
