// engine-bench: collisions per CPU-second of the event loop, median of
// repeated runs, for elastic periodic gases and a rough Walton gas, and the
// memory per grain of the engine's arrays.
//   engine-bench [--n N] [--phi PHI] [--rule smooth|walton] [--observers all|none] [--collisions C] [--repeats R]
// The observers are, by default, all a gas's collisions can feed (counts,
// virial, dissipation); `none` times the bare loop.
// Without flags: the table (phi 0.5 and 0.58 at N = 4000 and 32000,
// Walton at phi 0.565). Under `valgrind --tool=callgrind --instr-atstart=no`
// only the timed loop is instrumented (docs/PERFORMANCE.md: simulated cache
// misses, repeatable where this machine's timings are not).
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <ctime>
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

Scene bench_scene(int n, double phi, bool rough) {
  nlohmann::json j = {{"name", "bench"},
                      {"seed", 1},
                      {"geometry", {{"kind", "periodic"}, {"box", {1.0, 1.0, 1.0}}}},
                      {"grains", {{"count", n}, {"solid_fraction", phi}}},
                      {"initialise", {{"temperature", 1.0}}}};
  if (rough) j["collision"] = {{"restitution", 0.93}, {"friction", 0.123}, {"beta0", 0.4}};
  return scene_from_json(j, "<bench>");
}

using AllObservers = ObserverSet<Counts, Virial, Dissipation>;

template <class Observers, class Rule>
double rate_once(const World& packed, Rule rule, std::uint64_t collisions, double skin, std::size_t& bytes) {
  World w = packed;
  Engine<Rule, Observers> engine(w.geometry, w.state, rule, std::nullopt, skin);
  engine.start(0.0);
  engine.run(kNever, collisions / 10, ~0ull);  // settle
  const std::uint64_t c0 = engine.stats.collisions;
  const EngineStats s0 = engine.stats;
  CALLGRIND_START_INSTRUMENTATION;
  const std::clock_t start = std::clock();
  engine.run(kNever, c0 + collisions, ~0ull);
  const double cpu = double(std::clock() - start) / CLOCKS_PER_SEC;
  CALLGRIND_STOP_INSTRUMENTATION;
  const State& s = w.state;
  bytes = sizeof(double) * (s.r.size() + s.v.size() + s.w.size() + s.t.size() + s.last_collision.size()) +
          sizeof(std::int32_t) * s.image.size() + sizeof(std::uint32_t) * s.counter.size() + engine.bytes();
  const double per = 1.0 / double(engine.stats.collisions - c0);
  std::size_t partners = 0;
  for (int i = 0; i < s.size(); ++i) partners += engine.neighbourhoods().of(i).size();
  std::fprintf(stderr, "  per collision: %.3f events, %.3f neighbourhood updates, %.3f stale; %.1f partners a list\n",
               per * double(engine.stats.events - s0.events),
               per * double(engine.stats.neighbourhood_updates - s0.neighbourhood_updates),
               per * double(engine.stats.stale - s0.stale), double(partners) / s.size());
  return (engine.stats.collisions - c0) / cpu;
}

template <class Observers>
void bench(int n, double phi, bool rough, std::uint64_t collisions, int repeats, double skin) {
  Scene scene = bench_scene(n, phi, rough);
  World packed = make_world(scene);  // one packing, timed runs from it
  compress(scene, packed);
  thermalise(scene, packed);
  std::vector<double> rates;
  std::size_t bytes = 0;
  for (int k = 0; k < repeats; ++k) {
    if (rough)
      rates.push_back(
          rate_once<Observers>(packed, Walton<ConstantRestitution>{{0.93}, 0.123, 0.4}, collisions, skin, bytes));
    else rates.push_back(rate_once<Observers>(packed, Smooth<ConstantRestitution>{{1.0}}, collisions, skin, bytes));
  }
  std::sort(rates.begin(), rates.end());
  std::printf("%-7s N=%-6d phi=%.3f  median %.3g collisions/CPU-s  (min %.3g, max %.3g, %d runs)  %.0f bytes/grain\n",
              rough ? "walton" : "smooth", n, phi, rates[rates.size() / 2], rates.front(), rates.back(), repeats,
              double(bytes) / n);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Engine benchmark: collisions per CPU-second (median of repeats) and bytes per grain.", "engine-bench");
  int n = 0, repeats = 5;
  double phi = 0.5, skin = kDefaultSkin;
  std::string rule = "smooth", observers = "all";
  std::uint64_t collisions = 5000000;
  app.add_option("--n", n, "grains (0: the standard table)");
  app.add_option("--phi", phi, "solid fraction");
  app.add_option("--rule", rule, "smooth or walton")->check(CLI::IsMember({"smooth", "walton"}));
  app.add_option("--observers", observers, "all (counts, virial, dissipation) or none")
      ->check(CLI::IsMember({"all", "none"}));
  app.add_option("--collisions", collisions, "collisions timed per run");
  app.add_option("--repeats", repeats, "runs per point");
  app.add_option("--skin", skin, "neighbourhood skin, in diameters");
  CLI11_PARSE(app, argc, argv);
  const auto run = observers == "all" ? bench<AllObservers> : bench<ObserverSet<>>;
  if (n > 0) {
    run(n, phi, rule == "walton", collisions, repeats, skin);
    return 0;
  }
  for (int size : {4000, 32000})
    for (double f : {0.5, 0.58}) run(size, f, false, collisions, repeats, skin);
  run(4000, 0.565, true, collisions, repeats, skin);
  return 0;
}
