#pragma once
// Engine::fetch_ahead, the look-ahead's walk over the calendar's next buckets
// (look_ahead.hpp: its distances). The end of engine.hpp, which includes it
// after the class; include engine.hpp, not this.

#include "granular/engine.hpp"

namespace granular {

// Prefetches only: what it reads decides nothing (a bucket's members in the
// order of its list, events that may be stale by the time they come), so it
// never changes a result, only which lines are in cache.
template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::fetch_ahead() {
  const std::int32_t cur = queue_.current_bucket();
  if (queue_.window() != ahead_window_ || opened_ < cur) {  // a new window, or the chains fell behind
    ahead_window_ = queue_.window();
    opened_ = cur;
    chain_.fill(-1);
    seen_ = partners_done_ = far_done_ = 0;
  }
  // Stage one: a step along each chain; a particle found has its own records asked for.
  const std::int32_t last = std::min(cur + ahead_.open, queue_.buckets() - 1);
  for (int c = 0; c < kChains; ++c) {
    std::int32_t p = chain_[c];
    if (p >= 0) {
      if (chain_bucket_[c] <= cur) {
        p = -1;  // overtaken: p may be in the heap now, its link a heap position
      } else if (seen_ - far_done_ < kAheadRing) {
        ring_[seen_++ % kAheadRing] = Ahead{p, chain_bucket_[c], -1};
        __builtin_prefetch(&flight_[p]);
        __builtin_prefetch(&near_.sphere[p]);
        near_.prefetch(p);
        queue_.prefetch_key(p);
        p = queue_.next_in(p);
      } else {
        continue;  // the ring is full: wait
      }
    }
    while (p < 0 && opened_ < last) {
      p = queue_.first_in(++opened_);
      chain_bucket_[c] = opened_;
    }
    if (p >= 0) queue_.prefetch(p);
    chain_[c] = p;
  }
  // Stage two: the particle's event and list are in cache; ask for its partner's and its list's
  // records; for a renewal, the lists it leaves, its cell and the cells about where it will be.
  while (partners_done_ != seen_) {
    Ahead& a = ring_[partners_done_ % kAheadRing];
    if (a.bucket > cur + ahead_.partners) break;
    ++partners_done_;
    if (a.bucket < cur) continue;  // its event is past
    const int p = a.particle;
    fetch_by_id(p);
    const Event& e = queue_.event(p);
    if (e.kind == EventKind::Pair) {
      for (const std::int32_t entry : near_.of(p)) __builtin_prefetch(&flight_[Near::partner(entry)]);
      const int j = e.partner;
      __builtin_prefetch(&flight_[j]);
      __builtin_prefetch(&near_.sphere[j]);
      near_.prefetch(j);
      queue_.prefetch(j);
      queue_.prefetch_key(j);
    } else if (e.kind == EventKind::Renew && e.time < kNever) {  // (a grain at rest never leaves)
      for (const std::int32_t entry : near_.of(p)) near_.prefetch(Near::partner(entry));
      const Flight& f = flight_[p];
      a.cell = cells_.locate(f.r + f.v * (e.time - f.t));
      cells_.for_cells_about(a.cell, [&](int c) { cells_.prefetch_cell(c); });
      cells_.prefetch_cell_of(p);
    } else {
      for (const std::int32_t entry : near_.of(p)) __builtin_prefetch(&flight_[Near::partner(entry)]);
    }
  }
  // Stage three: the partner's list, unless the event is stale (then only p predicts again); for a
  // renewal, the spheres of the cells about, and its cell's members.
  while (far_done_ != partners_done_) {
    const Ahead a = ring_[far_done_ % kAheadRing];
    if (a.bucket > cur + ahead_.far) break;
    ++far_done_;
    if (a.bucket < cur) continue;
    const Event& e = queue_.event(a.particle);
    if (e.kind == EventKind::Pair) {
      if (flight_[e.partner].counter != e.partner_counter) continue;
      fetch_by_id(e.partner);
      for (const std::int32_t entry : near_.of(e.partner)) __builtin_prefetch(&flight_[Near::partner(entry)]);
    } else if (e.kind == EventKind::Renew && a.cell >= 0) {
      cells_.for_cells_about(a.cell, [&](int c) {
        for (const std::int32_t j : cells_.members(c)) __builtin_prefetch(&near_.sphere[j]);
      });
      if (const int c = cells_.cell_of(a.particle); c >= 0) cells_.prefetch_cell(c);
    }
  }
}

}  // namespace granular
