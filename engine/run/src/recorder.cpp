#include "granular/recorder.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "granular/collision_rules.hpp"
#include "granular/error.hpp"
#include "granular/h5md_io.hpp"
#include "granular/prediction.hpp"
#include "granular/run_file.hpp"
#include "granular/thermal.hpp"

namespace granular {
namespace {

const char* const kSeries[] = {
    "time",          "P_top",       "P_bottom",    "tau_top", "tau_bottom",           "ke_translational",
    "ke_rotational", "temperature", "dissipation", "stress",  "granular_temperature", "Z"};

// Samples are written in blocks of this many (and before every checkpoint); a chunk holds as many.
constexpr std::size_t kSampleBlock = 4096;
constexpr hsize_t kTimeChunk = 1024;
// Trajectory chunks of whole frames, about this many bytes: HDF5 keeps a few
// hundred bytes a chunk in memory while the file grows and when it is sealed.
constexpr hsize_t kFrameChunkBytes = 1 << 20;

std::vector<double> columns(const Eigen::Matrix3Xd& m, int count) {
  return std::vector<double>(m.data(), m.data() + 3 * count);
}

// The observer a scene's recorder reads: the scene's set has it (scene_observers.hpp).
template <class O>
const O* need(const O* o) {
  if (!o) throw std::logic_error(std::string("the recorder needs the ") + O::name + " observer");
  return o;
}

// The snapshot elements of H5MD: {step, time, value}, value frames x N x 3 (the box: frames x 3 x 3).
const char* const kSnapshotElements[] = {"position", "velocity", "angular_velocity", "image", "box/edges"};

}  // namespace

Recorder::Recorder(const Scene& scene) : scene_(scene) {
  for (const char* name : kSeries) series_[name];
  profile_sum_.assign(static_cast<std::size_t>(scene.profile_bins), 0.0);
  profile_count_.assign(static_cast<std::size_t>(scene.profile_bins), 0.0);
  last_snapshot_ = std::numeric_limits<double>::quiet_NaN();
}

// Flat under /observables, each a time-dependent element (step, time, value):
// MDAnalysis reads no nested observables.
std::vector<Recorder::Observable> Recorder::observables() const {
  std::vector<Observable> out = {{run_file::observable("kinetic_energy_translational"), "ke_translational", {}},
                                 {run_file::observable("kinetic_energy_rotational"), "ke_rotational", {}},
                                 {run_file::observable("temperature"), "temperature", {}}};
  if (scene_.couette()) {
    out.insert(out.end(), {{run_file::wall_normal_stress("top"), "P_top", {}},
                           {run_file::wall_normal_stress("bottom"), "P_bottom", {}},
                           {run_file::wall_shear_stress("top"), "tau_top", {}},
                           {run_file::wall_shear_stress("bottom"), "tau_bottom", {}}});
  } else {
    out.push_back({run_file::observable("compressibility_factor"), "Z", {}});
  }
  if (scene_.has_t_star()) out.push_back({run_file::observable("dissipation"), "dissipation", {}});
  if (scene_.lees_edwards()) {
    out.push_back({run_file::observable("stress_tensor"), "stress", {3, 3}});
    out.push_back({run_file::observable("granular_temperature"), "granular_temperature", {}});
  }
  return out;
}

void Recorder::start_output(const h5::File& out) {
  out_ = &out;
  const hsize_t n = static_cast<hsize_t>(scene_.count);
  for (const char* element : kSnapshotElements) {
    if (std::string(element) == "angular_velocity" && !scene_.collision.rough()) continue;
    const std::string g = run_file::grain_element(element);
    h5::create_extendible<std::int64_t>(out, g + "/step", {}, 16);
    h5::create_extendible<double>(out, g + "/time", {}, 16);
    if (std::string(element) == "image") h5::create_extendible<std::int32_t>(out, g + "/value", {n, 3}, 1);
    else if (std::string(element) == "box/edges") h5::create_extendible<double>(out, g + "/value", {3, 3}, 16);
    else h5::create_extendible<double>(out, g + "/value", {n, 3}, 1);
  }
  write_box_attributes(out, "grains", scene_);
  h5::write_attr(out, run_file::grains, "diameter", scene_.diameter);
  if (scene_.trajectory_interval) {
    h5::create_extendible<double>(out, run_file::trajectory_time, {}, kTimeChunk);
    const hsize_t frames = std::clamp<hsize_t>(kFrameChunkBytes / (3 * n * sizeof(float)), 1, kTimeChunk);
    h5::create_extendible<float>(out, run_file::trajectory_position, {n, 3}, frames);
    h5::write_attr(out, run_file::trajectory_position, "unwrapped", std::int64_t{1});
  }
  for (const Observable& o : observables()) {
    h5::create_extendible<std::int64_t>(out, o.path + "/step", {}, kSampleBlock);
    h5::create_extendible<double>(out, o.path + "/time", {}, kSampleBlock);
    h5::create_extendible<double>(out, o.path + "/value", o.frame, kSampleBlock);
  }
  h5::make_group(out, run_file::observables);
  h5::write_attr(out, run_file::observables, "time_unit", std::string(scene_.has_t_star() ? "t_star" : "s"));
}

void Recorder::resume_output(const h5::File& out) {
  out_ = &out;
  for (const char* element : kSnapshotElements) {
    const std::string g = run_file::grain_element(element);
    if (!out.exists(g + "/value")) continue;
    for (const char* part : {"/step", "/time", "/value"}) h5::truncate(out, g + part, snapshots_);
  }
  if (scene_.trajectory_interval) {
    h5::truncate(out, run_file::trajectory_time, frames_);
    h5::truncate(out, run_file::trajectory_position, frames_);
  }
  for (const Observable& o : observables())
    for (const char* part : {"/step", "/time", "/value"}) h5::truncate(out, o.path + part, samples_);
  // The last time of each history, as the checkpoint counted it: a file that
  // lost frames (killed while it was being flushed) is refused, not extended.
  auto last = [&](const std::string& path, double expected) {
    const auto t = h5::read<double>(out, path);
    if (!t.empty() && t.back() != expected)
      throw InputError(out.path() + ": " + path + " ends at " + std::to_string(t.back()) + ", not at " +
                       std::to_string(expected) +
                       " as the checkpoint counted; expected an intact run (remove the "
                       "checkpoint to start again)");
  };
  if (snapshots_ > 0) last(run_file::snapshots + "/time", last_snapshot_);
  if (frames_ > 0) last(run_file::trajectory_time, time_value((frames_ - 1) * *scene_.trajectory_interval));
  if (samples_ > 0) last(observables().front().path + "/time", time_value(samples_ * scene_.sample_interval));
}

double Recorder::next_time() const {
  double t = next_sample();
  if (next_snapshot() < scene_.snapshot_times.size()) t = std::min(t, scene_.snapshot_times[next_snapshot()]);
  if (scene_.trajectory_interval) t = std::min(t, next_frame());
  return t;
}

void Recorder::observe(double T, const State& s, const Observed& o) {
  if (scene_.trajectory_interval && next_frame() <= T) trajectory_frame(T, s);
  if (next_snapshot() < scene_.snapshot_times.size() && scene_.snapshot_times[next_snapshot()] <= T) snapshot(T, s);
  if (next_sample() <= T) sample(T, s, o);
}

void Recorder::sample(double T, const State& s, const Observed& o) {
  const int n = s.grains;
  const double dt = T - last_time_;
  double ke = 0, ke_rot = 0, fluct = 0;
  Eigen::Matrix3d kinetic = Eigen::Matrix3d::Zero();  // sum of c c^T, c the velocity less the imposed profile
  const double bin_width = scene_.box.z() / scene_.profile_bins;
  const bool profiled = scene_.couette() || scene_.lees_edwards();
  for (int i = 0; i < n; ++i) {
    const Vec3 v = s.v.col(i);
    ke += 0.5 * v.squaredNorm();
    if (profiled) {
      const double z = s.position_at(i, T).z();
      const Vec3 c = v - Vec3(shear_profile(scene_, z), 0, 0);
      fluct += c.squaredNorm();
      if (scene_.lees_edwards()) kinetic.noalias() += c * c.transpose();
      const int b = std::clamp(static_cast<int>(z / bin_width), 0, scene_.profile_bins - 1);
      profile_sum_[b] += v.x();
      profile_count_[b] += 1;
    } else {
      fluct += v.squaredNorm();
    }
  }
  if (s.has_spin()) {
    const double inertia = kSolidSphereQ * 0.25 * s.diameter * s.diameter;
    ke_rot = 0.5 * inertia * s.w.leftCols(n).squaredNorm();
  }
  const double temperature = n ? fluct / (3.0 * n) : 0.0;
  series_["time"].push_back(time_value(T));
  series_["ke_translational"].push_back(n ? ke / n : 0.0);
  series_["ke_rotational"].push_back(n ? ke_rot / n : 0.0);
  series_["temperature"].push_back(temperature);
  // Momentum per unit area per unit time, in units of P*.
  const double to_stress = scene_.stress_scale() / (scene_.box.x() * scene_.box.y() * dt);
  const std::array<Vec3, 2> wall = scene_.couette() ? need(o.walls)->sum : last_wall_;
  const Vec3 bottom = wall[0] - last_wall_[0], top = wall[1] - last_wall_[1];
  series_["P_bottom"].push_back(bottom.z() * to_stress);
  series_["P_top"].push_back(-top.z() * to_stress);
  series_["tau_bottom"].push_back(-bottom.x() * to_stress);
  series_["tau_top"].push_back(top.x() * to_stress);
  // Z = PV/(NkT) = 1 + sum r_ij . dp_i / (3 N kT dt), unit mass.
  const double virial = scene_.couette() ? last_virial_ : need(o.virial)->sum;
  const double dvir = virial - last_virial_;
  series_["Z"].push_back(temperature > 0 && n ? 1 + dvir / (3.0 * n * temperature * dt) : NAN);
  const double volume = scene_.box.prod();
  const double dissipated = scene_.has_t_star() ? need(o.dissipation)->sum : last_dissipated_;
  if (scene_.has_t_star()) {
    // Energy lost per unit volume and time, in rho_p sigma^2 gamma^3.
    const double to_power = scene_.stress_scale() / (scene_.shear_rate() * volume * dt);
    series_["dissipation"].push_back((dissipated - last_dissipated_) * to_power);
  }
  const Eigen::Matrix3d tensor = scene_.lees_edwards() ? need(o.virial_tensor)->sum : last_virial_tensor_;
  if (scene_.lees_edwards()) {
    // The pressure tensor: the state's kinetic part now, the collisions' over the interval.
    const Eigen::Matrix3d P = (kinetic + (tensor - last_virial_tensor_) / dt) * (scene_.stress_scale() / volume);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) series_["stress"].push_back(P(a, b));
    const double scale = scene_.diameter * scene_.shear_rate();
    series_["granular_temperature"].push_back(temperature / (scale * scale));
  }
  last_time_ = T;
  last_virial_ = virial;
  last_wall_ = wall;
  last_dissipated_ = dissipated;
  last_virial_tensor_ = tensor;
  ++samples_;
  if (series_.at("time").size() >= kSampleBlock) flush();
}

