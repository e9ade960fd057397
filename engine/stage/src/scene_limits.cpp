#include "granular/scene_limits.hpp"

#include <algorithm>
#include <cmath>

#include "granular/error.hpp"

namespace granular {
namespace {

std::string bytes(double b) {
  return b >= 1e9 ? shown(b / 1e9, 4) + " GB" : b >= 1e6 ? shown(b / 1e6, 4) + " MB" : shown(b, 4) + " B";
}

// In the scene's own unit: t* where it has one, seconds otherwise.
std::string span(const Scene& scene, double seconds) {
  return scene.has_t_star() ? shown(seconds / scene.seconds_per_t_star(), 4) + " t*" : shown(seconds, 4) + " s";
}

// Bytes per grain of one snapshot: position, velocity (and spin) as doubles, image as int32.
double snapshot_bytes(const Scene& scene) { return (scene.collision.rough() ? 72.0 : 48.0) + 12.0; }

// What the run has recorded by T, refused beyond the bounds; `by` says how T was found.
void check_until(const Scene& scene, double T, const std::string& by) {
  const std::string& file = scene.file;
  const double samples = std::floor(T / scene.sample_interval);
  if (samples > kMostSamples)
    throw InputError(file + ": /run/sample: one sample every " + span(scene, scene.sample_interval) + " is " +
                     shown(samples, 4) + " samples " + by + "; expected at most " + shown(kMostSamples, 4) +
                     " (an interval of at least " + span(scene, T / kMostSamples) + ")");
  if (scene.trajectory_interval) {
    const double frames = std::floor(T / *scene.trajectory_interval) + 1;
    const double size = frames * scene.count * 12.0;  // float32 x 3
    if (size > kMostRecordBytes)
      throw InputError(file + ": /run/trajectory: a frame every " + span(scene, *scene.trajectory_interval) + " is " +
                       shown(frames, 4) + " frames of " + std::to_string(scene.count) + " grains, " + bytes(size) +
                       " " + by + "; expected at most " + bytes(kMostRecordBytes) + " (an interval of at least " +
                       span(scene, T * scene.count * 12.0 / kMostRecordBytes) + ")");
  }
}

}  // namespace

void refuse_endless(const Scene& scene) {
  const double budget = scene.max_collisions_per_grain * scene.count;
  if (budget > kMostPackingCollisions)
    throw InputError(scene.file + ": /initialise/max_collisions_per_grain: " + shown(scene.max_collisions_per_grain, 4) +
                     " for " + std::to_string(scene.count) + " grains is a budget of " + shown(budget, 4) +
                     " collisions; expected at most " + shown(kMostPackingCollisions, 4) + " in all");
  double taken = 0;
  for (double t : scene.snapshot_times) taken += t <= scene.end_time;
  const double size = taken * scene.count * snapshot_bytes(scene);
  if (size > kMostRecordBytes)
    throw InputError(scene.file + ": /run/snapshots: " + shown(taken, 4) + " snapshots of " + std::to_string(scene.count) +
                     " grains are " + bytes(size) + "; expected at most " + bytes(kMostRecordBytes));
  if (std::isfinite(scene.end_time)) check_until(scene, scene.end_time, "over /run/end");
}

void check_record_growth(const Scene& scene, double T, std::uint64_t collisions) {
  check_until(scene, T, "by t = " + shown(T, 4) + " s");
  const double samples = std::floor(T / scene.sample_interval);
  if (samples > 1e6 && samples > kSamplesPerCollision * static_cast<double>(collisions))
    throw InputError(scene.file + ": /run/sample: " + shown(samples, 4) + " samples for " + std::to_string(collisions) +
                     " collisions by t = " + shown(T, 4) + " s (an interval of " + span(scene, scene.sample_interval) +
                     "), on the way to " + shown(kMostSamples, 4) +
                     " before /run/end/collisions; expected an interval of at least " +
                     span(scene, T / std::max(1.0, static_cast<double>(collisions))) + " (one per collision)");
}

}  // namespace granular
