#pragma once
// A run.h5 made by the tests in shear's layout (engine/run/src/recorder.cpp; the
// paths the measure stages read are in analysis/.../run_layout.hpp), with
// contents whose answers are known: an fcc crystal under a random gas, a gas
// that random-walks in z over a still crystal, and a wall stress with a line.
#include "granular/h5.hpp"
#include "granular/h5md_io.hpp"
#include "granular/scene.hpp"
#include "granular/stage.hpp"
#include "lattices.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

namespace granular::analysis::testing {

struct SyntheticRun {
  static constexpr double sigma = 0.1;
  static constexpr int cells = 4;  // fcc cells along x, y and z
  static constexpr long crystal = 4L * cells * cells * cells;
  static constexpr long gas = 50;
  static constexpr double lz = 1.2, speed = 0.994;
  static constexpr double line_hz = 20.0, mean_p = 10.0;
  static double side() { return cells * sigma * std::sqrt(2.0); }
  static long grains() { return crystal + gas; }
  static double seconds_per_t_star() { return lz / speed; }
  static double crystal_top() { return (cells - 0.5) * sigma * std::sqrt(2.0); }

  static nlohmann::json scene_json(const std::string& kind = "couette") {
    const double volume = side() * side() * lz;
    const double phi = grains() * std::numbers::pi * std::pow(sigma, 3) / 6 / volume;
    nlohmann::json s = {{"name", "synthetic"},
                        {"geometry", {{"kind", kind}, {"box", {side(), side(), lz}}}},
                        {"grains", {{"count", grains()}, {"solid_fraction", phi}}},
                        {"run", {{"end", {{"t_star", 250}}}, {"sample", {{"t_star", 0.005}}}}},
                        {"analysis",
                         {{"gr", {{"window", {100, 200}}, {"bins", 200}}},
                          {"order", {{"window", {100, 200}}, {"msd_origins", 20}}},
                          {"spectra", {{"window", {50, 220}}, {"stft_window", {50, 150}}}}}}};
    if (kind == "couette") s["geometry"]["walls"] = {{"lattice", {5, 5}}, {"speed", speed}};
    else s["run"] = {{"end", {{"time", 1.0}}}};
    return s;
  }

  // fcc crystal in z < crystal_top(), gas above, both shaken by `seed`.
  static Positions configuration(unsigned seed) {
    std::mt19937_64 rng(seed);
    Configuration c = fcc(cells, cells, cells, sigma);
    std::normal_distribution<double> shake(0.0, 0.02 * sigma);
    for (long i = 0; i < c.x.rows(); ++i)
      for (int k = 0; k < 3; ++k) c.x(i, k) += shake(rng);
    c.x.col(2).array() += 0.5 * sigma;
    Box upper;
    upper.length = {side(), side(), lz - crystal_top() - 2 * sigma};
    upper.periodic = {true, true, false};
    Positions g = rsa(gas, upper, sigma, rng);
    g.col(2).array() += crystal_top() + 1.5 * sigma;
    Positions x(grains(), 3);
    x << c.x, g;
    return x;
  }

  static std::vector<double> flat(const std::vector<Positions>& frames) {
    std::vector<double> out;
    for (const Positions& x : frames) out.insert(out.end(), x.data(), x.data() + x.size());
    return out;
  }

  // Writes scene.json and run.h5 into `dir`; returns the scene path.
  static std::string write(const std::filesystem::path& dir, const std::string& kind = "couette") {
    std::filesystem::create_directories(dir);
    const std::string scene_path = (dir / "scene.json").string();
    std::ofstream(scene_path) << scene_json(kind).dump(2);
    const Scene scene = load_scene(scene_path);
    // Every time in run.h5 is t* (seconds in a periodic scene).
    const double unit = kind == "couette" ? 1.0 : 1.0 / 250.0;

    const h5::File f = h5::File::create((dir / "run.h5").string());
    write_provenance(f, scene, "shear", "");
    std::vector<Positions> snaps;
    std::vector<double> snap_times;
    for (unsigned k = 0; k < 3; ++k) {
      snaps.push_back(configuration(100 + k));
      snap_times.push_back((50.0 + 100.0 * k) * unit);
    }
    // The final state repeats the last snapshot's time, as shear writes it.
    snaps.push_back(snaps.back());
    snap_times.push_back(snap_times.back());
    write_element(f, "/particles/grains/position", snap_times, flat(snaps), static_cast<std::size_t>(grains()));
    h5::write_attr(f, "/particles/grains", "diameter", scene.diameter);

    // Trajectory, t* 100..110 every 0.05, unwrapped floats: the crystal still,
    // the gas random-walking in z.
    std::mt19937_64 rng(7);
    std::normal_distribution<double> step(0.0, 0.05 * sigma);
    Positions x = configuration(200);
    std::vector<Positions> traj;
    std::vector<double> traj_times;
    for (int k = 0; k <= 200; ++k) {
      traj.push_back(x);
      traj_times.push_back((100.0 + 0.05 * k) * unit);
      for (long i = crystal; i < grains(); ++i) x(i, 2) += step(rng);
    }
    const std::vector<double> all = flat(traj);
    h5::write(f, "/trajectory/time", traj_times);
    h5::write(f, "/trajectory/position", std::vector<float>(all.begin(), all.end()),
              {traj_times.size(), static_cast<hsize_t>(grains()), 3});
    h5::write_attr(f, "/trajectory/position", "unwrapped", std::int64_t{1});

    write_wall_stress(f, rng);
    return scene_path;
  }

