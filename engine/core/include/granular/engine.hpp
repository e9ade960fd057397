#pragma once
// The event loop: one earliest event per particle in a queue, invalidated by
// per-particle counters, never by searching the queue. A template over the
// collision rule, so a smooth scene runs without a single spin operation,
// over the observers (observers.hpp), so a scene pays only for the
// measurements it asks for, and over the images (images.hpp), FixedImages or
// Lees-Edwards' SlidingImages: the loop asks them where a partner's image is,
// which image of a pair is the nearest, how a particle wraps and when an
// epoch of the lists across the boundary ends, never which boundary it is.
// Partners come from neighbourhood lists (neighbourhoods.hpp); the cells are
// only used to rebuild a particle's list when it leaves its neighbourhood.
// During run() the engine works on its own copy of positions, times,
// velocities and counters, one cache line a particle, and writes the state
// back when run() returns: between calls, state() is the truth.
//
// Where a particle is stored is the engine's own business: every few
// events per particle it stores them again along a Morton curve of their
// cells (reorder()), so particles near in space are near in memory. Ties
// between equal times go to the lower grain id, never to a storage index,
// so the storage order changes no result; everything the engine shows
// (state(), events(), neighbourhoods(), the observers' contacts) is by id.
#include <array>
#include <cmath>
#include <optional>

#include "granular/cells.hpp"
#include "granular/collision_rules.hpp"
#include "granular/event_queue.hpp"
#include "granular/geometry.hpp"
#include "granular/images.hpp"
#include "granular/look_ahead.hpp"
#include "granular/neighbourhoods.hpp"
#include "granular/observers.hpp"
#include "granular/permute.hpp"
#include "granular/prediction.hpp"

namespace granular {

struct EngineStats {
  std::uint64_t events = 0, neighbourhood_updates = 0, stale = 0, collisions = 0;
  // What a checkpoint keeps, as an observer's fields (observers.hpp).
  template <class Self, class F>
  static void fields(Self& self, F&& f) {
    f("events", self.events);
    f("neighbourhood_updates", self.neighbourhood_updates);
    f("stale", self.stale);
    f("collisions", self.collisions);
  }
};

struct EngineBytes {
  std::size_t cells = 0, neighbourhoods = 0, queue = 0, flights = 0, scratch = 0;
  std::size_t total() const { return cells + neighbourhoods + queue + flights + scratch; }
};

enum class StopReason { Time, Collisions, Budget };

// Events per particle between two reorderings of the storage.
constexpr std::uint64_t kReorderEvents = 16;

template <class Rule, class Observers = ObserverSet<>, class Images = FixedImages>
class Engine {
 public:
  Engine(const Geometry& geometry, State& state, Rule rule, std::optional<double> tc = std::nullopt,
         double skin = kDefaultSkin, Observers observers = Observers());

  // Moves every particle to time T, builds the neighbourhoods and predicts every event.
  void start(double T);
  // Compression: contact distance `sigma` at the current time, growing at `rate`.
  void set_growth(double sigma, double rate);
  // Processes events up to time `until` (then now() == until), or until the
  // collision count reaches `max_collisions`, or `max_events` were processed.
  StopReason run(double until, std::uint64_t max_collisions, std::uint64_t max_events) {
    const StopReason reason = process_events(until, max_collisions, max_events);
    store();
    return reason;
  }
  // Scales grain velocities (and spins) by `factor` at the current time.
  void rescale(double factor);

