#include "granular/analysis/run_layout.hpp"

#include "granular/error.hpp"

#include <limits>

namespace granular::analysis {
namespace layout {

std::string trajectory(const h5::File& run) {
  // shear's trajectory element; FORMAT.md names it (these cover the candidates).
  for (const char* element : {"/particles/trajectory/position", "/particles/grains_trajectory/position",
                              "/particles/grains/trajectory"})
    if (run.exists(std::string(element) + "/value")) return element;
  return snapshots;
}

std::string images_for(const h5::File& run, const std::string& position_element) {
  const std::size_t slash = position_element.rfind('/');
  const std::string image = position_element.substr(0, slash) + "/image";
  return run.exists(image + "/value") ? image : std::string();
}

std::string wall_normal_stress(const std::string& wall) { return "/observables/wall_normal_stress/" + wall; }

}  // namespace layout

Box box_of(const Scene& scene) {
  Box box;
  box.length = scene.box;
  box.periodic = {true, true, !scene.couette()};
  return box;
}

double seconds_per_unit(const Scene& scene) { return scene.has_t_star() ? scene.seconds_per_t_star() : 1.0; }

std::string time_unit(const Scene& scene) { return scene.has_t_star() ? "t_star" : "s"; }

std::pair<double, double> window_seconds(const Scene& scene, const nlohmann::json& window, const std::string& where) {
  if (window.is_null()) return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const double unit = seconds_per_unit(scene);
  const double lo = window.at(0).get<double>() * unit, hi = window.at(1).get<double>() * unit;
  if (lo > hi)
    throw InputError(scene.file + ": " + where + ": start after end; expected [start, end] in " + time_unit(scene));
  return {lo, hi};
}

const nlohmann::json& analysis_section(const Scene& scene, const std::string& key) {
  return scene.json.at("analysis").at(key);
}

}  // namespace granular::analysis
