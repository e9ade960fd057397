#pragma once
// One pending event per particle in a calendar queue (Brown, CACM 31, 1220,
// 1988): a window of equal-width time buckets, each an unsorted list; only
// the earliest non-empty bucket is sorted, in a small heap. Events beyond
// the window (and kNever) wait in an overflow list until the window is used
// up, then a new window is laid over them. Most updates are a list push and
// pop instead of a sift through log N levels of a heap over all particles.
// docs/REFERENCES.md, "Calendar queue".
//
// The order is exactly that of a heap over (time, key): ties go to the
// lower key, so the order of events never depends on the queue's layout
// (bit-identical resume). A particle's key is its index unless rebuild() is
// given others: the engine's are grain ids, so where it stores a grain
// decides nothing. A bucket holds a range of times, so equal times always
// share a bucket and meet in the heap.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "granular/cache_line.hpp"

namespace granular {

enum class EventKind : std::uint8_t { None, Pair, Renew, Plane };

struct Event {
  double time = std::numeric_limits<double>::infinity();
  std::int32_t partner = -1;  // Pair: the other particle
  std::uint32_t partner_counter = 0;  // partner's counter when predicted
  EventKind kind = EventKind::None;
  std::uint8_t side = 0;  // Plane: the backstop, 0 bottom, 1 top; unread otherwise (in the padding)
};
static_assert(sizeof(Event) == 24, "an event is three words; the queue moves them often");

class EventQueue {
 public:
  void reset(int particles);
  // The particle with the earliest (time, index); 0 when every event is
  // kNever. Sorts the next bucket when the current one ran empty: a burst of
  // set() calls (start, rescale, restore) costs no window work until asked.
  int top() const {
    if (heap_.empty()) settle();
    return heap_.empty() ? 0 : heap_[0].particle;
  }
  const Event& event(int i) const { return events_[i]; }
  const ParticleArray<Event>& events() const { return events_; }
  void set(int i, const Event& e);
  // Rebuilds the queue from events, as after loading a checkpoint; the
  // particles' tie keys are `keys`, or their indices when it is empty.
  void rebuild(std::vector<Event> events, std::vector<std::int32_t> keys = {});
  std::int32_t key(int i) const { return key_[i]; }

  // A view of what comes next, for fetching records before their events
  // (the engine's look-ahead); it reads the layout and changes nothing. The
  // bucket sorted in the heap now (at or before top()'s event, -1 before
  // the first top()), the number of buckets, and the window's generation:
  // a new window lays every event out again. A bucket's first particle, or
  // -1; the particle after i in its bucket, or -1 (for a particle in the
  // heap, its heap position: a wrong guess, never a wrong index).
  std::int32_t current_bucket() const { return cur_; }
  std::int32_t buckets() const { return buckets_; }
  std::uint32_t window() const { return window_; }
  std::int32_t first_in(std::int32_t b) const { return head_[b]; }
  std::int32_t next_in(int i) const { return link_[i].next; }
  // Asks for i's event and link (the lines the look-ahead reads next) and its key.
  void prefetch(int i) const {
    __builtin_prefetch(&events_[i]);
    __builtin_prefetch(&link_[i]);
  }
  void prefetch_key(int i) const { __builtin_prefetch(&key_[i]); }
  // Memory of the queue's arrays.
  std::size_t bytes() const;

 private:
  struct Slot {
    double time;
    std::int32_t particle, key;  // the key fills what was padding
  };
  // A particle's place: its neighbours in a bucket's (or the overflow's)
  // doubly linked list, or in the heap its position (in `next`). Which of
  // the two, and which bucket, is home() of its event's time (see there):
  // 8 bytes a particle, not 16 with the bucket and position apart.
  struct Link {
    std::int32_t next, prev;
  };
  static constexpr std::int32_t kHeap = -1;
  static bool before(const Slot& a, const Slot& b) { return a.time < b.time || (a.time == b.time && a.key < b.key); }
  // The bucket an event at time t belongs in: kHeap up to the current
  // bucket (earlier times included), buckets_ (the overflow) at and beyond
  // the window's end. Monotone in t, so every event outside the heap is
  // later than every event in it. It is also where each event is: the
  // window changes only with every bucket empty and every event placed
  // again, and the current bucket moves on only to a bucket that settle()
  // then empties into the heap.
  std::int32_t home(double t) const {
    const double x = (t - base_) * inv_width_;
    if (x < double(cur_ + 1)) return kHeap;
    if (x < double(buckets_)) return static_cast<std::int32_t>(x);
    return buckets_;
  }
  void push_list(int i, std::int32_t b) const;
  void pop_list(int i, std::int32_t b) const;
  void push_heap(int i, double t) const;
  void pop_heap(int i) const;
  void sift_up(int pos, Slot s) const;
  void sift_down(int pos, Slot s) const;
  void place(int pos, const Slot& s) const {
    heap_[pos] = s;
    link_[s.particle].next = pos;
  }
  void settle() const;
  bool lay_window() const;
  void clear_window() const;

  ParticleArray<Event> events_;
  std::vector<std::int32_t> key_;  // per particle: its place among equal times
  // The layout below changes in top() (settle), not the order it reports.
  mutable ParticleArray<Link> link_;
  mutable ParticleArray<std::int32_t> head_;  // buckets_ + 1 heads; the last one is the overflow
  mutable std::vector<Slot> heap_;  // every event of the buckets up to cur_
  mutable std::vector<double> scratch_;  // lay_window's offsets
  std::int32_t buckets_ = 0;
  mutable std::int32_t cur_ = -1;
  mutable double base_ = 0, inv_width_ = 1;
  mutable bool idle_ = false;  // nothing but kNever: settle() has nothing to do until a set()
  mutable std::uint32_t window_ = 0;  // bumped at every clear_window()
};

}  // namespace granular