  double now() const { return now_; }
  double contact_distance() const { return sigma_ + growth_ * (now_ - sigma_time_); }
  const Geometry& geometry() const { return geometry_; }
  const State& state() const { return state_; }
  // By grain id, as a checkpoint stores them (copies: not for the event loop).
  Neighbourhoods neighbourhoods() const;
  std::vector<Event> events() const;
  double next_time() const { return queue_.event(queue_.top()).time; }
  const Rule& rule() const { return rule_; }
  // Memory of the engine's own arrays (cells, lists, queue, flight records), by part and in all.
  EngineBytes bytes_by_part() const {
    return {cells_.bytes(), near_.bytes(), queue_.bytes(), sizeof(Flight) * flight_.size(),
            sizeof(std::int32_t) * (found_.capacity() + boundary_.capacity() + curve_.capacity())};
  }
  std::size_t bytes() const { return bytes_by_part().total(); }
  // Storage is renewed every `events_per_particle` x particles events (0: never, in id order);
  // before start() or restore().
  void set_reorder_period(std::uint64_t events_per_particle) { reorder_every_ = events_per_particle; }
  // The look-ahead's distances (default_look_ahead of the particles unless set; LookAhead{}: off).
  void set_look_ahead(LookAhead a) {
    ahead_ = a;
    ahead_window_ = ~0u;
  }
  LookAhead look_ahead() const { return ahead_; }
  // Checkpoints restore these exactly; the lists and cells follow from them.
  void restore(double now, const Eigen::Matrix3Xd& centre, const Eigen::VectorXd& reach, std::vector<Event> events,
               std::int64_t epoch = 0);
  // The images' current epoch (0 for fixed images), as a checkpoint stores it.
  std::int64_t epoch() const { return images_.epoch(); }

  Observers observers;
  EngineStats stats;

 private:
  // What an event reads and changes of a particle, in one cache line: the
  // state itself while run() goes on (state_ is written back at its end).
  struct alignas(64) Flight {
    Vec3 r;
    double t;
    Vec3 v;
    std::uint32_t counter;
  };
  void sync(int i) {
    Flight& f = flight_[i];
    f.r += f.v * (now_ - f.t);
    f.t = now_;
  }
  // The grain id of the particle stored at i: the queue's tie key.
  int id(int i) const { return queue_.key(i); }
  void load(int i) {
    const int k = id(i);
    flight_[i] = Flight{state_.r.col(k), state_.t[k], state_.v.col(k), state_.counter[k]};
  }
  void store() {
    for (int i = 0; i < state_.size(); ++i) {
      const Flight& f = flight_[i];
      const int k = id(i);
      state_.r.col(k) = f.r;
      state_.t[k] = f.t;
      state_.v.col(k) = f.v;
      state_.counter[k] = f.counter;
    }
  }
  // Stores the particles again, grains then walls, each along curve_.
  void reorder();
  // Rebuilds cells, lists and (if given) the queue from the neighbourhoods' spheres.
  void rebuild(std::vector<Event> events);
  StopReason process_events(double until, std::uint64_t max_collisions, std::uint64_t max_events);
  void predict(int i);
  void process(int i, const Event& e);
  // The look-ahead's step, once an event (after top(), before the event is processed).
  void fetch_ahead();
  // A particle's columns of the state that an event reads by id (spin, last collision); its id must be at hand.
  void fetch_by_id(int i) const {
    if constexpr (Rule::has_spin) __builtin_prefetch(&state_.w.coeffRef(0, id(i)));
    if (keeps_last_) __builtin_prefetch(&state_.last_collision.coeffRef(id(i)));
  }
  // i left its neighbourhood: a new one around where it is now.
  void renew(int i);
  void link_near(int i, bool all);
  void collide(int a, int b);
  void hit_plane(int a, int side);
  // The images' next epoch: the boundary layers' particles linked and predicted again.
  void next_epoch();
  // The time of a grain's last collision is kept only for a scene that reads it (TC, free
  // times): elsewhere it would be a cache line written at every collision for nothing.
  bool keeps_last_collision() const { return tc_.has_value() || Observers::reads_last_collision; }
  // After the observers saw the collision.
  void note_collision(int a) {
    if (keeps_last_) state_.last_collision[id(a)] = now_;
    ++flight_[a].counter;
  }
  bool tc_elastic(int a) const { return tc_ && now_ - state_.last_collision[id(a)] < *tc_; }

