#include "granular/event_queue.hpp"

#include <algorithm>

namespace granular {

void EventQueue::reset(int particles) {
  events_.assign(static_cast<std::size_t>(particles), Event{});
  heap_.resize(static_cast<std::size_t>(particles));
  where_.resize(static_cast<std::size_t>(particles));
  for (int i = 0; i < particles; ++i) place(i, Slot{events_[i].time, i});
}

void EventQueue::set(int i, const Event& e) {
  const double old = events_[i].time;
  events_[i] = e;
  const Slot s{e.time, i};
  if (e.time < old) sift_up(where_[i], s);
  else sift_down(where_[i], s);
}

void EventQueue::rebuild(std::vector<Event> events) {
  events_ = std::move(events);
  const int n = static_cast<int>(events_.size());
  heap_.resize(static_cast<std::size_t>(n));
  where_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) place(i, Slot{events_[i].time, i});
  for (int pos = (n - 2) / 4; pos >= 0; --pos) sift_down(pos, heap_[pos]);
}

// A 4-ary heap: half the depth of a binary one, and the four children of a
// slot share a cache line. Both sifts carry the moving slot and write it
// once where it lands.
void EventQueue::sift_up(int pos, Slot s) {
  while (pos > 0) {
    const int parent = (pos - 1) / 4;
    if (!before(s, heap_[parent])) break;
    place(pos, heap_[parent]);
    pos = parent;
  }
  place(pos, s);
}

void EventQueue::sift_down(int pos, Slot s) {
  const int n = static_cast<int>(heap_.size());
  while (true) {
    const int first = 4 * pos + 1;
    if (first >= n) break;
    int child = first;
    for (int c = first + 1; c < std::min(first + 4, n); ++c)
      if (before(heap_[c], heap_[child])) child = c;
    if (!before(heap_[child], s)) break;
    place(pos, heap_[child]);
    pos = child;
  }
  place(pos, s);
}

}  // namespace granular
