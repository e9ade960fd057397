#pragma once
// The look-ahead's settings: how far ahead of the event being processed the
// engine asks for records, and from how many particles it does
// (engine_look_ahead.hpp walks the calendar).

namespace granular {

// The look-ahead (docs/PERFORMANCE.md, "Look-ahead"): while an event is
// processed, the records of the next ones are asked for, so that their
// cache misses overlap instead of coming one after another. Distances are
// in the calendar's buckets past the one being processed (about two events
// a bucket): at `open` a bucket's particles are found and their own
// records asked for; at `partners` their events and lists are read, and the
// partner's records and the list's flight records asked for; at `far` the
// partner's list's flight records. It reads and changes nothing the run
// depends on: with it or without, a run is the same to the bit.
struct LookAhead {
  int open = 0, partners = 0, far = 0;  // open 0: off
  bool on() const { return open > 0; }
};
// Where it pays: from this many particles (below, the engine's arrays, some
// 300 bytes a particle, sit mostly in cache, and the look-ahead's own work
// costs more than it saves: 0.91 of the rate at 8000, 1.0 at 48000, 1.06 at
// 64000, 1.85 at 256000).
constexpr int kLookAheadFrom = 48000;
constexpr LookAhead kLookAhead{6, 3, 1};
inline LookAhead default_look_ahead(int particles) { return particles >= kLookAheadFrom ? kLookAhead : LookAhead{}; }

}  // namespace granular
