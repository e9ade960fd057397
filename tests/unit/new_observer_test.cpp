// A new measurement is one observer and one line in a set: here the mean
// number of collisions per grain per sample. Its series reaches run.h5 and its
// fields the checkpoint with no change to the recorder or the checkpoint code.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "granular/checkpoint.hpp"
#include "granular/recorder.hpp"
#include "granular/scene_observers.hpp"
#include "programs.hpp"
#include "support.hpp"

using namespace granular;
using namespace granular::testing;

namespace {

// The one new type: its hooks, its checkpoint fields, its series and their per-sample value.
struct CollisionsPerGrain : Observer {
  static constexpr const char* name = "collisions_per_grain";
  static constexpr std::array series{Series{"collisions_per_grain", "1"}};
  std::uint64_t met = 0, met_at_sample = 0;  // grains' collisions: a pair's counts for both
  template <class C>
  void on_pair(const C&) {
    met += 2;
  }
  template <class C>
  void on_wall(const C&) {
    ++met;
  }
  template <class C>
  void on_plane(const C&) {
    ++met;
  }
  template <class Self, class F>
  static void fields(Self& self, F&& f) {
    f("met", self.met);
    f("met_at_sample", self.met_at_sample);
  }
  std::array<double, 1> sample(const Sample& x) {
    const double mean = static_cast<double>(met - met_at_sample) / x.state.grains;
    met_at_sample = met;
    return {mean};
  }
};

// The line: a periodic scene's set, and the new observer.
using Set = ObserverSet<Counts, Virial, CollisionsPerGrain>;

Scene gas() {
  const nlohmann::json j = {{"name", "new-observer"},
                            {"seed", 3},
                            {"geometry", {{"kind", "periodic"}, {"box", {1.0, 1.0, 1.0}}}},
                            {"grains", {{"count", 200}, {"solid_fraction", 0.3}}},
                            {"initialise", {{"temperature", 1.0}}},
                            {"collision", {{"restitution", 1.0}}},
                            {"run", {{"end", {{"time", 1.0}}}, {"sample", {{"time", 0.05}}}, {"free_times", false}}}};
  return scene_from_json(j, "<test>");
}

}  // namespace

TEST(NewObserver, ItsSeriesIsRecordedAndItsFieldsCheckpointed) {
  const Scene scene = gas();
  World w = packed_world(scene);
  Engine<Smooth<ConstantRestitution>, Set> engine(w.geometry, w.state, {{1.0}}, std::nullopt, kDefaultSkin,
                                                  make_observers<Set>(scene, w.state));
  engine.start(0.0);
  const fs::path dir = scratch("new-observer");
  h5::File f = h5::File::create_growing((dir / "run.h5").string());
  Recorder recorder(scene, engine.observers);
  recorder.start_output(f);
  while (recorder.next_time() <= scene.end_time) {
    const double next = recorder.next_time();
    engine.run(next, scene.end_collisions, std::numeric_limits<std::uint64_t>::max());
    recorder.observe(next, engine.state(), engine.observers);
  }
  recorder.finish(engine.state(), engine.observers, engine.now());

  const auto per_grain = h5::read<double>(f, run_file::observable("collisions_per_grain") + "/value");
  const auto time = h5::read<double>(f, run_file::observable("collisions_per_grain") + "/time");
  ASSERT_EQ(per_grain.size(), 20u);  // one a sample, 0.05 s apart up to 1 s
  EXPECT_DOUBLE_EQ(time.back(), 1.0);
  const std::uint64_t pairs = engine.observers.get<Counts>().grain_grain;
  ASSERT_GT(pairs, 1000u);
  // Every collision in exactly one sample: the samples add up to the run's count.
  const double total = std::accumulate(per_grain.begin(), per_grain.end(), 0.0) * scene.count;
  EXPECT_NEAR(total, 2.0 * static_cast<double>(pairs), 1e-9 * pairs);
  for (const double x : per_grain) EXPECT_GT(x, 0.0);
  EXPECT_EQ(engine.observers.get<CollisionsPerGrain>().met_at_sample, 2 * pairs);  // the last sample is at the end

  // Its fields go to the checkpoint under its name and come back.
  h5::File ck = h5::File::create((dir / "checkpoint.h5").string());
  save_observers(ck, engine.observers);
  EXPECT_TRUE(ck.exists("/checkpoint/observers/collisions_per_grain/met"));
  Set loaded;
  load_observers(ck, loaded);
  EXPECT_EQ(loaded.get<CollisionsPerGrain>().met, 2 * pairs);
  EXPECT_EQ(loaded.get<CollisionsPerGrain>().met_at_sample, 2 * pairs);
  EXPECT_EQ(loaded.get<Counts>().grain_grain, pairs);
  fs::remove_all(dir);
}
