#include "granular/packing.hpp"

#include <cmath>
#include <sstream>

#include "granular/engine.hpp"
#include "granular/error.hpp"

namespace granular {

void require_packable(const Scene& scene) {
  if (scene.free_volume_fraction < kRandomClosePacking) return;
  std::ostringstream why;
  why.precision(6);
  why << scene.file << ": /grains/solid_fraction: the grains would fill " << scene.free_volume_fraction
      << " of the free volume, at or above random close packing (" << kRandomClosePacking
      << "): unreachable; expected a lower solid fraction";
  throw InputError(why.str());
}

PackingReport compress(const Scene& scene, World& world, const std::function<void(double)>& progress) {
  require_packable(scene);
  State& s = world.state;
  const double sigma = scene.diameter;
  set_wall_motion(scene, world, false);

  // Random points; in a Couette cell between the backstops.
  std::mt19937_64 rng = random_stream(scene, Stream::Positions);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Geometry& g = world.geometry;
  for (int i = 0; i < s.grains; ++i) {
    for (int d = 0; d < 3; ++d) s.r(d, i) = unit(rng) * g.box[d];
    if (g.planes) s.r(2, i) = g.z_min + unit(rng) * (g.z_max - g.z_min);
  }
  // Thermal speed sigma per unit time: the growth rate is in sigma per thermal time.
  std::mt19937_64 vrng = random_stream(scene, Stream::PackingVelocities);
  std::normal_distribution<double> normal(0.0, sigma);
  for (int i = 0; i < s.grains; ++i) s.v.col(i) = Vec3(normal(vrng), normal(vrng), normal(vrng));
  if (s.grains > 1) s.v.leftCols(s.grains).colwise() -= Vec3(s.v.leftCols(s.grains).rowwise().mean());
  const double T0 = sigma * sigma;
  s.t.setZero();

  const double rate = scene.growth_rate * sigma;  // d sigma / dt
  const double t_end = sigma / rate;
  Engine<Smooth<ConstantRestitution>> engine(g, s, Smooth<ConstantRestitution>{{1.0}});
  engine.set_growth(0.0, rate);
  engine.start(0.0);

  PackingReport report;
  const auto budget = static_cast<std::uint64_t>(scene.max_collisions_per_grain * s.grains);
  const std::uint64_t chunk = 20 * static_cast<std::uint64_t>(s.size()) + 1000;
  while (engine.run(t_end, budget, chunk) != StopReason::Time) {
    if (engine.stats.collisions >= budget) {
      const double reached = scene.solid_fraction * std::pow(engine.contact_distance() / sigma, 3);
      throw InputError(scene.file + ": /grains/solid_fraction: the compression jammed at " + std::to_string(reached) +
                       " before reaching " + std::to_string(scene.solid_fraction) + " (" + std::to_string(budget) +
                       " collisions): unreachable; expected a lower value, or a larger "
                       "/initialise/max_collisions_per_grain");
    }
    // The growth heats the gas: bring it back to T0 now and then.
    const double T = s.grains ? s.v.leftCols(s.grains).squaredNorm() / (3.0 * s.grains) : T0;
    if (T > 1.5 * T0) {
      engine.rescale(std::sqrt(T0 / T));
      ++report.rescales;
    }
    if (progress) progress(scene.solid_fraction * std::pow(engine.contact_distance() / sigma, 3));
  }
  // Everyone to the end of the compression, in the box (the shear profile follows from the z a
  // grain has there); the run's clock starts at 0 there.
  for (int i = 0; i < s.size(); ++i) {
    s.r.col(i) = s.position_at(i, t_end);
    g.wrap(s.r.col(i), s.image.col(i));
  }
  s.t.setZero();
  s.v.leftCols(s.grains).setZero();
  report.collisions = engine.stats.collisions;
  report.largest_overlap = largest_overlap(world, sigma, 0.0);
  set_wall_motion(scene, world, true);
  return report;
}

double largest_overlap(const World& world, double sigma, double T) {
  const State& s = world.state;
  const Geometry& g = world.geometry;
  CellGrid cells = make_cells(g, sigma, sigma, s.size());
  for (int i = 0; i < s.size(); ++i) cells.insert(i, cells.locate(s.position_at(i, T)));
  double worst = 0;
  for (int i = 0; i < s.grains; ++i) {
    cells.for_neighbours(cells.cell_of(i), [&](int j, const Vec3&, int) {
      if (j == i || (j < s.grains && j < i)) return;
      const double d = g.minimum_image(s.position_at(i, T) - s.position_at(j, T)).norm();
      worst = std::max(worst, (sigma - d) / sigma);
    });
    const double z = s.position_at(i, T).z();
    if (g.planes) worst = std::max({worst, (g.z_min - z) / sigma, (z - g.z_max) / sigma});
  }
  return worst;
}

}  // namespace granular
