#include "granular/event_queue.hpp"

namespace granular {

void EventQueue::reset(int particles) {
  events_.assign(static_cast<std::size_t>(particles), Event{});
  heap_.resize(static_cast<std::size_t>(particles));
  where_.resize(static_cast<std::size_t>(particles));
  for (int i = 0; i < particles; ++i) place(i, i);
}

void EventQueue::set(int i, const Event& e) {
  const double old = events_[i].time;
  events_[i] = e;
  if (e.time < old) sift_up(where_[i]);
  else sift_down(where_[i]);
}

void EventQueue::rebuild(std::vector<Event> events) {
  events_ = std::move(events);
  const int n = static_cast<int>(events_.size());
  heap_.resize(static_cast<std::size_t>(n));
  where_.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) place(i, i);
  for (int pos = n / 2 - 1; pos >= 0; --pos) sift_down(pos);
}

void EventQueue::sift_up(int pos) {
  const int i = heap_[pos];
  while (pos > 0) {
    const int parent = (pos - 1) / 2;
    if (!before(i, heap_[parent])) break;
    place(pos, heap_[parent]);
    pos = parent;
  }
  place(pos, i);
}

void EventQueue::sift_down(int pos) {
  const int n = static_cast<int>(heap_.size());
  const int i = heap_[pos];
  while (true) {
    int child = 2 * pos + 1;
    if (child >= n) break;
    if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
    if (!before(heap_[child], i)) break;
    place(pos, heap_[child]);
    pos = child;
  }
  place(pos, i);
}

}  // namespace granular
