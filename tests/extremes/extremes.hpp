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
#include <cstdint>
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

// The gas of the restitution and friction cases: its grains and solid
// fraction, the collisions an elastic case runs, and an inelastic one's: a
// cooling gas is at 1e-10 of its energy long before this; beyond, its
// collective flow makes collisions rare among the events.
inline constexpr int kGasGrains = 500;
inline constexpr double kGasPhi = 0.4;
inline constexpr std::uint64_t kGasCollisions = 300000;
inline constexpr std::uint64_t kGasCooling = 100000;

inline std::string short_number(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

// A scene for the matrix: periodic unit box of `n` grains at `phi`, thermal
// speed 1, or the reduced Couette cell of the CI scenes with walls at +-U.
nlohmann::json periodic(int n, double phi, double e = 1.0);
nlohmann::json couette(int n, double phi, double speed = 0.994, double e = 0.93);

struct Invariants {
  bool finite = true;
  double overlap = 0;  // largest, over sigma
  double outside = 0;  // farthest a grain centre is outside its allowed region, over sigma
};

Invariants check(const World& w, double sigma, double T);

// The last frame of a run.h5 (grains and walls), checked like a world in memory.
Invariants final_state_invariants(const Scene& scene, const std::filesystem::path& run);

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
World initial_world(const Scene& scene);

// Runs `collisions` collisions in `blocks`, checking the invariants after each.
// The event budget (collisions x 1e4 + 1e7) makes the run end whatever happens.
Result run_checked(const Scene& scene, World& w, std::uint64_t collisions, int blocks = 10);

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
  ~Row();

 private:
  static const ::testing::TestResult* result();
  std::string scene_;
  int parts_;
  std::string grains_ = "-", collisions_ = "-", overlap_ = "-", drift_ = "-", outcome_ = "-";
};

}  // namespace granular::extremes
