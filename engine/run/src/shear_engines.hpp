#pragma once
// What shear_run.cpp shares with the translation units that compile the
// engines (shear_rule_*.cpp, from shear_loop.hpp): run_rule<Rule>, declared
// alone so that the dispatch compiles none of them, and the signal flag.
#include <atomic>

#include "granular/stage.hpp"

namespace granular::shear_detail {

// The signal that asked the run to stop, set by on_signal.
inline std::atomic<int> g_signal{0};
extern "C" void on_signal(int sig);

// The six engines of one rule (scene kind x free times); 0 at the end, 128 + signal when stopped.
template <class Rule>
int run_rule(const StageArgs& args, const Scene& scene, Rule rule);

}  // namespace granular::shear_detail