void Recorder::flush() {
  const std::vector<double>& time = series_.at("time");
  std::vector<std::int64_t> step(time.size());
  // Sample k covers ((k-1) dt, k dt]: its step is k.
  for (std::size_t k = 0; k < step.size(); ++k) step[k] = static_cast<std::int64_t>(samples_ - step.size() + k + 1);
  for (const Observable& o : observables()) {
    h5::append(*out_, o.path + "/step", step);
    h5::append(*out_, o.path + "/time", time);
    h5::append(*out_, o.path + "/value", series_.at(o.series));
  }
  for (auto& [name, values] : series_) values.clear();
}

void Recorder::snapshot(double T, const State& s) {
  const std::array<bool, 3> periodic{true, true, !scene_.couette()};
  const Eigen::Vector3d box(scene_.box[0], scene_.box[1], scene_.box[2]);
  Eigen::Matrix3Xd at(3, s.grains);
  Image3 images = s.image.leftCols(s.grains);
  for (int i = 0; i < s.grains; ++i) {
    at.col(i) = s.position_at(i, T);
    wrap_periodic(at.col(i), images.col(i), box, periodic);
  }
  const std::int64_t step = static_cast<std::int64_t>(snapshots_);
  last_snapshot_ = time_value(T);
  auto element = [&](const std::string& name, const auto& values) {
    const std::string g = run_file::grain_element(name);
    h5::append(*out_, g + "/step", std::vector<std::int64_t>{step});
    h5::append(*out_, g + "/time", std::vector<double>{last_snapshot_});
    h5::append(*out_, g + "/value", values);
  };
  element("position", columns(at, s.grains));
  element("velocity", columns(s.v, s.grains));
  if (s.has_spin()) element("angular_velocity", columns(s.w, s.grains));
  element("image", std::vector<std::int32_t>(images.data(), images.data() + 3 * s.grains));
  element("box/edges", box_edges(scene_));
  ++snapshots_;
}

