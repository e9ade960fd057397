#pragma once
// The shear stage: runs a scene from init.h5 to its end, recording on the
// way, with checkpoints (every run.checkpoint_seconds and on SIGINT/SIGTERM),
// --resume, progress, and a stall detector against inelastic collapse.
#include "granular/stage.hpp"

namespace granular {

// Returns the exit code: 0 done, 130/143 stopped by SIGINT/SIGTERM after a checkpoint.
int run_shear(const StageArgs& args, const Scene& scene);

}  // namespace granular
