#pragma once
// A file analysed or continued with another scene gives numbers in the wrong
// units (another wall speed: other frequencies) or of another system. Every
// stage that reads a file compares the scene stored in it
// (/parameters@scene_json) with the one it was given, over the keys the
// file depends on, and refuses the first that differs. The list, in one place:
//
//   init.h5 (initialise)   /seed, /geometry, /grains/count, /grains/solid_fraction,
//                          /initialise: what the packing and the first velocities
//                          follow from. One packing serves runs of any collision
//                          law, length and observers (the tradeoff sweep).
//   run.h5 (shear)         everything but /name (a label), /analysis (the
//                          measure stages' own settings) and /run (the run's
//                          length and observers: sample, snapshots, trajectory,
//                          free times, profile bins, checkpoint_seconds). An
//                          observer never changes the events, so a run is the
//                          same up to any common time whatever /run says.
#include <string>
#include <vector>

#include "granular/h5.hpp"
#include "granular/scene.hpp"

namespace granular {

// The JSON pointers compared for a file written by `stage`, and those left out.
struct SceneKeys {
  std::vector<std::string> compared;  // empty: everything but `ignored`
  std::vector<std::string> ignored;
};
SceneKeys scene_keys_of(const std::string& stage);

// The part of `scene` (its JSON) that a file written by `stage` depends on.
nlohmann::json scene_projection(const nlohmann::json& scene, const std::string& stage);

// Throws InputError naming the file, /parameters@scene_json, the first
// differing JSON pointer and both values. A file without a stored scene
// (none is written so) is left to the other checks.
void check_scene_matches(const h5::File& f, const std::string& stage, const Scene& scene);

}  // namespace granular
