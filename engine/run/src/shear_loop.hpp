#pragma once
// The shear stage's loop for one engine type, a template over the rule, the
// observer set and the images (fixed or Lees-Edwards): run_rule<Rule> compiles the six
// engines of one rule. Each rule's are explicitly instantiated in a
// translation unit of their own (shear_rule_*.cpp), so a parallel build
// compiles them side by side; shear_run.cpp picks one at run time.
#include <cmath>
#include <csignal>
#include <ctime>
#include <filesystem>
#include <iostream>

#include "granular/checkpoint.hpp"
#include "granular/checkpoint_check.hpp"
#include "granular/error.hpp"
#include "granular/h5md_io.hpp"
#include "granular/initial_check.hpp"
#include "granular/progress.hpp"
#include "granular/rules.hpp"
#include "granular/scene_limits.hpp"
#include "granular/scene_match.hpp"
#include "granular/scene_observers.hpp"
#include "shear_engines.hpp"

namespace granular::shear_detail {

inline double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Inelastic collapse: infinitely many collisions in a finite time. Over
// windows of collisions, the collision rate per unit simulated time is
// compared with the lowest rate seen; a 1e4-fold rise, or time that no
// longer advances, is a stall.
class StallDetector {
 public:
  explicit StallDetector(int grains) : window_(std::max<std::uint64_t>(100000, 50ull * grains)) {}
  // Returns a description of the stall, or an empty string.
  std::string check(std::uint64_t collisions, double t) {
    if (collisions < mark_collisions_ + window_) return {};
    const double dt = t - mark_time_;
    const double rate = (collisions - mark_collisions_) / dt;
    std::string stall;
    if (!(dt > 0)) stall = "simulated time stopped advancing";
    else if (lowest_rate_ > 0 && rate > 1e4 * lowest_rate_)
      stall = "collisions per unit time rose " + std::to_string(rate / lowest_rate_) + "-fold";
    if (dt > 0 && (lowest_rate_ == 0 || rate < lowest_rate_)) lowest_rate_ = rate;
    mark_collisions_ = collisions;
    mark_time_ = t;
    return stall;
  }

 private:
  std::uint64_t window_, mark_collisions_ = 0;
  double mark_time_ = 0, lowest_rate_ = 0;
};

// The opposite of a stall, for runs that end only by collisions: no event
// left at all (grains at rest, or alone), or so many events since the last
// collision (cell crossings, a lone grain drifting along a wall) that the
// grains evidently no longer meet. A gas makes a collision every few events
// per grain; the threshold is a thousand times that.
class IdleDetector {
 public:
  IdleDetector(const Scene& scene, int particles)
      : active_(!std::isfinite(scene.end_time)), limit_(std::max<std::uint64_t>(10000000, 1000ull * particles)) {}
  template <class Engine>
  std::string check(const Engine& engine) {
    if (!active_) return {};
    if (engine.next_time() == kNever) return "no event can happen any more";
    if (engine.stats.collisions != collisions_) {
      collisions_ = engine.stats.collisions;
      events_ = engine.stats.events;
      return {};
    }
    if (engine.stats.events - events_ < limit_) return {};
    return "no collision in " + std::to_string(engine.stats.events - events_) + " events: the grains no longer meet";
  }

