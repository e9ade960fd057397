#pragma once
// One pending event per particle in an indexed binary heap: O(log N) update,
// O(1) look at the earliest. Ties are broken by particle index so that the
// order of events never depends on the heap's layout (bit-identical resume).
#include <cstdint>
#include <limits>
#include <vector>

namespace granular {

enum class EventKind : std::uint8_t { None, Pair, Cell, Plane };

struct Event {
  double time = std::numeric_limits<double>::infinity();
  std::int32_t partner = -1;         // Pair: the other particle; Cell: 2*dim + (up ? 1 : 0); Plane: 0 bottom, 1 top
  std::uint32_t partner_counter = 0; // partner's counter when predicted
  EventKind kind = EventKind::None;
};

class EventQueue {
 public:
  void reset(int particles);
  int top() const { return heap_[0]; }
  const Event& event(int i) const { return events_[i]; }
  const std::vector<Event>& events() const { return events_; }
  void set(int i, const Event& e);
  // Rebuilds the heap from events, as after loading a checkpoint.
  void rebuild(std::vector<Event> events);

 private:
  bool before(int a, int b) const {
    const double ta = events_[a].time, tb = events_[b].time;
    return ta < tb || (ta == tb && a < b);
  }
  void sift_up(int pos);
  void sift_down(int pos);
  void place(int pos, int i) {
    heap_[pos] = i;
    where_[i] = pos;
  }
  std::vector<Event> events_;
  std::vector<std::int32_t> heap_, where_;
};

}  // namespace granular
