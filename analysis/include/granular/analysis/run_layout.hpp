#pragma once
// Where the measure stages find things in run.h5 and in the scene, in one place:
// element paths, time units, the box, and the analysis windows.
#include "granular/analysis/geometry.hpp"
#include "granular/h5.hpp"
#include "granular/scene.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <utility>

namespace granular::analysis::layout {

// Snapshots: full states at run.snapshots (H5MD element, time in seconds).
inline const std::string snapshots = "/particles/grains/position";
// The trajectory kept for displacements (run.trajectory); the first of the
// candidate elements that exists, else the snapshots.
std::string trajectory(const h5::File& run);
// Periodic images of an element's grains (same frames), or "" if absent.
std::string images_for(const h5::File& run, const std::string& position_element);
// Wall normal stress of "top" or "bottom": {time (t*), value (P*)}.
std::string wall_normal_stress(const std::string& wall);

}  // namespace granular::analysis::layout

namespace granular::analysis {

// The measurement box of a scene: x, y periodic; z too for periodic scenes.
Box box_of(const Scene& scene);

// Seconds per unit of the scene's analysis time (t* for Couette, 1 otherwise).
double seconds_per_unit(const Scene& scene);
// "t_star" or "s", for attributes and messages.
std::string time_unit(const Scene& scene);

// A [start, end] window (t* for Couette, seconds otherwise; null = everything)
// at JSON pointer `where`, returned in seconds. Throws InputError if start > end.
std::pair<double, double> window_seconds(const Scene& scene, const nlohmann::json& window, const std::string& where);

// The analysis section for one stage (analysis.gr, analysis.order, analysis.spectra).
const nlohmann::json& analysis_section(const Scene& scene, const std::string& key);

}  // namespace granular::analysis
