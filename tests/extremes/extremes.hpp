#pragma once
// The extremes matrix: a scene at the edge of its parameters, made the way
// `initialise` makes it, run by the engine for a fixed number of collisions
// in blocks, with the invariants checked after every block: no NaN, no
// overlap beyond 1e-9 sigma, no grain outside the cell. Each case leaves one
// row of docs/STABILITY.md (assembled by stability_table.cpp after the label).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "granular/engine.hpp"
#include "granular/h5.hpp"
#include "granular/packing.hpp"
#include "granular/rules.hpp"
#include "granular/scene.hpp"
#include "granular/thermal.hpp"

namespace granular::extremes {

inline constexpr double kOverlapLimit = 1e-9;  // sigma

inline std::string short_number(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

// A scene for the matrix: periodic unit box of `n` grains at `phi`, thermal
// speed 1, or the reduced Couette cell of the CI scenes with walls at +-U.
inline nlohmann::json periodic(int n, double phi, double e = 1.0) {
  return {{"name", "periodic"},
          {"seed", 11},
          {"geometry", {{"kind", "periodic"}, {"box", {1.0, 1.0, 1.0}}}},
          {"grains", {{"count", n}, {"solid_fraction", phi}}},
          {"collision", {{"restitution", e}}},
          {"initialise", {{"temperature", 1.0}}}};
}
inline nlohmann::json couette(int n, double phi, double speed = 0.994, double e = 0.93) {
  return {{"name", "couette"},
          {"seed", 11},
          {"geometry",
           {{"kind", "couette"},
            {"box", {0.5, 0.5, 0.497}},
            {"walls", {{"lattice", {10, 10}}, {"jitter", 0.1}, {"speed", speed}}}}},
          {"grains", {{"count", n}, {"solid_fraction", phi}}},
          {"collision", {{"restitution", e}}},
          {"initialise", {{"temperature", 1e-4}}}};
}

struct Invariants {
  bool finite = true;
  double overlap = 0;  // largest, over sigma
  double outside = 0;  // farthest a grain centre is outside its allowed region, over sigma
};

inline Invariants check(const World& w, double sigma, double T) {
  Invariants out;
  const State& s = w.state;
  const Geometry& g = w.geometry;
  for (int i = 0; i < s.grains; ++i) {
    const Vec3 r = s.position_at(i, T);
    if (!r.allFinite() || !s.v.col(i).allFinite() || (s.has_spin() && !s.w.col(i).allFinite())) out.finite = false;
    for (int d = 0; d < 3; ++d) {
      // Between walls: strictly between the backstops. Along a periodic side
      // the engine wraps a grain when it renews its neighbourhood, so it may
      // be past the side by less than its neighbourhood's reach (under sigma).
      const bool walled = d == 2 && g.planes;
      const double slack = walled ? 0.0 : sigma;
      const double lo = (walled ? g.z_min : 0.0) - slack, hi = (walled ? g.z_max : g.box[d]) + slack;
      out.outside = std::max({out.outside, (lo - r[d]) / sigma, (r[d] - hi) / sigma});
    }
  }
  if (out.finite) out.overlap = largest_overlap(w, sigma, T);
  return out;
}

// The last frame of a run.h5 (grains and walls), checked like a world in memory.
inline Invariants final_state_invariants(const Scene& scene, const std::filesystem::path& run) {
  World w = make_world(scene);
  const h5::File f = h5::File::open(run.string());
  h5::Dims dims;
  const auto r = h5::read<double>(f, "/particles/grains/position/value", &dims);
  const std::size_t last = (dims[0] - 1) * dims[1] * 3;
  State& s = w.state;
  std::copy(r.begin() + static_cast<long>(last), r.end(), s.r.data());
  if (s.walls() > 0) {
    const auto rw = h5::read<double>(f, "/particles/walls/position/value");
    std::copy(rw.begin(), rw.end(), s.r.data() + 3 * s.grains);
  }
  s.t.setZero();
  return check(w, scene.diameter, 0.0);
}

// Translational plus rotational kinetic energy per unit mass.
inline double kinetic_energy(const State& s) {
  double ke = 0.5 * s.v.leftCols(s.grains).squaredNorm();
  if (s.has_spin()) ke += 0.5 * kSolidSphereQ * 0.25 * s.diameter * s.diameter * s.w.leftCols(s.grains).squaredNorm();
  return ke;
}

struct Result {
  std::uint64_t collisions = 0;
  double worst_overlap = 0, worst_outside = -1e300;
  bool finite = true;
  double energy_drift = 0;  // (E_end - E_0) / E_0; 0 when E_0 = 0
  double energy_rise = 0;  // largest (E_block - E_previous) / E_0: dissipation never adds energy
  double end_time = 0;
  bool ended = false;  // reached the collision target (or the scene's end time)
};

// What `initialise` does, in the test's process.
inline World initial_world(const Scene& scene) {
  World w = make_world(scene);
  compress(scene, w);
  thermalise(scene, w);
  return w;
}

// Runs `collisions` collisions in `blocks`, checking the invariants after each.
// The event budget (collisions x 1e4 + 1e7) makes the run end whatever happens.
inline Result run_checked(const Scene& scene, World& w, std::uint64_t collisions, int blocks = 10) {
  return with_rule(scene, [&](auto rule) {
    using Rule = decltype(rule);
    Engine<Rule> engine(w.geometry, w.state, rule, scene.collision.tc);
    engine.start(0.0);
    Result r;
    const double E0 = kinetic_energy(w.state);
    double previous = E0;
    std::uint64_t budget = 10000 * collisions + 10000000;
    for (int b = 1; b <= blocks; ++b) {
      const std::uint64_t target = collisions * b / blocks;
      StopReason why = StopReason::Budget;
      while (budget > 0) {
        const std::uint64_t events = std::min<std::uint64_t>(budget, 1 << 20);
        budget -= events;
        why = engine.run(scene.end_time, target, events);
        if (why != StopReason::Budget) break;
      }
      const Invariants inv = check(w, scene.diameter, engine.now());
      r.finite = r.finite && inv.finite;
      r.worst_overlap = std::max(r.worst_overlap, inv.overlap);
      r.worst_outside = std::max(r.worst_outside, inv.outside);
      const double E = kinetic_energy(w.state);
      if (E0 > 0) r.energy_rise = std::max(r.energy_rise, (E - previous) / E0);
      previous = E;
      r.collisions = engine.stats.collisions;
      r.end_time = engine.now();
      r.ended = why != StopReason::Budget;
      if (why != StopReason::Collisions) break;
    }
    r.energy_drift = E0 > 0 ? (kinetic_energy(w.state) - E0) / E0 : 0.0;
    return r;
  });
}

// The invariants every case must keep.
inline void expect_invariants(const Result& r) {
  EXPECT_TRUE(r.finite) << "NaN or infinity in a position, velocity or spin";
  EXPECT_LT(r.worst_overlap, kOverlapLimit) << "overlap over sigma";
  EXPECT_LT(r.worst_outside, kOverlapLimit) << "a grain centre outside the cell, over sigma";
  EXPECT_TRUE(r.ended) << "the run did not reach its end within its event budget";
}

// One row of docs/STABILITY.md, written when the test ends, failed or not.
class Row {
 public:
  explicit Row(std::string scene) : scene_(std::move(scene)), parts_(result()->total_part_count()) {}
  Row(const Row&) = delete;
  Row& operator=(const Row&) = delete;
  void set(const Result& r, std::string outcome, std::string grains = "") {
    collisions_ = std::to_string(r.collisions);
    overlap_ = short_number(r.worst_overlap);
    drift_ = std::isnan(r.energy_drift) ? "-" : short_number(r.energy_drift);
    outcome_ = std::move(outcome);
    if (!grains.empty()) grains_ = std::move(grains);
  }
  void set_outcome(std::string outcome) { outcome_ = std::move(outcome); }
  void set_grains(int n) { grains_ = std::to_string(n); }
  ~Row() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::string id = std::string(info->test_suite_name()) + "." + info->name();
    std::string file = id + "." + scene_;
    for (char& c : file)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.') c = '_';
    bool failed = false;  // a failure since this row began, not earlier in the same test
    for (int k = parts_; k < result()->total_part_count(); ++k)
      failed = failed || result()->GetTestPartResult(k).failed();
    std::filesystem::path dir = std::filesystem::path(GRANULAR_BIN_DIR) / ".." / "stability-rows";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / (file + ".md")) << "| " << scene_ << " | " << grains_ << " | " << collisions_ << " | "
                                        << overlap_ << " | " << drift_ << " | " << (failed ? "**FAILED**: " : "")
                                        << outcome_ << " | `" << id << "` |\n";
  }

 private:
  static const ::testing::TestResult* result() {
    return ::testing::UnitTest::GetInstance()->current_test_info()->result();
  }
  std::string scene_;
  int parts_;
  std::string grains_ = "-", collisions_ = "-", overlap_ = "-", drift_ = "-", outcome_ = "-";
};

}  // namespace granular::extremes
