#pragma once
// The event loop: one earliest event per particle in a heap, invalidated by
// per-particle counters, never by searching the queue. A template over the
// collision rule, so a smooth scene runs without a single spin operation.
#include <optional>

#include "granular/cells.hpp"
#include "granular/collision_log.hpp"
#include "granular/collision_rules.hpp"
#include "granular/event_queue.hpp"
#include "granular/geometry.hpp"
#include "granular/prediction.hpp"

namespace granular {

struct EngineStats {
  std::uint64_t events = 0, cell_crossings = 0, stale = 0;
};

enum class StopReason { Time, Collisions, Budget };

template <class Rule>
class Engine {
 public:
  Engine(const Geometry& geometry, State& state, Rule rule, std::optional<double> tc = std::nullopt);

  // Moves every particle to time T, fills the cells and predicts every event.
  void start(double T);
  // Compression: contact distance `sigma` at the current time, growing at `rate`.
  void set_growth(double sigma, double rate);
  // Processes events up to time `until` (then now() == until), or until the
  // collision count reaches `max_collisions`, or `max_events` were processed.
  StopReason run(double until, std::uint64_t max_collisions, std::uint64_t max_events);
  // Scales grain velocities (and spins) by `factor` at the current time.
  void rescale(double factor);

  double now() const { return now_; }
  double contact_distance() const { return sigma_ + growth_ * (now_ - sigma_time_); }
  const Geometry& geometry() const { return geometry_; }
  const State& state() const { return state_; }
  const CellGrid& cells() const { return cells_; }
  const EventQueue& queue() const { return queue_; }
  const Rule& rule() const { return rule_; }
  // Checkpoints restore these exactly.
  void restore(double now, CellGrid cells, std::vector<Event> events) {
    now_ = now;
    cells_ = std::move(cells);
    queue_.rebuild(std::move(events));
  }

  CollisionLog log;
  EngineStats stats;

 private:
  void sync(int i) {
    state_.r.col(i) += state_.v.col(i) * (now_ - state_.t[i]);
    state_.t[i] = now_;
  }
  void predict(int i);
  void process(int i, const Event& e);
  void cross(int i, int code);
  void collide(int a, int b);
  void hit_plane(int a, int side);
  void note_collision(int a) {
    if (log.record_free_times && state_.last_collision[a] > -kNever)
      log.free_times.add(now_ - state_.last_collision[a]);
    state_.last_collision[a] = now_;
    ++state_.counter[a];
  }
  bool tc_elastic(int a) const { return tc_ && now_ - state_.last_collision[a] < *tc_; }

