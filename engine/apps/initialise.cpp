// initialise: a random packing at the scene's solid fraction (Lubachevsky-
// Stillinger), then the scene's initial velocities, written as init.h5; or
// the same packing taken from a store of shared ones (--packings).
#include <chrono>
#include <iostream>
#include <optional>

#include "granular/packing.hpp"
#include "granular/packing_store.hpp"
#include "granular/stage.hpp"
#include "granular/thermal.hpp"

using namespace granular;

int main(int argc, char** argv) {
  StageSpec spec{"initialise",
                 "Makes a random packing of the scene's grains at its solid fraction by a Lubachevsky-Stillinger "
                 "compression (between the still walls in a Couette cell), gives them Maxwell-Boltzmann velocities "
                 "at initialise.temperature (plus the linear shear profile in a Couette cell), and writes init.h5. "
                 "With --packings, a packing made there for the same packing keys (/seed, /geometry, "
                 "/grains/count, /grains/solid_fraction, /initialise) by this program is taken instead.",
                 "", false};
  spec.shares_packings = true;
  return run_stage(argc, argv, spec, [](const StageArgs& args, const Scene& scene) {
    const auto start = std::chrono::steady_clock::now();
    auto make = [&] {
      Packed p{make_world(scene), {}};
      auto last = start;
      p.report = compress(scene, p.world, [&](double phi) {
        auto now = std::chrono::steady_clock::now();
        if (now - last < std::chrono::seconds(5)) return;
        last = now;
        std::cerr << "initialise " << scene.name << ": solid fraction " << phi << " of " << scene.solid_fraction << "\n";
      });
      thermalise(scene, p.world);
      return p;
    };
    auto write = [&](const std::string& out, const Packed& p) {
      StageArgs to = args;
      to.out = out;
      write_output(to, scene, "initialise", [&](const h5::File& f) { write_packed(f, scene, p); });
    };
    std::optional<PackingStore> store;
    if (!args.packings.empty()) store.emplace(args.packings, scene);
    const bool shared = store && store->has();
    const Packed p = shared ? store->read(scene) : make();
    if (store && !shared) write(store->entry(), p);
    write(args.out, p);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "initialise " << scene.name << ": " << scene.count << " grains at solid fraction "
              << scene.solid_fraction << " in " << p.report.collisions << " collisions"
              << (shared ? " (the packing " + store->entry() + ")" : std::string()) << ", " << seconds
              << " s; largest overlap " << p.report.largest_overlap << " sigma -> " << args.out << "\n";
    return 0;
  });
}
