#pragma once
// What a run records on its way: time series sampled at run.sample (wall
// stresses as P*, kinetic energies, the compressibility factor of periodic
// and Lees-Edwards scenes, the dissipation of sheared ones, the pressure
// tensor and granular temperature under Lees-Edwards), the mean velocity
// profile, snapshots and the position trajectory.
// It reads the state at scheduled times and never changes it. The history
// goes into the output as it is taken (extendible datasets: frames at once,
// samples in blocks), so memory and checkpoints do not grow with the run.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "granular/free_times.hpp"
#include "granular/h5.hpp"
#include "granular/observers.hpp"
#include "granular/scene.hpp"
#include "granular/state.hpp"

namespace granular {

// What the run's observers hold, for the recorder: each null where the scene's set has none.
struct Observed {
  const Counts* counts = nullptr;
  const Virial* virial = nullptr;
  const VirialTensor* virial_tensor = nullptr;
  const Dissipation* dissipation = nullptr;
  const WallMomentum* walls = nullptr;
  const FreeTimes* free_times = nullptr;
};

template <class Set>
Observed observed(const Set& set) {
  Observed o;
  auto take = [&]<class O>(const O*& p) {
    if constexpr (Set::template has<O>) p = &set.template get<O>();
  };
  take(o.counts);
  take(o.virial);
  take(o.virial_tensor);
  take(o.dissipation);
  take(o.walls);
  take(o.free_times);
  return o;
}

class Recorder {
 public:
  explicit Recorder(const Scene& scene);

  // Where the history goes: a new run.h5 (its datasets made here), or the one
  // a checkpoint was taken of, cut back to what the checkpoint counted.
  void start_output(const h5::File& out);
  void resume_output(const h5::File& out);
  // The file name (no folder) of the output the loaded checkpoint was taken of.
  const std::string& output_name() const { return output_name_; }

  // The earliest pending scheduled time (kNever when nothing is left).
  double next_time() const;
  // Records everything due at T, which must be next_time().
  void observe(double T, const State& s, const Observed& o);
  // Writes the samples still in memory into the output (before a checkpoint).
  void flush();

  // Completes the output: the final state as the last snapshot, statistics.
  void finish(const State& s, const Observed& o, double T);
  // Exactly what is needed to go on after a checkpoint, with flush() done first.
  void save(const h5::File& f, const std::string& group) const;
  void load(const h5::File& f, const std::string& group);

  // In the output's time unit: t* in a sheared Couette cell, seconds otherwise.
  double time_value(double T) const { return T / scene_.seconds_per_t_star(); }

 private:
  void sample(double T, const State& s, const Observed& o);
  void trajectory_frame(double T, const State& s);
  void snapshot(double T, const State& s);
  // What is due next, counted from what was recorded.
  double next_sample() const { return (samples_ + 1) * scene_.sample_interval; }
  std::size_t next_snapshot() const { return snapshots_; }
  double next_frame() const { return frames_ * *scene_.trajectory_interval; }
  // The output's time series: each element's path, the series it holds, and the shape of one
  // sample's value (none: a number; the pressure tensor: 3 x 3).
  struct Observable {
    std::string path, series;
    h5::Dims frame;
  };
  std::vector<Observable> observables() const;

  const Scene& scene_;
  const h5::File* out_ = nullptr;
  std::string output_name_;
  // Samples not yet in the output; counts of all recorded so far.
  std::map<std::string, std::vector<double>> series_;
  std::uint64_t samples_ = 0, snapshots_ = 0, frames_ = 0;
  double last_snapshot_ = 0;  // time value of the last snapshot (NaN: none yet, set by the constructor)
  double last_time_ = 0, last_virial_ = 0, last_dissipated_ = 0;
  Eigen::Matrix3d last_virial_tensor_ = Eigen::Matrix3d::Zero();
  std::array<Vec3, 2> last_wall_{Vec3::Zero(), Vec3::Zero()};
  std::vector<double> profile_sum_, profile_count_;
};

}  // namespace granular
