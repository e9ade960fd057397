// measure-order: bond order, crystalline grains and the mean square displacement
// of crystalline and fluid grains, written as order.h5.
#include "granular/analysis/displacement.hpp"
#include "granular/analysis/frame_order.hpp"
#include "granular/analysis/h5md_frames.hpp"
#include "granular/analysis/msd_record.hpp"
#include "granular/analysis/order_record.hpp"
#include "granular/analysis/run_layout.hpp"
#include "granular/error.hpp"
#include "granular/stage.hpp"

#include <algorithm>
#include <iostream>

using namespace granular;
using namespace granular::analysis;

namespace {

OrderOptions options_of(const Scene& scene, const nlohmann::json& cfg) {
  OrderOptions o;
  o.l = cfg["l"].get<std::vector<int>>();
  o.neighbours = cfg["neighbours"].get<int>();
  if (!cfg["cutoff_star"].is_null()) o.cutoff = cfg["cutoff_star"].get<double>() * scene.diameter / 2;
  o.crystal = {cfg["crystal_dot"].get<double>(), cfg["crystal_bonds"].get<int>()};
  if (!o.cutoff && o.neighbours >= scene.count)
    throw InputError(scene.file + ": /analysis/order/neighbours: " + std::to_string(o.neighbours) + " nearest of " +
                     std::to_string(scene.count) + " grains (/grains/count); expected fewer than the grains");
  // Bonds beyond half a periodic side would meet a grain's own images.
  const double half = 0.5 * (scene.couette() ? std::min(scene.box.x(), scene.box.y()) : scene.box.minCoeff());
  if (o.cutoff && *o.cutoff > half)
    throw InputError(scene.file + ": /analysis/order/cutoff_star: " + std::to_string(*o.cutoff / (scene.diameter / 2)) +
                     " is beyond half the shortest periodic side; expected at most " +
                     std::to_string(half / (scene.diameter / 2)));
  if (o.crystal.bonds > o.neighbours && !o.cutoff)
    throw InputError(scene.file + ": /analysis/order/crystal_bonds: " + std::to_string(o.crystal.bonds) +
                     " exceeds /analysis/order/neighbours; expected at most the bonds a grain has");
  return o;
}

}  // namespace

int main(int argc, char** argv) {
  const StageSpec spec{
      "measure-order",
      "Steinhardt bond order (q_lm over the bonds to the 12 nearest neighbours, Q_l, W_l-hat with exact "
      "Wigner 3j) and ten Wolde-Frenkel crystalline grains for the snapshots of run.h5 inside "
      "analysis.order.window; the crystal region's invariants (the paper's W4..W10), its z extent, the centres "
      "coloured by crystallinity (Fig 9), and <dZ*^2>(tau*) of crystalline and fluid grains from the "
      "trajectory (Fig 10) with one fluid grain's path (its inset). See docs/ANALYSIS.md.",
      "shear"};
  return run_stage(argc, argv, spec, [](const StageArgs& args, const Scene& scene) {
    const h5::File in = open_input(args.in, "shear");
    check_run_matches(in, scene);
    const auto& cfg = analysis_section(scene, "order");
    const auto [lo, hi] = window_of(scene, cfg["window"], "/analysis/order/window");
    const OrderAnalysis analyse(options_of(scene, cfg));
    const Box box = box_of(scene);

    // Bond order of every snapshot in the window.
    const H5mdFrames snaps(in, layout::snapshots);
    const std::vector<long> use = snaps.within(lo, hi);
    if (use.empty())
      throw InputError(scene.file + ": /analysis/order/window: no snapshot of " + args.in +
                       " inside it; expected a window holding one of run.snapshots");
    OrderAccumulator order(analyse, scene);
    for (long k : use) order.add(snaps.time()[static_cast<std::size_t>(k)], snaps.read_in(k, box), box);

    // Displacements from the trajectory: classes at each origin from its own frame.
    const MsdSummary msd = measure_msd(in, analyse, scene, box, lo, hi, cfg["msd_origins"].get<int>());

    write_output(args, scene, "measure-order", [&](const h5::File& f) {
      order.write(f);
      write_msd(f, msd, scene);
    });
    std::cerr << "measure-order " << scene.name << ": " << use.size() << " snapshots, " << order.summary() << "; "
              << msd.origins.size() << " MSD origins over " << msd.frames << " trajectory frames -> " << args.out
              << "\n";
    return 0;
  });
}
