#include "granular/world.hpp"

#include "granular/neighbourhoods.hpp"
#include "granular/scene_limits.hpp"

namespace granular {

static_assert(kSceneSkin == kDefaultSkin, "the scene's smallest side assumes the engine's neighbourhood skin");

std::mt19937_64 random_stream(const Scene& scene, Stream stream) {
  std::seed_seq seq{scene.seed, static_cast<std::uint64_t>(stream), std::uint64_t{0x6772616e}};
  return std::mt19937_64(seq);
}

World make_world(const Scene& scene) {
  World world;
  Geometry& g = world.geometry;
  g.box = scene.box;
  const double sigma = scene.diameter;
  int walls = 0;
  if (scene.couette()) {
    g.periodic = {true, true, false};
    g.planes = true;
    g.z_min = 0.5 * sigma;
    g.z_max = scene.box.z() - 0.5 * sigma;
    walls = 2 * scene.walls->nx * scene.walls->ny;
  }
  if (scene.lees_edwards()) g.slide_speed = scene.imposed_shear_rate * scene.box.z();
  State& s = world.state;
  s.resize(scene.count, walls, scene.collision.rough());
  s.diameter = sigma;
  if (scene.couette()) {
    // Each wall: a square lattice, each site displaced by up to +-jitter of
    // the spacing in x and y, centres in the wall plane.
    std::mt19937_64 rng = random_stream(scene, Stream::Walls);
    std::uniform_real_distribution<double> shift(-scene.walls->jitter, scene.walls->jitter);
    const int nx = scene.walls->nx, ny = scene.walls->ny;
    const double ax = scene.box.x() / nx, ay = scene.box.y() / ny;
    int i = s.grains;
    for (int side = 0; side < 2; ++side) {
      for (int iy = 0; iy < ny; ++iy) {
        for (int ix = 0; ix < nx; ++ix, ++i) {
          double x = (ix + 0.5 + shift(rng)) * ax, y = (iy + 0.5 + shift(rng)) * ay;
          s.r.col(i) = Vec3(x, y, side == 0 ? 0.0 : scene.box.z());
        }
      }
    }
    set_wall_motion(scene, world, true);
  }
  return world;
}

void set_wall_motion(const Scene& scene, World& world, bool moving) {
  if (!scene.couette()) return;
  const double U = moving ? scene.walls->speed : 0.0;
  Geometry& g = world.geometry;
  g.wall_velocity = {Vec3(-U, 0, 0), Vec3(U, 0, 0)};
  State& s = world.state;
  for (int i = s.grains; i < s.size(); ++i)
    s.v.col(i) = s.r(2, i) > 0.5 * scene.box.z() ? g.wall_velocity[1] : g.wall_velocity[0];
}

}  // namespace granular
