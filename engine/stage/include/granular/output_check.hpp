#pragma once
// Every path a stage will write or replace, checked before any work: --out
// and the files beside it (lock, checkpoint) must be regular files or new
// names, and none may be the same file as --in or --config. A rename over a
// device, a FIFO or an input would destroy it.
#include "granular/stage.hpp"

namespace granular {

// Throws OutputError naming the path, the flag and what was expected.
void check_output_paths(const StageSpec& spec, const StageArgs& args);

}  // namespace granular
