#include "granular/initial_check.hpp"

#include <cmath>

#include "granular/engine.hpp"
#include "granular/error.hpp"
#include "granular/thermal.hpp"

namespace granular {
namespace {

// A velocity component this many thermal speeds from the initial profile has
// probability e^-800 under initialise's Maxwell-Boltzmann draw.
constexpr double kThermalSpeeds = 40;

}  // namespace

void check_initial_world(const Scene& scene, const World& world, const std::string& file) {
  const State& s = world.state;
  const Geometry& g = world.geometry;
  const double sigma = s.diameter, tol = kInitialOverlap * sigma;
  const std::string positions = file + ": /particles/grains/position/value: grain ";
  for (int i = 0; i < s.grains; ++i) {
    const Vec3 r = s.r.col(i);
    for (int d = 0; d < 3; ++d) {
      const bool walled = d == 2 && g.planes;
      const double lo = walled ? g.z_min : 0.0, hi = walled ? g.z_max : g.box[d];
      if (r[d] < lo - tol || r[d] > hi + tol)
        throw InputError(positions + std::to_string(i) + " at " + "xyz"[d] + " = " + shown(r[d]) + " is outside " +
                         (walled ? "the backstops [" : "the cell [") + shown(lo) + ", " + shown(hi) +
                         "]; expected every grain centre inside the cell");
    }
  }
  for (int i = s.grains; i < s.size(); ++i) {
    const Vec3 r = s.r.col(i);
    const double plane = i - s.grains < s.walls() / 2 ? 0.0 : g.box.z();
    if (r.z() != plane || r.x() < 0 || r.x() > g.box.x() || r.y() < 0 || r.y() > g.box.y())
      throw InputError(file + ": /particles/walls/position/value: hemisphere " + std::to_string(i - s.grains) + " at (" +
                       shown(r.x()) + ", " + shown(r.y()) + ", " + shown(r.z()) + ") is not in its wall plane z = " +
                       shown(plane) + " inside the cell; expected the walls initialise placed");
  }
  // Pairs closer than sigma, found through cells one diameter wide.
  CellGrid cells = make_cells(g, sigma, sigma, s.size());
  for (int i = 0; i < s.size(); ++i) cells.insert(i, cells.locate(s.r.col(i)));
  for (int i = 0; i < s.grains; ++i) {
    cells.for_neighbours(cells.cell_of(i), [&](int j, const Vec3&, int) {
      if (j == i || (j < s.grains && j < i)) return;
      const double d = g.minimum_image(Vec3(s.r.col(i) - s.r.col(j))).norm();
      if (d < sigma - tol)
        throw InputError(
            positions + std::to_string(i) + " overlaps " +
            (j < s.grains ? "grain " + std::to_string(j) : "wall hemisphere " + std::to_string(j - s.grains)) + " by " +
            shown((sigma - d) / sigma) + " of a diameter; expected grains apart by at least their diameter");
    });
  }
  const double thermal = std::sqrt(scene.temperature);
  const double speed_scale = thermal + (scene.walls ? scene.walls->speed : 0.0);
  for (int i = 0; i < s.grains; ++i) {
    Vec3 u = s.v.col(i);
    u.x() -= shear_profile(scene, s.r(2, i));
    if (u.cwiseAbs().maxCoeff() > kThermalSpeeds * thermal + 1e-9 * speed_scale)
      throw InputError(file + ": /particles/grains/velocity/value: grain " + std::to_string(i) + " moves " +
                       shown(u.norm()) + " from the initial profile, over " + shown(kThermalSpeeds) +
                       " thermal speeds sqrt(/initialise/temperature) = " + shown(thermal) +
                       "; expected velocities as initialise draws them");
  }
}

}  // namespace granular