 private:
  bool active_;
  std::uint64_t limit_, collisions_ = 0, events_ = 0;
};

// From where the engine is to the end of the run, into `f`; returns 0 at the
// end (the file finished), 128 + signal when stopped by one after a checkpoint.
template <class Engine>
int run_loop(const StageArgs& args, const Scene& scene, Engine& engine, Recorder& recorder, h5::File& f,
             AtomicOutput& out, const std::string& checkpoint, double cpu_before) {
  const State& state = engine.state();
  const std::string scene_json = scene.json.dump();
  const double cpu_start = cpu_seconds();
  auto cpu_total = [&] { return cpu_before + cpu_seconds() - cpu_start; };

  g_signal = 0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const double per_unit = scene.seconds_per_t_star();
  Progress progress("shear " + scene.name, scene.end_time / per_unit, scene.end_collisions,
                    scene.has_t_star() ? "t*" : "t/s");
  StallDetector stall(state.grains);
  IdleDetector idle(scene, state.size());
  auto last_checkpoint = std::chrono::steady_clock::now();
  // Each run() call writes the state back, N records at random: at least 4 events a particle a
  // call keep that below 1 % of the time (65536 events a call cost 0.92 of the rate at N = 256000).
  const std::uint64_t chunk = std::max<std::uint64_t>(1 << 16, 4ull * static_cast<std::uint64_t>(state.size()));

  while (true) {
    const double next = recorder.next_time();
    const double until = std::min(next, scene.end_time);
    // Chunks end at multiples of `chunk` events, so a resumed run checks where an uninterrupted one does.
    const StopReason reason = engine.run(until, scene.end_collisions, chunk - engine.stats.events % chunk);
    if (reason == StopReason::Collisions) break;
    // A run that ends only by collisions would wait for ever where none can come.
    if (const std::string why = idle.check(engine); !why.empty()) {
      std::cerr << "shear " << scene.name << ": " << why << "; ending at t = " << engine.now() << " s after "
                << engine.stats.collisions << " collisions, short of /run/end/collisions\n";
      break;
    }
    if (reason == StopReason::Time) {
      if (until >= next) recorder.observe(until, state, engine.observers);
      if (until >= scene.end_time) break;
    }
    if (const std::string why = stall.check(engine.stats.collisions, engine.now()); !why.empty()) {
      std::error_code ec;
      std::filesystem::remove(checkpoint, ec);
      out.keep_on_failure(false);
      const std::string at = ": /collision/tc: inelastic collapse at t = " + std::to_string(engine.now()) + " s (" +
                             why + ")";
      if (scene.collision.tc)  // the TC model is on already: it needs a longer time
        throw InputError(scene.file + at + " with the TC model's tc = " + shown(*scene.collision.tc) +
                         " s; expected a longer collision.tc, or a higher /collision/restitution");
      throw InputError(scene.file + at + "; expected collision.tc, the TC model's time (e.g. 1e-6 s), to run on");
    }
    if (!std::isfinite(scene.end_time))
      check_record_growth(scene, engine.now(), engine.stats.collisions);  // a count has no size up front
    progress.update(engine.now() / per_unit, engine.stats.collisions);
    const bool due = std::chrono::steady_clock::now() - last_checkpoint >
                     std::chrono::duration<double>(scene.checkpoint_seconds);
    if (due || g_signal) {
      // The output first, on disk, then the checkpoint that counts it.
      recorder.flush();
      f.flush();
      save_checkpoint(checkpoint, scene_json, engine, recorder, cpu_total());
      out.keep_on_failure(true);
      last_checkpoint = std::chrono::steady_clock::now();
      if (g_signal) {
        progress.finish();
        std::cerr << "shear " << scene.name << ": stopped by signal " << g_signal << " at t = " << engine.now()
                  << " s; checkpoint in " << checkpoint << "; run again with --resume to go on\n";
        return 128 + g_signal;
      }
    }
  }
  progress.update(engine.now() / per_unit, engine.stats.collisions, true);
  progress.finish();

  recorder.finish(state, engine.observers, engine.now());
  h5::write_attr(f, "/parameters", "cpu_seconds", cpu_total());
  h5::write_attr(f, "/parameters", "events", static_cast<std::int64_t>(engine.stats.events));
  h5::write_attr(f, "/parameters", "neighbourhood_updates",
                 static_cast<std::int64_t>(engine.stats.neighbourhood_updates));
  h5::write_attr(f, "/parameters", "stale_events", static_cast<std::int64_t>(engine.stats.stale));
  seal(f, "/parameters");  // last: over everything written, as write_output does
  f.finish();  // a full disk shows here, before the rename
  std::cerr << "shear " << scene.name << ": " << engine.stats.collisions << " collisions to t = " << engine.now()
            << " s in " << cpu_total() << " CPU s (" << engine.stats.collisions / std::max(cpu_total(), 1e-9)
            << " collisions/s) -> " << args.out << "\n";
  return 0;
}

template <class Observers, class Images, class Rule>
int run_with(const StageArgs& args, const Scene& scene, Rule rule) {
  h5::File input = open_input(args.in, "initialise");
  World world = read_initial_world(scene, input);
  check_scene_matches(input, "initialise", scene);
  check_initial_world(scene, world, args.in);
  input.close();
  State& state = world.state;
  Engine<Rule, Observers, Images> engine(world.geometry, state, rule, scene.collision.tc, kDefaultSkin,
                                         make_observers<Observers>(scene, state));
  Recorder recorder(scene, engine.observers);
  const std::string checkpoint = checkpoint_path(args.out);
  remove_leftovers(checkpoint, kCheckpointWriting);  // of killed runs: we hold the output's lock
  const std::string scene_json = scene.json.dump();
  double cpu_before = 0;
  const bool resuming = args.resume && std::filesystem::exists(checkpoint);
  if (resuming) {
    check_checkpoint(checkpoint, scene, state);  // before any use: a refused one stays where it is
    cpu_before = load_checkpoint(checkpoint, scene_json, engine, state, recorder);
    std::cerr << "shear " << scene.name << ": resuming at t = " << engine.now() << " s from " << checkpoint << "\n";
  } else {
    if (args.resume)
      std::cerr << "shear " << scene.name << ": --resume: no checkpoint at " << checkpoint << "; starting from t = 0\n";
    std::error_code ec;
    std::filesystem::remove(checkpoint, ec);  // it counted a history that goes now
    engine.start(0.0);
  }
  // The output grows while the run goes (docs/FORMAT.md): a new temporary, or
  // the one the checkpoint was taken of, under the name its first writer gave it.
  const std::string adopted = resuming
                                  ? (std::filesystem::path(args.out).parent_path() / recorder.output_name()).string()
                                  : "";
  if (resuming && !std::filesystem::is_regular_file(adopted))
    throw InputError(checkpoint + ": the run it was taken of, " + adopted +
                     ", is missing; expected it beside the checkpoint (remove the checkpoint to start again)");
  AtomicOutput out = resuming ? AtomicOutput(args.out, adopted) : AtomicOutput(args.out);
  remove_leftovers(args.out, ".tmp-", adopted);  // killed runs' others: we hold the output's lock
  out.keep_on_failure(resuming);
  h5::File f = resuming ? h5::File::open_growing(out.temporary()) : h5::File::create_growing(out.temporary());
  try {
    if (resuming) {
      recorder.resume_output(f);
    } else {
      write_provenance(f, scene, "shear", args.in);
      recorder.start_output(f);
    }
    const int code = run_loop(args, scene, engine, recorder, f, out, checkpoint, cpu_before);
    if (code != 0) return code;
  } catch (const OutputError& e) {
    f.abandon();  // as at the last flush, which the checkpoint counted
    const std::string what = e.what();
    if (what.find(checkpoint) != std::string::npos || !std::filesystem::exists(checkpoint)) throw;
    throw OutputError(what + "; the last checkpoint is intact in " + checkpoint + ", --resume goes on from it");
  } catch (...) {
    f.abandon();
    throw;
  }
  out.commit();
  std::error_code ec;
  std::filesystem::remove(checkpoint, ec);
  return 0;
}

template <class Rule>
int run_rule(const StageArgs& args, const Scene& scene, Rule rule) {
  return with_observers(scene,
                        [&]<class Observers, class Images>(std::type_identity<Observers>, std::type_identity<Images>) {
                          return run_with<Observers, Images>(args, scene, rule);
                        });
}

}  // namespace granular::shear_detail