void Recorder::trajectory_frame(double T, const State& s) {
  std::vector<float> r(3 * static_cast<std::size_t>(s.grains));
  for (int i = 0; i < s.grains; ++i) {
    const Vec3 p = s.position_at(i, T);
    for (int d = 0; d < 3; ++d) r[3 * i + d] = static_cast<float>(p[d] + s.image(d, i) * scene_.box[d]);
  }
  h5::append(*out_, run_file::trajectory_time, std::vector<double>{time_value(T)});
  h5::append(*out_, run_file::trajectory_position, r);
  ++frames_;
}

void Recorder::finish(const State& s, const Observed& o, double T) {
  const h5::File& f = *out_;
  const std::size_t n = static_cast<std::size_t>(s.grains);
  // Snapshots, then the final state as the last frame (no frame twice).
  if (!(last_snapshot_ == time_value(T))) snapshot(T, s);
  flush();
  if (s.walls() > 0) {
    Eigen::Matrix3Xd rw(3, s.walls());
    for (int i = 0; i < s.walls(); ++i) rw.col(i) = s.position_at(s.grains + i, T);
    std::vector<double> pos(rw.data(), rw.data() + rw.size());
    write_element(f, run_file::wall_positions, {time_value(T)}, pos, static_cast<std::size_t>(s.walls()));
  }
  write_box(f, "walls", scene_, {time_value(T)});
  if (scene_.couette() || scene_.lees_edwards()) {
    std::vector<double> z, u;
    const double width = scene_.box.z() / scene_.profile_bins;
    for (int b = 0; b < scene_.profile_bins; ++b) {
      z.push_back((b + 0.5) * width);
      u.push_back(profile_count_[b] > 0 ? profile_sum_[b] / profile_count_[b] : NAN);
    }
    h5::write(f, run_file::velocity_profile + "/z", z);
    h5::write(f, run_file::velocity_profile + "/u_x", u);
  }

  const Counts& counts = *need(o.counts);
  h5::make_group(f, run_file::collisions);
  h5::write_attr(f, run_file::collisions, "total", static_cast<std::int64_t>(counts.total()));
  h5::write_attr(f, run_file::collisions, "grain_grain", static_cast<std::int64_t>(counts.grain_grain));
  h5::write_attr(f, run_file::collisions, "grain_wall", static_cast<std::int64_t>(counts.grain_wall));
  h5::write_attr(f, run_file::collisions, "grain_plane", static_cast<std::int64_t>(counts.grain_plane));
  h5::write_attr(f, run_file::collisions, "end_time_seconds", T);
  if (scene_.free_times()) {
    const FreeTimes& ft = *need(o.free_times);
    const auto& c = ft.free_times.counts;
    h5::write(f, run_file::free_time + "/edges", LogHistogram::edges());
    h5::write(f, run_file::free_time + "/counts", std::vector<std::uint64_t>(c.begin() + 1, c.end() - 1));
    h5::write_attr(f, run_file::free_time + "/counts", "underflow", static_cast<std::int64_t>(c.front()));
    h5::write_attr(f, run_file::free_time + "/counts", "overflow", static_cast<std::int64_t>(c.back()));
    h5::write(f, run_file::mean_free_time, std::vector<double>{ft.free_times.mean()});
    // Repeat collisions: a pair that met among a grain's last FreeTimes::kRemembered collisions.
    auto regular = [](const LogHistogram& h) {
      return std::vector<std::uint64_t>(h.counts.begin() + 1, h.counts.end() - 1);
    };
    h5::write(f, run_file::free_time + "/repeat_counts", regular(ft.repeat_free_times));
    h5::write(f, run_file::repeat_gap + "/edges", LogHistogram::edges());
    h5::write(f, run_file::repeat_gap + "/counts", regular(ft.repeat_gaps));
    h5::write(f, run_file::impulse + "/edges", LogHistogram::edges());
    h5::write(f, run_file::impulse + "/counts", regular(ft.impulses));
    h5::write(f, run_file::impulse + "/repeat_counts", regular(ft.repeat_impulses));
    h5::write_attr(f, run_file::impulse, "unit", std::string("m/s (impulse per unit grain mass)"));
    const std::string& stats = run_file::collisions;
    h5::write_attr(f, stats, "counted", static_cast<std::int64_t>(ft.impulses.samples));
    h5::write_attr(f, stats, "repeats", static_cast<std::int64_t>(ft.repeats));
    h5::write_attr(f, stats, "counted_virial", ft.counted_virial);
    h5::write_attr(f, stats, "repeat_virial", ft.repeat_virial);
  }
  // Collisions per grain per second, whatever the free-time observer did.
  const double per_grain = n && T > 0 ? (2.0 * counts.grain_grain + counts.grain_wall + counts.grain_plane) / (n * T)
                                      : 0.0;
  h5::write_attr(f, run_file::collisions, "rate_per_grain", per_grain);
}

