// model-bench: what each piece of the model costs a scene (issue 6, "model
// only what a scene requires").
//
//   model-bench [--part rules|observers|all] [--n N] [--phi PHI] [--collisions C] [--repeats R] [--only LAW]
//
// rules: the event loop's cost per collision and the memory per grain of the
//   collision laws at the same phi, from one packing: smooth, smooth with
//   e(Vn), smooth with TC, Walton, Walton with e(Vn), Walton with TC. All are
//   elastic-equivalent (e = 1, and Walton with beta = +1: perfectly rough, no
//   dissipation), so every law runs the same steady gas and the only
//   difference is the arithmetic of the law; then the laws alone (impulse and
//   spin change per call, the paper's e 0.93, mu 0.123, beta0 0.4, V0 0.5).
// observers: the shear stage end to end (run_shear, files and all) on an
//   elastic periodic gas, every observer off, then one at a time on: free-time
//   histogram, trajectory, snapshots, a 10x finer time series, all on.
// Medians of R runs; min and max are the machine's noise.
#include <unistd.h>
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <random>

#include "granular/engine.hpp"
#include "granular/h5md_io.hpp"
#include "granular/packing.hpp"
#include "granular/shear_run.hpp"
#include "granular/stage.hpp"
#include "granular/thermal.hpp"

using namespace granular;

namespace {

double cpu_now() { return double(std::clock()) / CLOCKS_PER_SEC; }

struct Spread {
  double median, min, max;
};

Spread spread(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v[v.size() / 2], v.front(), v.back()};
}

nlohmann::json gas_json(int n, double phi) {
  return {{"name", "bench"},
          {"seed", 1},
          {"geometry", {{"kind", "periodic"}, {"box", {1.0, 1.0, 1.0}}}},
          {"grains", {{"count", n}, {"solid_fraction", phi}}},
          {"initialise", {{"temperature", 1.0}}}};
}

// The same packing and velocities in a world with or without spin arrays.
World with_spin(const World& packed, const Scene& rough) {
  World w = make_world(rough);
  w.state.r = packed.state.r;
  w.state.v = packed.state.v;
  w.state.image = packed.state.image;
  return w;
}

// The state's arrays plus the engine's own (cells, lists, queue, flight copies).
template <class Engine>
std::size_t bytes_of(const State& s, const Engine& engine) {
  return sizeof(double) * (s.r.size() + s.v.size() + s.w.size() + s.t.size() + s.last_collision.size()) +
         sizeof(std::int32_t) * s.image.size() + sizeof(std::uint32_t) * s.counter.size() + engine.bytes();
}

struct LoopResult {
  double ns_per_collision;
  std::size_t bytes;
  double mean_free_time;  // seconds, from the timed part
};

template <class Rule>
LoopResult loop_once(const World& start, Rule rule, std::optional<double> tc, std::uint64_t collisions) {
  World w = start;
  Engine<Rule, ObserverSet<Counts, Virial, Dissipation>> engine(w.geometry, w.state, rule, tc);
  engine.start(0.0);
  engine.run(kNever, collisions / 10, ~0ull);  // settle: caches, heap shape
  const std::uint64_t c0 = engine.stats.collisions;
  const double t0 = engine.now(), cpu0 = cpu_now();
  engine.run(kNever, c0 + collisions, ~0ull);
  const double cpu = cpu_now() - cpu0;
  const double done = double(engine.stats.collisions - c0);
  return {1e9 * cpu / done, bytes_of(w.state, engine), (engine.now() - t0) * w.state.grains / (2 * done)};
}

struct Variant {
  const char* name;
  bool rough, velocity, tc;
};

