// The event queue against the order it must keep (event_queue.hpp): the
// minimum by (time, particle index), checked after every update of long
// random sequences against a std::set of (time, index).
#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "granular/event_queue.hpp"
#include "granular/prediction.hpp"

using namespace granular;

namespace {

class Reference {
 public:
  void reset(int n) {
    order_.clear();
    time_.assign(static_cast<std::size_t>(n), kNever);
    for (int i = 0; i < n; ++i) order_.insert({kNever, i});
  }
  void set(int i, double t) {
    order_.erase({time_[i], i});
    time_[i] = t;
    order_.insert({t, i});
  }
  std::pair<double, int> top() const { return *order_.begin(); }

 private:
  std::set<std::pair<double, int>> order_;
  std::vector<double> time_;
};

// Times as the engine makes them: now plus a short wait, with ties (a
// coarse grid), waits of zero, far renewals and kNever mixed in.
double next_time(std::mt19937_64& rng, double now, double mean) {
  std::uniform_real_distribution<double> u(0, 1);
  const double p = u(rng);
  if (p < 0.08) return kNever;
  if (p < 0.12) return now;  // overlapping: at once
  if (p < 0.16) return now + 1e3 * mean * u(rng);  // far beyond any window
  if (p < 0.30) return now + std::floor(8 * u(rng)) * mean;  // ties on a grid
  if (p < 0.33) return now - mean * u(rng);  // before now: must still work
  return now + std::exponential_distribution<double>(1 / mean)(rng);
}

void expect_same(const EventQueue& q, const Reference& ref, int step) {
  const auto [t, i] = ref.top();
  const int got = q.top();
  ASSERT_EQ(got, i) << "step " << step;
  ASSERT_EQ(q.event(got).time, t) << "step " << step;
}

void drive(int n, int steps, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  EventQueue q;
  Reference ref;
  q.reset(n);
  ref.reset(n);
  expect_same(q, ref, -1);  // all kNever: particle 0 at kNever
  // Start as the engine does: every particle predicted once, then the loop.
  const double mean = 1.0 / n;
  for (int i = 0; i < n; ++i) {
    const double t = next_time(rng, 0.0, 1.0);
    q.set(i, Event{t, -1, 0, EventKind::Pair});
    ref.set(i, t);
  }
  for (int step = 0; step < steps; ++step) {
    expect_same(q, ref, step);
    const auto [now_raw, top] = ref.top();
    const double now = now_raw < kNever ? now_raw : 0.0;
    const double p = u(rng);
    if (p < 0.001) {  // a checkpoint's reload
      q.rebuild(std::vector<Event>(q.events().begin(), q.events().end()));
      continue;
    }
    if (p < 0.002) {  // everything kNever for a moment, then back
      for (int i = 0; i < n; ++i) {
        q.set(i, Event{});
        ref.set(i, kNever);
      }
      expect_same(q, ref, step);
      for (int i = 0; i < n; ++i) {
        const double t = next_time(rng, now, 1.0);
        q.set(i, Event{t, -1, 0, EventKind::Pair});
        ref.set(i, t);
      }
      continue;
    }
    // The top's next event, and one to three others' (partners, stale).
    const int others = 1 + static_cast<int>(3 * u(rng));
    for (int k = 0; k <= others; ++k) {
      const int i = k == 0 ? top : static_cast<int>(n * u(rng)) % n;
      const double t = next_time(rng, now, mean * n * (p < 0.5 ? 1.0 : 0.1));
      q.set(i, Event{t, -1, 0, EventKind::Pair});
      ref.set(i, t);
    }
  }
}

TEST(EventQueue, MatchesOrderedSetSmall) { drive(5, 200000, 1); }
TEST(EventQueue, MatchesOrderedSetMedium) { drive(300, 300000, 2); }
TEST(EventQueue, MatchesOrderedSetLarge) { drive(4000, 300000, 3); }

TEST(EventQueue, EmptyAndSingle) {
  EventQueue q;
  q.reset(1);
  EXPECT_EQ(q.top(), 0);
  EXPECT_EQ(q.event(0).time, kNever);
  q.set(0, Event{2.5, -1, 0, EventKind::Pair});
  EXPECT_EQ(q.top(), 0);
  EXPECT_EQ(q.event(q.top()).time, 2.5);
  q.set(0, Event{});
  EXPECT_EQ(q.event(q.top()).time, kNever);
}

TEST(EventQueue, TiesGoToTheLowerIndex) {
  EventQueue q;
  q.reset(10);
  for (int i = 9; i >= 0; --i) q.set(i, Event{1.0, -1, 0, EventKind::Pair});
  for (int i = 0; i < 10; ++i) {
    ASSERT_EQ(q.top(), i);
    q.set(i, Event{});
  }
  EXPECT_EQ(q.event(q.top()).time, kNever);
  EXPECT_EQ(q.top(), 0);
}

}  // namespace
