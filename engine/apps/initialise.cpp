// initialise: a random packing at the scene's solid fraction (Lubachevsky-
// Stillinger), then the scene's initial velocities, written as init.h5.
#include <chrono>
#include <iostream>

#include "granular/h5md_io.hpp"
#include "granular/packing.hpp"
#include "granular/stage.hpp"
#include "granular/thermal.hpp"

using namespace granular;

int main(int argc, char** argv) {
  StageSpec spec{"initialise",
                 "Makes a random packing of the scene's grains at its solid fraction by a Lubachevsky-Stillinger "
                 "compression (between the still walls in a Couette cell), gives them Maxwell-Boltzmann velocities "
                 "at initialise.temperature (plus the linear shear profile in a Couette cell), and writes init.h5.",
                 "", false};
  return run_stage(argc, argv, spec, [](const StageArgs& args, const Scene& scene) {
    const auto start = std::chrono::steady_clock::now();
    World world = make_world(scene);
    auto last = start;
    PackingReport report = compress(scene, world, [&](double phi) {
      auto now = std::chrono::steady_clock::now();
      if (now - last < std::chrono::seconds(5)) return;
      last = now;
      std::cerr << "initialise " << scene.name << ": solid fraction " << phi << " of " << scene.solid_fraction << "\n";
    });
    thermalise(scene, world);
    write_output(args, scene, "initialise", [&](const h5::File& f) {
      write_state_frame(f, scene, world.state, 0.0, 0.0);
      h5::make_group(f, "/packing");
      h5::write_attr(f, "/packing", "collisions", static_cast<std::int64_t>(report.collisions));
      h5::write_attr(f, "/packing", "largest_overlap", report.largest_overlap);
      h5::write_attr(f, "/packing", "rescales", static_cast<std::int64_t>(report.rescales));
    });
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "initialise " << scene.name << ": " << scene.count << " grains at solid fraction "
              << scene.solid_fraction << " in " << report.collisions << " collisions, " << seconds
              << " s; largest overlap " << report.largest_overlap << " sigma -> " << args.out << "\n";
    return 0;
  });
}
