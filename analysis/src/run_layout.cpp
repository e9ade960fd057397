#include "granular/analysis/run_layout.hpp"

#include "granular/error.hpp"

#include <limits>

namespace granular::analysis {
namespace layout {

std::string wall_normal_stress(const std::string& wall) { return "/observables/wall_normal_stress/" + wall; }

}  // namespace layout

Box box_of(const Scene& scene) {
  Box box;
  box.length = scene.box;
  box.periodic = {true, true, !scene.couette()};
  return box;
}

std::string time_unit(const Scene& scene) { return scene.has_t_star() ? "t_star" : "s"; }

std::pair<double, double> window_of(const Scene& scene, const nlohmann::json& window, const std::string& where) {
  if (window.is_null()) return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  const double lo = window.at(0).get<double>(), hi = window.at(1).get<double>();
  if (lo > hi)
    throw InputError(scene.file + ": " + where + ": start after end; expected [start, end] in " + time_unit(scene));
  return {lo, hi};
}

const nlohmann::json& analysis_section(const Scene& scene, const std::string& key) {
  return scene.json.at("analysis").at(key);
}

}  // namespace granular::analysis
