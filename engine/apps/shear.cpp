// shear: runs a scene from init.h5 and writes everything the figures need as run.h5.
#include "granular/shear_run.hpp"

int main(int argc, char** argv) {
  granular::StageSpec spec{
      "shear",
      "Runs the scene from init.h5 (written by initialise) by event-driven dynamics to run.end, recording wall "
      "stresses (P*), kinetic energies, collision statistics, snapshots and the trajectory into run.h5. "
      "Checkpoints beside --out every run.checkpoint_seconds and on SIGINT/SIGTERM; --resume goes on from there.",
      "initialise", true};
  return granular::run_stage(argc, argv, spec, granular::run_shear);
}
