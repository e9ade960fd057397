// measure-gr: g(r*) of the snapshots in analysis.gr.window, written as gr.h5.
#include "granular/analysis/h5md_frames.hpp"
#include "granular/analysis/rdf.hpp"
#include "granular/analysis/run_layout.hpp"
#include "granular/error.hpp"
#include "granular/stage.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

using namespace granular;
using namespace granular::analysis;

int main(int argc, char** argv) {
  const StageSpec spec{
      "measure-gr",
      "Radial distribution function g(r*), r* = r/R, of the snapshots of run.h5 inside analysis.gr.window, "
      "averaged over them. A walled slab uses the exact normalisation (the part of each shell inside the slab "
      "the centres occupy); a periodic box the ordinary one (docs/ANALYSIS.md). Writes /rdf/{r_star,g,mean_count} "
      "and the last frame's centres (/projection) for the inset of Fig 1.",
      "shear"};
  return run_stage(argc, argv, spec, [](const StageArgs& args, const Scene& scene) {
    const h5::File in = open_input(args.in, "shear");
    check_run_matches(in, scene);
    const auto& cfg = analysis_section(scene, "gr");
    const auto [lo, hi] = window_of(scene, cfg["window"], "/analysis/gr/window");
    const H5mdFrames frames(in, layout::snapshots);
    const std::vector<long> use = frames.within(lo, hi);
    if (use.empty())
      throw InputError(scene.file + ": /analysis/gr/window: no snapshot of " + args.in +
                       " inside it; expected a window holding one of run.snapshots");

    const Box box = box_of(scene);
    const double radius = scene.diameter / 2;
    // Shells beyond half a periodic side would count images twice: cap r*.
    double r_star_max = cfg["r_star_max"].get<double>();
    double cap = 0.5 * std::min(box.length.x(), box.length.y()) / radius;
    if (box.periodic[2]) cap = std::min(cap, 0.5 * box.length.z() / radius);
    // Said once the output is written: a refusal must stay the only line (README, exit codes).
    std::string capped;
    if (r_star_max > cap) {
      capped = "measure-gr " + scene.name + ": /analysis/gr/r_star_max " + shown(r_star_max) +
               " exceeds half the periodic side; used " + shown(cap) + "\n";
      r_star_max = cap * (1 - 1e-12);  // back to a length, r_max stays within half the side
    }
    const int bins = cfg["bins"].get<int>();
    // g(sigma+) is fitted over 2 < r* <= 2.2 (contact_value): it needs the range, and two bins in it.
    if (r_star_max < 2.2)
      throw InputError(scene.file + ": /analysis/gr/r_star_max: " + std::to_string(r_star_max) +
                       " ends before the contact value's fit (r* 2 to 2.2); expected at least 2.2");
    if (0.2 / (r_star_max / bins) < 2)
      throw InputError(scene.file + ": /analysis/gr/bins: " + std::to_string(bins) + " bins of r* up to " +
                       std::to_string(r_star_max) + " leave fewer than two in r* 2 to 2.2; expected at least " +
                       std::to_string(static_cast<int>(std::ceil(10 * r_star_max))));
    Rdf rdf(radius, r_star_max, bins);
    Positions x;
    for (long k : use) {
      x = frames.read_in(k, box);
      // A slab of no thickness (every centre at one height, or one grain) has no g(r).
      if (box.periodic[2] ? x.rows() < 2 : !(x.col(2).maxCoeff() > x.col(2).minCoeff()))
        throw InputError(args.in + ": " + layout::snapshots + "/value: frame " + std::to_string(k) + ": " +
                         std::to_string(x.rows()) + " grains" + (box.periodic[2] ? "" : ", every centre at one height") +
                         "; expected at least two grains spread in z for g(r)");
      rdf.add_frame(x, box, x.col(2).minCoeff(), x.col(2).maxCoeff());
    }
    const RdfResult r = rdf.result();

    write_output(args, scene, "measure-gr", [&](const h5::File& f) {
      h5::write(f, "/rdf/r_star", r.r_star);
      h5::write(f, "/rdf/g", r.g);
      h5::write(f, "/rdf/mean_count", r.mean_count);
      std::vector<double> times;
      for (long k : use) times.push_back(frames.time()[static_cast<std::size_t>(k)]);
      h5::write(f, "/rdf/frame_time", times);
      h5::write_attr(f, "/rdf", "time_unit", time_unit(scene));
      h5::write_attr(f, "/rdf", "frames", static_cast<std::int64_t>(r.frames));
      h5::write_attr(f, "/rdf", "r_star_max", r_star_max);
      h5::write_attr(f, "/rdf", "normalisation",
                     std::string(box.periodic[2] ? "periodic box" : "exact slab: shell volume inside [z_min, z_max]"));
      h5::write_attr(f, "/rdf", "contact_value", contact_value(r));
      // Fig 1's inset: the centres of the last frame in the window.
      std::vector<double> centres(x.data(), x.data() + x.size());
      h5::write(f, "/projection/position", centres, {static_cast<hsize_t>(x.rows()), 3});
      h5::write_attr(f, "/projection", "time", times.back());
    });
    std::cerr << capped << "measure-gr " << scene.name << ": " << r.frames
              << " frames, g(sigma+) = " << contact_value(r) << " -> " << args.out << "\n";
    return 0;
  });
}
