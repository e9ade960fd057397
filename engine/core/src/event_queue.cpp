#include "granular/event_queue.hpp"

#include <algorithm>
#include <cmath>

namespace granular {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Events per bucket near the front of the queue, aimed at when a window is
// laid (engine-bench N = 4000, phi 0.5: 0.5 to 8 the same within noise).
constexpr double kPerBucket = 2.0;
// The width is estimated from at most about this many sampled offsets.
constexpr std::size_t kSample = 512;

}  // namespace

void EventQueue::reset(int particles) { rebuild(std::vector<Event>(static_cast<std::size_t>(particles))); }

void EventQueue::rebuild(std::vector<Event> events, std::vector<std::int32_t> keys) {
  events_.assign(events.begin(), events.end());
  const int n = static_cast<int>(events_.size());
  key_ = std::move(keys);
  if (key_.empty())
    for (int i = 0; i < n; ++i) key_.push_back(i);
  // One bucket per particle: a window then holds about kPerBucket x N events.
  buckets_ = std::max(n, 1);
  link_.assign(static_cast<std::size_t>(n), Link{-1, -1});
  head_.assign(static_cast<std::size_t>(buckets_) + 1, -1);
  heap_.clear();
  clear_window();
  // Everything starts in the overflow; the first top() lays a window over it.
  for (int i = 0; i < n; ++i) push_list(i, buckets_);
  idle_ = false;
}

std::size_t EventQueue::bytes() const {
  return sizeof(Event) * events_.capacity() + sizeof(std::int32_t) * key_.capacity() + sizeof(Link) * link_.capacity() +
         sizeof(std::int32_t) * head_.capacity() + sizeof(Slot) * heap_.capacity() + sizeof(double) * scratch_.capacity();
}

void EventQueue::set(int i, const Event& e) {
  const std::int32_t from = home(events_[i].time), to = home(e.time);
  events_[i] = e;
  if (e.time < kInf) idle_ = false;
  if (from == kHeap) {
    if (to == kHeap) {  // stays in the heap: move it up or down
      const int pos = link_[i].next;
      const Slot s{e.time, i, key_[i]};
      if (before(s, heap_[pos])) sift_up(pos, s);
      else sift_down(pos, s);
    } else {  // the common case: the top particle's next event lies in a later bucket
      pop_heap(i);
      push_list(i, to);
    }
  } else if (to == kHeap) {
    pop_list(i, from);
    push_heap(i, e.time);
  } else if (to != from) {
    pop_list(i, from);
    push_list(i, to);
  }
}

void EventQueue::push_list(int i, std::int32_t b) const {
  Link& l = link_[i];
  l.prev = -1;
  l.next = head_[b];
  if (l.next >= 0) link_[l.next].prev = i;
  head_[b] = i;
}

void EventQueue::pop_list(int i, std::int32_t b) const {
  const Link& l = link_[i];
  if (l.prev >= 0) link_[l.prev].next = l.next;
  else head_[b] = l.next;
  if (l.next >= 0) link_[l.next].prev = l.prev;
}

void EventQueue::push_heap(int i, double t) const {
  heap_.push_back(Slot{t, i, key_[i]});
  sift_up(static_cast<int>(heap_.size()) - 1, Slot{t, i, key_[i]});
}

void EventQueue::pop_heap(int i) const {
  const int pos = link_[i].next;
  const Slot last = heap_.back();
  heap_.pop_back();
  if (pos == static_cast<int>(heap_.size())) return;  // i was the last slot
  if (before(last, heap_[pos])) sift_up(pos, last);
  else sift_down(pos, last);
}

// The heap holds one bucket's few events (about kPerBucket): a binary heap,
// the sifts carrying the moving slot and writing it once where it lands.
void EventQueue::sift_up(int pos, Slot s) const {
  while (pos > 0) {
    const int parent = (pos - 1) / 2;
    if (!before(s, heap_[parent])) break;
    place(pos, heap_[parent]);
    pos = parent;
  }
  place(pos, s);
}

void EventQueue::sift_down(int pos, Slot s) const {
  const int n = static_cast<int>(heap_.size());
  while (true) {
    int child = 2 * pos + 1;
    if (child >= n) break;
    if (child + 1 < n && before(heap_[child + 1], heap_[child])) ++child;
    if (!before(heap_[child], s)) break;
    place(pos, heap_[child]);
    pos = child;
  }
  place(pos, s);
}

// The heap ran empty: sort the next non-empty bucket into it, or, past the
// window's end, lay a new window over the overflow.
void EventQueue::settle() const {
  if (idle_) return;
  while (heap_.empty()) {
    while (++cur_ < buckets_ && head_[cur_] < 0) {
    }
    if (cur_ < buckets_) {
      for (int i = head_[cur_]; i >= 0;) {
        const int next = link_[i].next;
        push_heap(i, events_[i].time);
        i = next;
      }
      head_[cur_] = -1;
    } else if (!lay_window()) {
      idle_ = true;  // every event is kNever: top() is particle 0
      return;
    }
  }
}

// A window that no time reaches: home() sends every event to the overflow.
void EventQueue::clear_window() const {
  ++window_;
  base_ = -kInf;
  inv_width_ = 1;
  cur_ = -1;
}

// Called with the heap and every bucket empty, so the overflow holds all
// events. The window starts at the earliest; its width comes from the
// median offset from there (robust against far renewals), which for
// exponential waiting times is ln 2 times their mean: near the front a
// bucket then holds about kPerBucket events.
bool EventQueue::lay_window() const {
  const int n = static_cast<int>(events_.size());
  double tmin = kInf;
  std::size_t finite = 0;
  for (int i = 0; i < n; ++i) {
    const double t = events_[i].time;
    if (t < kInf) {
      ++finite;
      tmin = std::min(tmin, t);
    }
  }
  clear_window();
  if (finite == 0) return false;
  const std::size_t stride = std::max<std::size_t>(1, finite / kSample);
  scratch_.clear();
  for (int i = 0, k = 0; i < n; ++i) {
    const double t = events_[i].time;
    if (t < kInf && k++ % stride == 0) scratch_.push_back(t - tmin);
  }
  const auto mid = scratch_.begin() + static_cast<std::ptrdiff_t>(scratch_.size() / 2);
  std::nth_element(scratch_.begin(), mid, scratch_.end());
  double width = kPerBucket * (*mid / std::log(2.0)) / double(finite);
  if (!(width > 0) || !std::isfinite(1 / width)) {  // half the events at tmin, or all
    width = *std::max_element(scratch_.begin(), scratch_.end()) / double(buckets_);
    if (!(width > 0) || !std::isfinite(1 / width)) width = 1;
  }
  base_ = tmin;
  inv_width_ = 1 / width;
  // Redistribute in index order (a sequential pass); the earliest event
  // lands in bucket 0, so settle() finds a non-empty bucket.
  head_[buckets_] = -1;
  for (int i = 0; i < n; ++i) push_list(i, home(events_[i].time));
  return true;
}

}  // namespace granular