  Geometry geometry_;
  State& state_;
  Rule rule_;
  std::optional<double> tc_;
  double skin_;
  CellGrid cells_;
  Neighbourhoods near_;
  EventQueue queue_;
  ParticleArray<Flight> flight_;
  std::vector<std::int32_t> found_;  // link_near's candidates (list entries): at most the cells around hold
  std::vector<std::int32_t> boundary_;  // next_epoch's particles
  std::vector<std::int32_t> curve_;  // the cells in Morton order
  std::uint64_t reorder_every_ = kReorderEvents, next_reorder_ = 0;
  Images images_;
  double now_ = 0;
  bool keeps_last_ = true;  // keeps_last_collision(), fixed for one run()
  double sigma_ = 0, sigma_time_ = 0, growth_ = 0;
  // The look-ahead (fetch_ahead): particles found in the buckets ahead, in a ring, each with its
  // bucket; seen_ counts them, partners_done_ and far_done_ how many passed the two later stages.
  // kChains buckets are walked at once, one member each an event, each step reading a link asked
  // for an event before.
  struct Ahead {
    std::int32_t particle, bucket, cell;  // cell: where a Renew event's particle will be (stage two's guess)
  };
  static constexpr std::uint32_t kAheadRing = 64;
  static constexpr int kChains = 4;
  LookAhead ahead_;
  std::array<Ahead, kAheadRing> ring_{};
  std::uint32_t seen_ = 0, partners_done_ = 0, far_done_ = 0;
  std::array<std::int32_t, kChains> chain_{}, chain_bucket_{};
  std::int32_t opened_ = 0;  // the last bucket a chain took
  std::uint32_t ahead_window_ = ~0u;  // the queue's window the ring is of
};

template <class Rule, class Observers, class Images>
Engine<Rule, Observers, Images>::Engine(const Geometry& geometry, State& state, Rule rule, std::optional<double> tc,
                                        double skin, Observers observers)
    : observers(std::move(observers)),
      geometry_(geometry),
      state_(state),
      rule_(rule),
      tc_(tc),
      skin_(skin * state.diameter),
      // Two neighbourhoods that overlap are at most one diameter and a skin apart.
      cells_(make_cells(geometry_, state_.diameter, state_.diameter + skin_, state_.size())),
      images_(geometry_, cells_),
      sigma_(state.diameter),
      ahead_(default_look_ahead(state.size())) {
  images_.fit(cells_);
  near_.reset(state_.size());
  queue_.reset(state_.size());
  flight_.resize(static_cast<std::size_t>(state_.size()));
  curve_ = cells_.curve();
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::next_epoch() {
  now_ = images_.epoch_end();
  images_.next_epoch();
  images_.fit(cells_);
  boundary_.clear();
  for (const int z : Images::boundary_layers(cells_))
    for (int y = 0; y < cells_.count(1); ++y)
      for (int x = 0; x < cells_.count(0); ++x)
        for (const std::int32_t i : cells_.members(cells_.index(x, y, z))) boundary_.push_back(i);
  for (const int i : boundary_) {
    sync(i);
    near_.unlink(i);
    link_near(i, true);
  }
  for (const int i : boundary_) predict(i);
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::set_growth(double sigma, double rate) {
  sigma_ = sigma;
  sigma_time_ = now_;
  growth_ = rate;
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::start(double T) {
  queue_.reset(state_.size());  // stored by id until reorder() below
  now_ = T;
  sigma_time_ = T;
  images_.start(T);
  for (int i = 0; i < state_.size(); ++i) {
    state_.r.col(i) = state_.position_at(i, T);  // the flight records are loaded from the state below
    state_.t[i] = T;
    images_.wrap(state_.r.col(i), state_.v.col(i), state_.image.col(i), T);
    near_.sphere[i] = Sphere{state_.r.col(i), 0.5 * (contact_distance() + skin_)};
  }
  for (int i = 0; i < state_.size(); ++i) load(i);
  rebuild({});
  for (int i = 0; i < state_.size(); ++i) predict(i);
  if (reorder_every_ > 0) reorder();
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::restore(double now, const Eigen::Matrix3Xd& centre, const Eigen::VectorXd& reach,
                                              std::vector<Event> events, std::int64_t epoch) {
  now_ = now;
  images_.restore(epoch, now);
  queue_.reset(state_.size());  // stored by id until reorder() below
  for (int i = 0; i < state_.size(); ++i) load(i);
  for (int i = 0; i < state_.size(); ++i) near_.sphere[i] = Sphere{centre.col(i), reach[i]};
  rebuild(std::move(events));
  if (reorder_every_ > 0) reorder();
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::reorder() {
  const int n = state_.size();
  std::vector<std::int32_t> order, to(static_cast<std::size_t>(n)), keys(static_cast<std::size_t>(n));
  order.reserve(static_cast<std::size_t>(n));
  for (const bool walls : {false, true})
    for (const std::int32_t c : curve_)
      for (const std::int32_t i : cells_.members(c))
        if (state_.is_wall(i) == walls) order.push_back(i);
  for (int k = 0; k < n; ++k) to[order[k]] = k;
  std::vector<Event> events(static_cast<std::size_t>(n));
  for (int k = 0; k < n; ++k) {
    keys[k] = id(order[k]);
    events[k] = queue_.event(order[k]);
    if (events[k].kind == EventKind::Pair) events[k].partner = to[events[k].partner];
  }
  permute_in_place(order, [&](std::size_t a, std::size_t b) { std::swap(flight_[a], flight_[b]); });
  near_.renumber(order, to);
  cells_.renumber(order, to);
  queue_.rebuild(std::move(events), std::move(keys));
  next_reorder_ = stats.events + reorder_every_ * static_cast<std::uint64_t>(n);
}

template <class Rule, class Observers, class Images>
Neighbourhoods Engine<Rule, Observers, Images>::neighbourhoods() const {
  std::vector<std::int32_t> order(flight_.size()), to(flight_.size());
  for (int i = 0; i < state_.size(); ++i) {
    order[id(i)] = i;
    to[i] = id(i);
  }
  Neighbourhoods near = near_;
  near.renumber(order, to);
  return near;
}

template <class Rule, class Observers, class Images>
std::vector<Event> Engine<Rule, Observers, Images>::events() const {
  std::vector<Event> events(flight_.size());
  for (int i = 0; i < state_.size(); ++i) {
    Event e = queue_.event(i);
    if (e.kind == EventKind::Pair) e.partner = id(e.partner);
    events[id(i)] = e;
  }
  return events;
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::rebuild(std::vector<Event> events) {
  cells_ = make_cells(geometry_, state_.diameter, state_.diameter + skin_, state_.size());
  images_.fit(cells_);
  near_.clear_lists();
  for (int i = 0; i < state_.size(); ++i) cells_.insert(i, cells_.locate(near_.sphere[i].centre));
  for (int i = 0; i < state_.size(); ++i) link_near(i, false);
  if (!events.empty()) queue_.rebuild(std::move(events));
}

// Links i with every particle whose neighbourhood overlaps its own; with
// `all` false only with those of higher index (building every list at once).
template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::link_near(int i, bool all) {
  std::array<CellGrid::Around, CellGrid::kMostAround> around;
  const int cells = cells_.around(cells_.cell_of(i), around);
  const std::size_t most = static_cast<std::size_t>(cells) * cells_.capacity();
  if (found_.size() < most) found_.resize(most);
  // Plain pointers and locals: the scan is a third of the run time, and the compiler cannot keep
  // members in registers across the stores to found_.
  const Sphere* sphere = near_.sphere.data();
  std::int32_t* const first = found_.data();
  std::int32_t* out = first;
  const double ri = sphere[i].reach;
  const int lowest = all ? 0 : i + 1, grains = state_.grains;
  const bool wall_i = state_.is_wall(i);
  for (int k = 0; k < cells; ++k) {
    const Vec3 c = sphere[i].centre - around[k].shift;
    const int image = around[k].image;
    const double slack = around[k].slack;
    for (const std::int32_t j : cells_.members(around[k].cell)) {
      const Sphere& n = sphere[j];
      double dx = c.x() - n.centre.x();
      const double dy = c.y() - n.centre.y(), dz = c.z() - n.centre.z();
      dx = Images::nearest_x(dx, slack);  // across a sliding side: the nearest over the epoch
      const double r = ri + n.reach;
      // A hair wider than the neighbourhoods, against round-off in the exit times. Noted without a
      // branch (about one candidate in six overlaps, at random), linked afterwards.
      *out = Near::pack(j, image);
      out += (dx * dx + dy * dy + dz * dz < r * r * (1 + 1e-9)) & (j != i) & (j >= lowest) & !(wall_i & (j >= grains));
    }
  }
  for (const std::int32_t* p = first; p < out; ++p) near_.link(i, Near::partner(*p), Near::image(*p));
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::renew(int i) {
  sync(i);
  Flight& f = flight_[i];
  if (images_.wrap(f.r, f.v, state_.image.col(id(i)), now_)) ++f.counter;
  near_.unlink(i);
  near_.sphere[i] = Sphere{f.r, 0.5 * (contact_distance() + skin_)};
  cells_.move(i, cells_.locate(f.r));
  link_near(i, true);
  predict(i);
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::rescale(double factor) {
  for (int i = 0; i < state_.size(); ++i) sync(i);  // predict() reads positions at now()
  for (int i = 0; i < state_.grains; ++i) {
    flight_[i].v *= factor;
    if constexpr (Rule::has_spin) state_.w.col(id(i)) *= factor;
    ++flight_[i].counter;
  }
  store();
  for (int i = 0; i < state_.size(); ++i) predict(i);
}

// Particle i must be at now() (synced); its partners are moved on the fly.
template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::predict(int i) {
  const Vec3 ri = flight_[i].r, vi = flight_[i].v;
  const double sigma = contact_distance();
  // Leaving the neighbourhood: |d + v t| + sigma(t) / 2 = reach.
  const Sphere& own = near_.sphere[i];
  Event best{now_ + exit_time(ri - own.centre, vi, own.reach - 0.5 * sigma, 0.5 * growth_), 0, 0, EventKind::Renew};
  if (geometry_.planes && !state_.is_wall(i) && vi.z() != 0) {
    // Selects rather than branches on the sign of vz, which is a coin toss.
    const bool down = vi.z() < 0;
    const double gap = down ? ri.z() - geometry_.z_min : geometry_.z_max - ri.z();
    const double t = now_ + std::max(0.0, gap / std::abs(vi.z()));
    if (t < best.time) best = Event{t, -1, 0, EventKind::Plane, down ? std::uint8_t{0} : std::uint8_t{1}};
  }
  const double sigma2 = sigma * sigma;
  for (const std::int32_t entry : near_.of(i)) {
    const int j = Near::partner(entry);
    const Flight& f = flight_[j];
    Vec3 dv = vi - f.v;
    Vec3 dr = ri - f.r - f.v * (now_ - f.t);
    images_.see(Near::image(entry), now_, dr, dv);
    double t;
    if (growth_ == 0) {  // pair_time without growth, with two early exits
      const double b = dr.dot(dv);
      const double C = dr.squaredNorm() - sigma2;
      // Receding (b >= 0, half of all candidates, at random), or t >= C / -2b cannot beat the best
      // (C + 2 b dt > 0): no root needed. Both in one comparison, for one well-predicted branch
      // (a `|` of the two comparisons compiles to two branches, the first a coin toss).
      if (std::max(b, C + 2 * b * (best.time - now_)) >= 0) continue;
      const double disc = b * b - dv.squaredNorm() * C;
      if (disc <= 0) continue;
      t = now_ + std::max(0.0, C / (-b + std::sqrt(disc)));
    } else {
      t = now_ + pair_time(dr, dv, sigma, growth_);
    }
    // Ties go to the lower index, so the order of a list never matters.
    // Field by field: a pair leaves `side` as it was, one store less on the hottest path.
    if (t < best.time || (t == best.time && best.kind == EventKind::Pair && id(j) < id(best.partner))) {
      best.time = t;
      best.partner = j;
      best.partner_counter = f.counter;
      best.kind = EventKind::Pair;
    }
  }
  queue_.set(i, best);
}

template <class Rule, class Observers, class Images>
StopReason Engine<Rule, Observers, Images>::process_events(double until, std::uint64_t max_collisions,
                                                           std::uint64_t max_events) {
  keeps_last_ = keeps_last_collision();
  for (std::uint64_t n = 0; n < max_events; ++n) {
    if (stats.collisions >= max_collisions) return StopReason::Collisions;
    if (reorder_every_ > 0 && stats.events >= next_reorder_) reorder();
    const int i = queue_.top();
    if (ahead_.on()) fetch_ahead();
    const Event e = queue_.event(i);
    if (images_.ends_before(std::min(e.time, until))) {
      next_epoch();
      continue;
    }
    if (!(e.time <= until) || e.time == kNever) {  // nothing left, or not before `until`
      if (until < kNever) now_ = until;
      return StopReason::Time;
    }
    now_ = e.time;
    ++stats.events;
    process(i, e);
  }
  return StopReason::Budget;
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::process(int i, const Event& e) {
  switch (e.kind) {
    case EventKind::Pair: {
      const int j = e.partner;
      if (flight_[j].counter != e.partner_counter) {  // the partner moved on: look again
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
    case EventKind::Renew:
      ++stats.neighbourhood_updates;
      renew(i);
      return;
    case EventKind::Plane:
      sync(i);
      hit_plane(i, e.side);
      predict(i);
      return;
    case EventKind::None: return;
  }
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::collide(int a, int b) {
  const bool wall = state_.is_wall(b);
  Flight &fa = flight_[a], &fb = flight_[b];
  Vec3 dr = fa.r - fb.r, g = fa.v - fb.v;  // g: the contact's relative velocity, spin to come
  images_.across(dr, g, now_);  // b's nearest image across a sliding side, and its velocity
  dr = geometry_.minimum_image(dr);
  const Vec3 n = dr.normalized();
  const int ia = id(a), ib = id(b);
  if constexpr (Rule::has_spin) {
    const Vec3 spins = wall ? Vec3(state_.w.col(ia)) : Vec3(state_.w.col(ia) + state_.w.col(ib));
    g -= 0.5 * state_.diameter * spins.cross(n);
  }
  const bool elastic = tc_elastic(a) || (!wall && tc_elastic(b));
  const Vec3 dp = rule_.impulse(n, g, wall ? 1.0 : 0.5, growth_, elastic);
  fa.v += dp;
  if (!wall) fb.v -= dp;
  if constexpr (Rule::has_spin) {
    const Vec3 dw = spin_change(n, dp, state_.diameter);
    state_.w.col(ia) += dw;
    if (!wall) state_.w.col(ib) += dw;
  }
  const Contact<Rule::has_spin> contact{now_, ia, ib, dr, n, g, dp, state_};
  if (wall) observers.on_wall(contact);
  else observers.on_pair(contact);
  ++stats.collisions;
  note_collision(a);
  if (!wall) note_collision(b);
}

template <class Rule, class Observers, class Images>
void Engine<Rule, Observers, Images>::hit_plane(int a, int side) {
  const Vec3 n = side == 0 ? Vec3::UnitZ() : Vec3(-Vec3::UnitZ());
  Flight& f = flight_[a];
  Vec3 g = f.v - geometry_.wall_velocity[side];
  const int ia = id(a);
  if constexpr (Rule::has_spin) g -= 0.5 * state_.diameter * Vec3(state_.w.col(ia)).cross(n);
  const Vec3 dp = rule_.impulse(n, g, 1.0, 0.0, tc_elastic(a));
  f.v += dp;
  if constexpr (Rule::has_spin) state_.w.col(ia) += spin_change(n, dp, state_.diameter);
  observers.on_plane(PlaneContact<Rule::has_spin>{{now_, ia, -1, Vec3::Zero(), n, g, dp, state_}, side});
  ++stats.collisions;
  note_collision(a);
}

}  // namespace granular

#include "granular/engine_look_ahead.hpp"  // Engine::fetch_ahead, the look-ahead's walk