void Recorder::save(const h5::File& f, const std::string& g) const {
  if (!series_.at("time").empty()) throw std::logic_error("Recorder::save before flush");
  h5::make_group(f, g);
  h5::write_attr(f, g, "output", std::filesystem::path(out_->path()).filename().string());
  h5::write(f, g + "/counts", std::vector<std::uint64_t>{samples_, snapshots_, frames_});
  h5::write(
      f, g + "/last",
      std::vector<double>{last_time_, last_virial_, last_wall_[0].x(), last_wall_[0].y(), last_wall_[0].z(),
                          last_wall_[1].x(), last_wall_[1].y(), last_wall_[1].z(), last_snapshot_, last_dissipated_});
  h5::write(f, g + "/last_virial_tensor",
            std::vector<double>(last_virial_tensor_.data(), last_virial_tensor_.data() + 9));
  h5::write(f, g + "/profile_sum", profile_sum_);
  h5::write(f, g + "/profile_count", profile_count_);
}

void Recorder::load(const h5::File& f, const std::string& g) {
  output_name_ = h5::read_attr_string(f, g, "output");
  auto counts = h5::read<std::uint64_t>(f, g + "/counts");
  samples_ = counts.at(0);
  snapshots_ = counts.at(1);
  frames_ = counts.at(2);
  auto last = h5::read<double>(f, g + "/last");
  last_time_ = last.at(0);
  last_virial_ = last.at(1);
  last_wall_[0] = Vec3(last.at(2), last.at(3), last.at(4));
  last_wall_[1] = Vec3(last.at(5), last.at(6), last.at(7));
  last_snapshot_ = last.at(8);
  last_dissipated_ = last.at(9);
  const auto tensor = h5::read<double>(f, g + "/last_virial_tensor");
  if (tensor.size() != 9) throw InputError(f.path() + ": " + g + "/last_virial_tensor: expected 9 values");
  std::copy(tensor.begin(), tensor.end(), last_virial_tensor_.data());
  profile_sum_ = h5::read<double>(f, g + "/profile_sum");
  profile_count_ = h5::read<double>(f, g + "/profile_count");
}

}  // namespace granular