  Geometry geometry_;
  State& state_;
  Rule rule_;
  std::optional<double> tc_;
  CellGrid cells_;
  EventQueue queue_;
  double now_ = 0;
  double sigma_ = 0, sigma_time_ = 0, growth_ = 0;
};

// Cells cover the box; along a walled z they reach half a diameter beyond
// each wall plane, so the wall hemispheres (centres in the planes) are inside.
CellGrid make_cells(const Geometry& g, double diameter, int particles);

template <class Rule>
Engine<Rule>::Engine(const Geometry& geometry, State& state, Rule rule, std::optional<double> tc)
    : geometry_(geometry), state_(state), rule_(rule), tc_(tc), sigma_(state.diameter) {
  cells_ = make_cells(geometry_, state_.diameter, state_.size());
  queue_.reset(state_.size());
}

template <class Rule>
void Engine<Rule>::set_growth(double sigma, double rate) {
  sigma_ = sigma;
  sigma_time_ = now_;
  growth_ = rate;
}

template <class Rule>
void Engine<Rule>::start(double T) {
  now_ = T;
  sigma_time_ = T;
  for (int i = 0; i < state_.size(); ++i) {
    sync(i);
    if (cells_.cell_of(i) >= 0) cells_.remove(i);
  }
  for (int i = 0; i < state_.size(); ++i) cells_.insert(i, cells_.locate(state_.r.col(i)));
  for (int i = 0; i < state_.size(); ++i) predict(i);
}

template <class Rule>
void Engine<Rule>::rescale(double factor) {
  for (int i = 0; i < state_.size(); ++i) sync(i);  // predict() reads positions at now()
  for (int i = 0; i < state_.grains; ++i) {
    state_.v.col(i) *= factor;
    if constexpr (Rule::has_spin) state_.w.col(i) *= factor;
    ++state_.counter[i];
  }
  for (int i = 0; i < state_.size(); ++i) predict(i);
}

// Particle i must be at now() (synced); its partners are moved on the fly.
template <class Rule>
void Engine<Rule>::predict(int i) {
  const Vec3 ri = state_.r.col(i), vi = state_.v.col(i);
  const bool wall_i = state_.is_wall(i);
  Event best;
  const int c = cells_.cell_of(i);
  const auto k = cells_.coords(c);
  for (int d = 0; d < 3; ++d) {
    bool up = false;
    const double t = exit_time(ri[d], vi[d], cells_.lower(d, k[d]), cells_.upper(d, k[d]), up);
    if (!geometry_.periodic[d] && (up ? k[d] + 1 == cells_.count(d) : k[d] == 0)) continue;
    if (now_ + t < best.time) best = Event{now_ + t, 2 * d + (up ? 1 : 0), 0, EventKind::Cell};
  }
  if (geometry_.planes && !wall_i) {
    const double vz = vi.z();
    if (vz < 0) {
      const double t = now_ + std::max(0.0, (ri.z() - geometry_.z_min) / -vz);
      if (t < best.time) best = Event{t, 0, 0, EventKind::Plane};
    } else if (vz > 0) {
      const double t = now_ + std::max(0.0, (geometry_.z_max - ri.z()) / vz);
      if (t < best.time) best = Event{t, 1, 0, EventKind::Plane};
    }
  }
  const double sigma = contact_distance();
  cells_.for_neighbours(c, [&](int j, const Vec3& shift) {
    if (j == i || (wall_i && state_.is_wall(j))) return;
    const Vec3 dv = vi - state_.v.col(j);
    const Vec3 dr = ri - state_.r.col(j) - state_.v.col(j) * (now_ - state_.t[j]) - shift;
    if (growth_ == 0 && dr.dot(dv) >= 0) return;  // receding: half of all candidates
    const double t = now_ + pair_time(dr, dv, sigma, growth_);
    if (t < best.time) best = Event{t, j, state_.counter[j], EventKind::Pair};
  });
  queue_.set(i, best);
}

template <class Rule>
StopReason Engine<Rule>::run(double until, std::uint64_t max_collisions, std::uint64_t max_events) {
  for (std::uint64_t n = 0; n < max_events; ++n) {
    if (log.collisions() >= max_collisions) return StopReason::Collisions;
    const int i = queue_.top();
    const Event e = queue_.event(i);
    if (!(e.time <= until)) {
      if (until < kNever) now_ = until;
      return StopReason::Time;
    }
    now_ = e.time;
    ++stats.events;
    process(i, e);
  }
  return StopReason::Budget;
}

template <class Rule>
void Engine<Rule>::process(int i, const Event& e) {
  switch (e.kind) {
    case EventKind::Pair: {
      const int j = e.partner;
      if (state_.counter[j] != e.partner_counter) {  // the partner moved on: look again
        ++stats.stale;
        sync(i);
        predict(i);
        return;
      }
      sync(i);
      sync(j);
      if (state_.is_wall(i)) {
        collide(j, i);
        predict(j);
        predict(i);
      } else {
        collide(i, j);
        predict(i);
        if (!state_.is_wall(j)) predict(j);  // a wall's own event with i is stale now, found lazily
      }
      return;
    }
    case EventKind::Cell:
      ++stats.cell_crossings;
      cross(i, e.partner);
      return;
    case EventKind::Plane:
      sync(i);
      hit_plane(i, e.partner);
      predict(i);
      return;
    case EventKind::None:
      return;
  }
}

template <class Rule>
void Engine<Rule>::cross(int i, int code) {
  sync(i);
  const int d = code / 2;
  auto k = cells_.coords(cells_.cell_of(i));
  if (code & 1) {
    if (++k[d] == cells_.count(d)) {
      k[d] = 0;
      state_.r(d, i) -= geometry_.box[d];
      ++state_.image(d, i);
    }
  } else if (--k[d] < 0) {
    k[d] = cells_.count(d) - 1;
    state_.r(d, i) += geometry_.box[d];
    --state_.image(d, i);
  }
  cells_.move(i, cells_.index(k[0], k[1], k[2]));
  predict(i);
}

template <class Rule>
void Engine<Rule>::collide(int a, int b) {
  const bool wall = state_.is_wall(b);
  const Vec3 dr = geometry_.minimum_image(state_.r.col(a) - state_.r.col(b));
  const Vec3 n = dr.normalized();
  Vec3 g = state_.v.col(a) - state_.v.col(b);
  if constexpr (Rule::has_spin) {
    const Vec3 spins = wall ? Vec3(state_.w.col(a)) : Vec3(state_.w.col(a) + state_.w.col(b));
    g -= 0.5 * state_.diameter * spins.cross(n);
  }
  const bool elastic = tc_elastic(a) || (!wall && tc_elastic(b));
  const Vec3 dp = rule_.impulse(n, g, wall ? 1.0 : 0.5, growth_, elastic);
  state_.v.col(a) += dp;
  if (!wall) state_.v.col(b) -= dp;
  if constexpr (Rule::has_spin) {
    const Vec3 dw = spin_change(n, dp, state_.diameter);
    state_.w.col(a) += dw;
    if (!wall) state_.w.col(b) += dw;
  }
  note_collision(a);
  if (wall) {
    ++log.grain_wall;
    log.wall_momentum[state_.r(2, b) > 0.5 * geometry_.box.z() ? 1 : 0] += dp;
  } else {
    ++log.grain_grain;
    log.virial += dr.dot(dp);
    note_collision(b);
  }
}

template <class Rule>
void Engine<Rule>::hit_plane(int a, int side) {
  const Vec3 n = side == 0 ? Vec3::UnitZ() : Vec3(-Vec3::UnitZ());
  Vec3 g = state_.v.col(a) - geometry_.wall_velocity[side];
  if constexpr (Rule::has_spin) g -= 0.5 * state_.diameter * Vec3(state_.w.col(a)).cross(n);
  const Vec3 dp = rule_.impulse(n, g, 1.0, 0.0, tc_elastic(a));
  state_.v.col(a) += dp;
  if constexpr (Rule::has_spin) state_.w.col(a) += spin_change(n, dp, state_.diameter);
  note_collision(a);
  ++log.grain_plane;
  log.wall_momentum[side] += dp;
}

}  // namespace granular
