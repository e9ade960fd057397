// engine-bench: collisions per CPU-second of the event loop, median of
// repeated runs, for elastic periodic gases and a rough Walton gas, and the
// memory per grain of the state and the engine's arrays (part by part on stderr).
//   engine-bench [--n N] [--phi PHI] [--rule smooth|walton] [--observers all|none] [--collisions C] [--repeats R]
//                [--reorder P] [--look-ahead auto|off|O,P,F] [--chunk EVENTS] [--scaling]
// The observers are, by default, all a gas's collisions can feed (counts,
// virial, dissipation); `none` times the bare loop.
// --scaling: the rate from N = 4000 to 1000000 against N = 4000, the
// packing made fast (growth rate 1; a large N from a tile, packed_world) and
// each point timed over at least 10 collisions a grain after 2 to settle.
// Without flags: the table (phi 0.5 and 0.58 at N = 4000 and 32000,
// Walton at phi 0.565). Under `valgrind --tool=callgrind --instr-atstart=no`
// only the timed loop is instrumented (docs/PERFORMANCE.md: simulated cache
// misses, repeatable where this machine's timings are not).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <optional>
#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#endif

#include "granular/engine.hpp"
#include "granular/packing.hpp"
#include "granular/thermal.hpp"

using namespace granular;

namespace {

struct Options {
  std::uint64_t collisions = 5000000, settle = 500000;
  int repeats = 5;
  double skin = kDefaultSkin, growth_rate = 0.02;
  std::uint64_t reorder = kReorderEvents;
  std::optional<LookAhead> look_ahead;  // unset: the engine's default for N
  std::uint64_t chunk = 0;  // events a run() call in the timed loop (0: one call); shear's is max(65536, 4 N)
};

struct Point {
  double median = 0, pack_seconds = 0, timed_seconds = 0, bytes_per_grain = 0;
};

Scene bench_scene(int n, double phi, bool rough, double growth_rate, double side = 1.0) {
  nlohmann::json j = {{"name", "bench"},
                      {"seed", 1},
                      {"geometry", {{"kind", "periodic"}, {"box", {side, side, side}}}},
                      {"grains", {{"count", n}, {"solid_fraction", phi}}},
                      {"initialise", {{"temperature", 1.0}, {"growth_rate", growth_rate}}}};
  if (rough) j["collision"] = {{"restitution", 0.93}, {"friction", 0.123}, {"beta0", 0.4}};
  return scene_from_json(j, "<bench>");
}

using AllObservers = ObserverSet<Counts, Virial, Dissipation>;

// The packing: N grains grown from points, or, where N is k^3 tiles of at least
// kTile grains (the largest such k), one tile grown so and repeated k x k x k
// times (a periodic packing tiles the box with no overlap). Growing a large box
// costs more than timing it (256000 grains: 7.2e6 events, 38 CPU-s, against the
// timing's 3.7e6 and 11); thermalise() then gives every grain its own velocity.
constexpr int kTile = 4000;

World packed_world(int n, double phi, bool rough, double growth_rate) {
  int k = 1;
  for (int m = 2; n / (m * m * m) >= kTile; ++m)
    if (n % (m * m * m) == 0) k = m;
  const Scene scene = bench_scene(n, phi, rough, growth_rate);
  World w = make_world(scene);
  if (k == 1) {
    compress(scene, w);
    return w;
  }
  const Scene tile_scene = bench_scene(n / (k * k * k), phi, rough, growth_rate, 1.0 / k);
  World tile = make_world(tile_scene);
  compress(tile_scene, tile);
  const int m = tile.state.grains;
  for (int a = 0, i = 0; a < k; ++a)
    for (int b = 0; b < k; ++b)
      for (int c = 0; c < k; ++c)
        for (int j = 0; j < m; ++j, ++i) w.state.r.col(i) = tile.state.r.col(j) + Vec3(a, b, c) / k;
  std::fprintf(stderr, "  packing: a tile of %d grains, %d^3 times; largest overlap %.2g sigma\n", m, k,
               largest_overlap(w, scene.diameter, 0.0));
  return w;
}

template <class Observers, class Rule>
double rate_once(const World& packed, Rule rule, const Options& o, std::size_t& bytes, double& seconds) {
  World w = packed;
  Engine<Rule, Observers> engine(w.geometry, w.state, rule, std::nullopt, o.skin);
  engine.set_reorder_period(o.reorder);
  if (o.look_ahead) engine.set_look_ahead(*o.look_ahead);
  engine.start(0.0);
  engine.run(kNever, o.settle, ~0ull);
  const std::uint64_t collisions = o.collisions;
  const std::uint64_t c0 = engine.stats.collisions;
  const EngineStats s0 = engine.stats;
  CALLGRIND_START_INSTRUMENTATION;
  const std::clock_t start = std::clock();
  if (o.chunk == 0) engine.run(kNever, c0 + collisions, ~0ull);
  else
    while (engine.run(kNever, c0 + collisions, o.chunk) != StopReason::Collisions) {
    }
  const double cpu = double(std::clock() - start) / CLOCKS_PER_SEC;
  seconds += cpu;
  CALLGRIND_STOP_INSTRUMENTATION;
  const State& s = w.state;
  const double d = sizeof(double), grains = s.grains;
  const double state = d * (s.r.size() + s.v.size() + s.w.size() + s.t.size() + s.last_collision.size()) +
                       sizeof(std::int32_t) * s.image.size() + sizeof(std::uint32_t) * s.counter.size();
  const EngineBytes part = engine.bytes_by_part();
  bytes = static_cast<std::size_t>(state) + part.total();
  const double per = 1.0 / double(engine.stats.collisions - c0);
  std::size_t partners = 0, longest = 0;
  const Neighbourhoods near = engine.neighbourhoods();
  for (int i = 0; i < s.size(); ++i) {
    partners += near.of(i).size();
    longest = std::max(longest, near.of(i).size());
  }
  std::fprintf(stderr, "  per collision: %.3f events, %.3f neighbourhood updates, %.3f stale; %.1f partners a list\n",
               per * double(engine.stats.events - s0.events),
               per * double(engine.stats.neighbourhood_updates - s0.neighbourhood_updates),
               per * double(engine.stats.stale - s0.stale), double(partners) / s.size());
  const double spheres = sizeof(Sphere) * near.sphere.size();
  std::fprintf(stderr,
               "  bytes a grain: state %.1f (r, v, t %.0f; counter %.0f; image %.0f; last collision %.0f; spin %.0f),"
               " cells %.1f, spheres %.1f, lists %.1f (%.2f %% of them spilled, longest %zu), queue %.1f,"
               " flights %.1f, scratch %.1f\n",
               state / grains, d * (s.r.size() + s.v.size() + s.t.size()) / grains,
               sizeof(std::uint32_t) * s.counter.size() / grains, sizeof(std::int32_t) * s.image.size() / grains,
               d * s.last_collision.size() / grains, d * s.w.size() / grains, part.cells / grains, spheres / grains,
               (part.neighbourhoods - spheres) / grains, 100.0 * near.long_lists() / s.size(), longest,
               part.queue / grains, part.flights / grains, part.scratch / grains);
  return (engine.stats.collisions - c0) / cpu;
}

template <class Observers>
Point bench(int n, double phi, bool rough, const Options& o) {
  const Scene scene = bench_scene(n, phi, rough, o.growth_rate);
  const std::clock_t pack_start = std::clock();
  World packed = packed_world(n, phi, rough, o.growth_rate);  // one packing, timed runs from it
  thermalise(scene, packed);
  Point p;
  p.pack_seconds = double(std::clock() - pack_start) / CLOCKS_PER_SEC;
  std::fprintf(stderr, "  packing: %.2f CPU-s\n", p.pack_seconds);
  std::vector<double> rates;
  std::size_t bytes = 0;
  for (int k = 0; k < o.repeats; ++k) {
    if (rough)
      rates.push_back(
          rate_once<Observers>(packed, Walton<ConstantRestitution>{{0.93}, 0.123, 0.4}, o, bytes, p.timed_seconds));
    else rates.push_back(rate_once<Observers>(packed, Smooth<ConstantRestitution>{{1.0}}, o, bytes, p.timed_seconds));
  }
  std::sort(rates.begin(), rates.end());
  p.median = rates[rates.size() / 2];
  p.bytes_per_grain = double(bytes) / n;
  std::printf("%-7s N=%-6d phi=%.3f  median %.3g collisions/CPU-s  (min %.3g, max %.3g, %d runs)  %.0f bytes/grain\n",
              rough ? "walton" : "smooth", n, phi, p.median, rates.front(), rates.back(), o.repeats, p.bytes_per_grain);
  std::fflush(stdout);
  return p;
}

// The cost of a collision against N, as a Markdown table after the points' own lines.
template <class Observers>
void scaling(double phi, bool rough, Options o) {
  o.growth_rate = 1.0;
  const std::uint64_t timed = o.collisions;
  std::vector<std::pair<int, Point>> points;
  for (const int n : {4000, 16000, 64000, 256000, 1000000}) {
    o.collisions = std::max<std::uint64_t>(timed, 10ull * n);
    o.settle = std::max<std::uint64_t>(o.collisions / 10, 2ull * n);
    points.emplace_back(n, bench<Observers>(n, phi, rough, o));
  }
  std::printf(
      "\n| N | collisions per CPU-second | against N = 4000 | bytes per grain | packing CPU s | timed CPU s |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const auto& [n, p] : points)
    std::printf("| %d | %.3g | %.2f | %.0f | %.1f | %.1f |\n", n, p.median, p.median / points.front().second.median,
                p.bytes_per_grain, p.pack_seconds, p.timed_seconds);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Engine benchmark: collisions per CPU-second (median of repeats) and bytes per grain.", "engine-bench");
  int n = 0;
  double phi = 0.5;
  bool scale = false;
  Options o;
  std::string rule = "smooth", observers = "all";
  app.add_option("--n", n, "grains (0: the standard table)");
  app.add_option("--phi", phi, "solid fraction");
  app.add_option("--rule", rule, "smooth or walton")->check(CLI::IsMember({"smooth", "walton"}));
  app.add_option("--observers", observers, "all (counts, virial, dissipation) or none")
      ->check(CLI::IsMember({"all", "none"}));
  app.add_option("--collisions", o.collisions, "collisions timed per run (a tenth more settle first)");
  app.add_option("--repeats", o.repeats, "runs per point");
  app.add_option("--skin", o.skin, "neighbourhood skin, in diameters");
  app.add_option("--reorder", o.reorder, "events per particle between reorderings of the storage (0: never)");
  app.add_option("--growth-rate", o.growth_rate, "the packing's growth rate (--scaling: 1)");
  std::string look_ahead = "auto";
  app.add_option("--look-ahead", look_ahead,
                 "auto (on from N = " + std::to_string(kLookAheadFrom) + "), off, or OPEN,PARTNERS,FAR: buckets ahead")
      ->check([](const std::string& v) {
        int a, b, c;
        char x;
        return v == "auto" || v == "off" || std::sscanf(v.c_str(), "%d,%d,%d%c", &a, &b, &c, &x) == 3
                   ? std::string()
                   : std::string("auto, off or three integers OPEN,PARTNERS,FAR");
      });
  app.add_option("--chunk", o.chunk,
                 "events a run() call in the timed loop, each call writing the state back (0: one call; shear: the "
                 "larger of 65536 and 4 a particle)");
  app.add_flag("--scaling", scale, "the rate at N = 4000 ... 1000000 against N = 4000");
  CLI11_PARSE(app, argc, argv);
  if (look_ahead == "off") o.look_ahead = LookAhead{};
  else if (look_ahead != "auto") {
    LookAhead a;
    std::sscanf(look_ahead.c_str(), "%d,%d,%d", &a.open, &a.partners, &a.far);
    o.look_ahead = a;
  }
  o.settle = o.collisions / 10;
  const auto run = observers == "all" ? bench<AllObservers> : bench<ObserverSet<>>;
  if (scale) {
    (observers == "all" ? scaling<AllObservers> : scaling<ObserverSet<>>)(phi, rule == "walton", o);
    return 0;
  }
  if (n > 0) {
    run(n, phi, rule == "walton", o);
    return 0;
  }
  for (int size : {4000, 32000})
    for (double f : {0.5, 0.58}) run(size, f, false, o);
  run(4000, 0.565, true, o);
  return 0;
}