  // Wall stress: a line at line_hz on noise, sampled every 0.005 t*.
  static void write_wall_stress(const h5::File& f, std::mt19937_64& rng) {
    std::normal_distribution<double> noise(0.0, 1.0);
    std::vector<double> t, top, bottom;
    for (int k = 0; k <= 50000; ++k) {
      t.push_back(0.005 * k);
      const double seconds = t.back() * seconds_per_t_star();
      top.push_back(mean_p + 2.0 * std::sin(2 * std::numbers::pi * line_hz * seconds) + noise(rng));
      bottom.push_back(mean_p + noise(rng));
    }
    for (const auto& [wall, v] : {std::pair{"top", top}, std::pair{"bottom", bottom}}) {
      h5::write(f, std::string("/observables/wall_normal_stress_") + wall + "/time", t);
      h5::write(f, std::string("/observables/wall_normal_stress_") + wall + "/value", v);
    }
  }

  // A perfect lattice (lattices.hpp) as scene.json and run.h5 in `dir`: the
  // scene describes it exactly (its box, its count, the solid fraction that
  // gives its diameter), fully periodic or, "couette", between walls one
  // lattice spacing apart with every layer a quarter spacing off the walls.
  // Three snapshots and a still trajectory of the lattice, the wall stress.
  static std::string write_lattice(const std::filesystem::path& dir, Configuration c, double sigma,
                                   const std::string& kind) {
    std::filesystem::create_directories(dir);
    const Eigen::Vector3d L = c.box.length;
    const double phi = c.x.rows() * std::numbers::pi * std::pow(sigma, 3) / 6 / L.prod();
    nlohmann::json j = {{"name", "lattice"},
                        {"geometry", {{"kind", kind}, {"box", {L.x(), L.y(), L.z()}}}},
                        {"grains", {{"count", c.x.rows()}, {"solid_fraction", phi}}},
                        {"run", {{"end", {{"t_star", 250}}}, {"sample", {{"t_star", 0.005}}}}},
                        {"analysis", nlohmann::json::object()}};
    if (kind == "couette") {
      const int lattice = static_cast<int>(std::lround(L.x() / sigma));
      j["geometry"]["walls"] = {{"lattice", {lattice, lattice}}, {"speed", speed}};
      double layer = L.z();  // the smallest spacing of distinct heights
      for (long i = 0; i < c.x.rows(); ++i)
        if (c.x(i, 2) > 1e-9 * sigma) layer = std::min(layer, c.x(i, 2));
      c.x.col(2).array() += 0.25 * layer;
    } else {
      j["run"] = {{"end", {{"time", 1.0}}}};
    }
    const std::string scene_path = (dir / "scene.json").string();
    std::ofstream(scene_path) << j.dump(2);
    const Scene scene = load_scene(scene_path);
    const double unit = kind == "couette" ? 1.0 : 1.0 / 250.0;
    const h5::File f = h5::File::create((dir / "run.h5").string());
    write_provenance(f, scene, "shear", "");
    const std::vector<Positions> snaps(4, c.x);
    const std::vector<double> snap_times{50 * unit, 150 * unit, 250 * unit, 250 * unit};
    write_element(f, "/particles/grains/position", snap_times, flat(snaps), static_cast<std::size_t>(c.x.rows()));
    h5::write_attr(f, "/particles/grains", "diameter", scene.diameter);
    const std::vector<Positions> traj(201, c.x);
    std::vector<double> traj_times;
    for (int k = 0; k <= 200; ++k) traj_times.push_back((100.0 + 0.05 * k) * unit);
    const std::vector<double> all = flat(traj);
    h5::write(f, "/trajectory/time", traj_times);
    h5::write(f, "/trajectory/position", std::vector<float>(all.begin(), all.end()),
              {traj_times.size(), static_cast<hsize_t>(c.x.rows()), 3});
    h5::write_attr(f, "/trajectory/position", "unwrapped", std::int64_t{1});
    std::mt19937_64 rng(11);
    write_wall_stress(f, rng);
    return scene_path;
  }
};

}  // namespace granular::analysis::testing