void bench_rules(int n, double phi, std::uint64_t collisions, int repeats, const std::string& only) {
  const Scene smooth = scene_from_json(gas_json(n, phi), "<bench>");
  nlohmann::json rj = gas_json(n, phi);
  rj["collision"] = {{"restitution", 1.0}, {"friction", 1e6}, {"beta0", 1.0}};
  const Scene rough = scene_from_json(rj, "<bench>");
  World packed = make_world(smooth);
  compress(smooth, packed);
  thermalise(smooth, packed);
  const World spun = with_spin(packed, rough);
  // The TC time: a fifth of the gas's mean free time, so TC acts on some collisions.
  const double mft = loop_once(packed, Smooth<ConstantRestitution>{{1.0}}, std::nullopt, collisions / 10).mean_free_time;
  const double tc = 0.2 * mft;
  const double V0 = 0.5;
  const Variant variants[] = {{"smooth", false, false, false},      {"smooth, e(Vn)", false, true, false},
                              {"smooth, TC", false, false, true},   {"Walton", true, false, false},
                              {"Walton, e(Vn)", true, true, false}, {"Walton, TC", true, false, true}};
  std::printf(
      "# rules: periodic elastic-equivalent gas, N = %d, phi = %.3f, %llu collisions per run, %d runs; "
      "mean free time %.3g s, TC time %.3g s\n",
      n, phi, static_cast<unsigned long long>(collisions), repeats, mft, tc);
  std::printf("%-16s %12s %12s %12s %12s %10s\n", "law", "ns/coll med", "min", "max", "vs smooth", "B/grain");
  // Round robin over the laws, so the machine's load falls on all of them alike.
  constexpr int kVariants = sizeof(variants) / sizeof(variants[0]);
  std::vector<std::vector<double>> ns(kVariants);
  std::vector<std::size_t> bytes(kVariants);
  for (int k = 0; k < repeats; ++k)
    for (int i = 0; i < kVariants; ++i) {
      const Variant& v = variants[i];
      if (!only.empty() && only != v.name) continue;  // one law alone, e.g. under perf
      const std::optional<double> t = v.tc ? std::optional<double>(tc) : std::nullopt;
      LoopResult r;
      if (v.rough && v.velocity) r = loop_once(spun, Walton<VelocityRestitution>{{1.0, V0}, 1e6, 1.0}, t, collisions);
      else if (v.rough) r = loop_once(spun, Walton<ConstantRestitution>{{1.0}, 1e6, 1.0}, t, collisions);
      else if (v.velocity) r = loop_once(packed, Smooth<VelocityRestitution>{{1.0, V0}}, t, collisions);
      else r = loop_once(packed, Smooth<ConstantRestitution>{{1.0}}, t, collisions);
      ns[i].push_back(r.ns_per_collision);
      bytes[i] = r.bytes;
    }
  const double smooth_ns = ns[0].empty() ? NAN : spread(ns[0]).median;
  for (int i = 0; i < kVariants; ++i) {
    if (ns[i].empty()) continue;
    const Spread s = spread(ns[i]);
    std::printf("%-16s %12.1f %12.1f %12.1f %11.3fx %10.0f\n", variants[i].name, s.median, s.min, s.max,
                s.median / smooth_ns, double(bytes[i]) / n);
  }
  std::fflush(stdout);
}

// The laws alone: impulse (+ spin change for Walton) over random contacts.
template <class Rule>
double law_ns(const Rule& rule, const std::vector<Vec3>& n, const std::vector<Vec3>& g, int reps) {
  Vec3 sink = Vec3::Zero();
  const double cpu0 = cpu_now();
  for (int r = 0; r < reps; ++r)
    for (std::size_t k = 0; k < n.size(); ++k) {
      const Vec3 dp = rule.impulse(n[k], g[k], 0.5, 0.0, false);
      sink += dp;
      if constexpr (Rule::has_spin) sink += spin_change(n[k], dp, 0.05);
    }
  const double cpu = cpu_now() - cpu0;
  if (!std::isfinite(sink.sum())) std::printf("(non-finite)\n");  // keeps the loop alive
  return 1e9 * cpu / (double(reps) * n.size());
}

void bench_laws(int repeats) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss;
  std::vector<Vec3> n(1 << 16), g(1 << 16);
  for (std::size_t k = 0; k < n.size(); ++k) {
    n[k] = Vec3(gauss(rng), gauss(rng), gauss(rng)).normalized();
    g[k] = Vec3(gauss(rng), gauss(rng), gauss(rng));
    if (g[k].dot(n[k]) > 0) g[k] = -g[k];  // approaching
  }
  const int reps = 100;
  struct Row {
    const char* name;
    std::vector<double> ns;
  } rows[] = {{"smooth", {}}, {"smooth, e(Vn)", {}}, {"Walton", {}}, {"Walton, e(Vn)", {}}};
  for (int k = 0; k < repeats; ++k) {
    rows[0].ns.push_back(law_ns(Smooth<ConstantRestitution>{{0.93}}, n, g, reps));
    rows[1].ns.push_back(law_ns(Smooth<VelocityRestitution>{{0.93, 0.5}}, n, g, reps));
    rows[2].ns.push_back(law_ns(Walton<ConstantRestitution>{{0.93}, 0.123, 0.4}, n, g, reps));
    rows[3].ns.push_back(law_ns(Walton<VelocityRestitution>{{0.93, 0.5}, 0.123, 0.4}, n, g, reps));
  }
  std::printf(
      "# laws alone: impulse (+ spin change), e 0.93, mu 0.123, beta0 0.4, V0 0.5; %zu contacts x %d, %d runs\n",
      n.size(), reps, repeats);
  std::printf("%-16s %12s %12s %12s\n", "law", "ns/call med", "min", "max");
  for (auto& r : rows) {
    const Spread s = spread(r.ns);
    std::printf("%-16s %12.2f %12.2f %12.2f\n", r.name, s.median, s.min, s.max);
  }
  std::fflush(stdout);
}

