#pragma once
// One pending event per particle in an indexed 4-ary heap: O(log N) update,
// O(1) look at the earliest. Ties are broken by particle index so that the
// order of events never depends on the heap's layout (bit-identical resume).
#include <cstdint>
#include <limits>
#include <vector>

namespace granular {

enum class EventKind : std::uint8_t { None, Pair, Renew, Plane };

struct Event {
  double time = std::numeric_limits<double>::infinity();
  std::int32_t partner = -1;         // Pair: the other particle; Plane: 0 bottom, 1 top
  std::uint32_t partner_counter = 0; // partner's counter when predicted
  EventKind kind = EventKind::None;
};

class EventQueue {
 public:
  void reset(int particles);
  int top() const { return heap_[0].particle; }
  const Event& event(int i) const { return events_[i]; }
  const std::vector<Event>& events() const { return events_; }
  void set(int i, const Event& e);
  // Rebuilds the heap from events, as after loading a checkpoint.
  void rebuild(std::vector<Event> events);

 private:
  // The heap holds the times beside the indices: comparisons stay in its own cache lines.
  struct Slot {
    double time;
    std::int32_t particle;
  };
  static bool before(const Slot& a, const Slot& b) {
    return a.time < b.time || (a.time == b.time && a.particle < b.particle);
  }
  void sift_up(int pos, Slot s);
  void sift_down(int pos, Slot s);
  void place(int pos, const Slot& s) {
    heap_[pos] = s;
    where_[s.particle] = pos;
  }
  std::vector<Event> events_;
  std::vector<Slot> heap_;
  std::vector<std::int32_t> where_;
};

}  // namespace granular