// ---------------------------------------------------------------- observers

struct Observers {
  const char* name;
  bool free_times;
  int trajectory_frames, snapshots, samples;
};

void bench_observers(int n, double phi, std::uint64_t collisions, int repeats) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("model-bench-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const nlohmann::json base = gas_json(n, phi);
  const Scene scene = scene_from_json(base, "<bench>");
  World world = make_world(scene);
  compress(scene, world);
  thermalise(scene, world);
  const std::string init = (dir / "init.h5").string();
  write_output(StageArgs{.config = "<bench>", .in = "", .out = init}, scene, "initialise",
               [&](const h5::File& f) { write_state_frame(f, scene, world.state, 0.0, 0.0); });
  // Simulated time for about `collisions` collisions (elastic gas: a steady rate).
  const double mft = loop_once(world, Smooth<ConstantRestitution>{{1.0}}, std::nullopt, collisions / 10).mean_free_time;
  const double end = mft * 2.0 * double(collisions) / n;
  const Observers variants[] = {
      {"all off", false, 0, 0, 100},       {"free times", true, 0, 0, 100},    {"trajectory 1000", false, 1000, 0, 100},
      {"snapshots 20", false, 0, 20, 100}, {"samples x10", false, 0, 0, 1000}, {"all on", true, 1000, 20, 1000}};
  std::printf("# observers: shear stage on a periodic elastic gas, N = %d, phi = %.3f, ~%llu collisions, %d runs\n", n,
              phi, static_cast<unsigned long long>(collisions), repeats);
  std::printf("%-16s %12s %9s %9s %12s %10s %10s\n", "observers", "loop ns/coll", "min", "max", "stage ns/coll",
              "vs off", "file MB");
  constexpr int kVariants = sizeof(variants) / sizeof(variants[0]);
  std::vector<Scene> scenes;
  for (const Observers& o : variants) {
    nlohmann::json j = base;
    j["run"] = {{"end", {{"time", end}}}, {"sample", {{"time", end / o.samples}}}, {"free_times", o.free_times}};
    if (o.trajectory_frames) j["run"]["trajectory"] = {{"time", end / o.trajectory_frames}};
    if (o.snapshots) {
      std::vector<double> at;
      for (int k = 1; k <= o.snapshots; ++k) at.push_back(end * k / (o.snapshots + 1));
      j["run"]["snapshots"] = {{"time", at}};
    }
    scenes.push_back(scene_from_json(j, "<bench>"));
  }
  std::vector<std::vector<double>> loop(kVariants), stage(kVariants);
  std::vector<double> mb(kVariants);
  const std::string out = (dir / "run.h5").string();
  for (int k = 0; k < repeats; ++k)
    for (int i = 0; i < kVariants; ++i) {
      const double cpu0 = cpu_now();
      run_shear(StageArgs{.config = "<bench>", .in = init, .out = out}, scenes[i]);
      const double cpu = cpu_now() - cpu0;
      const h5::File f = h5::File::open(out);
      const double c = double(h5::read_attr_int(f, "/statistics/collisions", "total"));
      loop[i].push_back(1e9 * h5::read_attr_double(f, "/parameters", "cpu_seconds") / c);
      stage[i].push_back(1e9 * cpu / c);
      mb[i] = double(fs::file_size(out)) / 1e6;
    }
  const double off = spread(loop[0]).median;
  for (int i = 0; i < kVariants; ++i) {
    const Spread l = spread(loop[i]), st = spread(stage[i]);
    std::printf("%-16s %12.1f %9.1f %9.1f %12.1f %9.3fx %10.2f\n", variants[i].name, l.median, l.min, l.max, st.median,
                l.median / off, mb[i]);
  }
  std::fflush(stdout);
  fs::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("What each piece of the model costs: collision laws and observers (median of repeats).", "model-bench");
  int n = 4000, repeats = 5;
  double phi = 0.5;
  std::string part = "all", only;
  std::uint64_t collisions = 2000000;
  app.add_option("--part", part, "rules, observers or all")->check(CLI::IsMember({"rules", "observers", "all"}));
  app.add_option("--n", n, "grains")->check(CLI::Range(2, 10000000));
  app.add_option("--phi", phi, "solid fraction")->check(CLI::Range(0.01, 0.6));
  app.add_option("--collisions", collisions, "collisions timed per run")->check(CLI::Range(1000ull, 1ull << 40));
  app.add_option("--repeats", repeats, "runs per point")->check(CLI::Range(1, 100));
  app.add_option("--only", only, "rules: time this law alone (smooth, 'Walton, e(Vn)', ...)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (part != "observers") {
      bench_rules(n, phi, collisions, repeats, only);
      bench_laws(repeats);
    }
    if (part != "rules") bench_observers(n, phi, collisions, repeats);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "model-bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
