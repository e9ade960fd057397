#include "granular/shear_run.hpp"

#include "granular/rules.hpp"
#include "shear_engines.hpp"

namespace granular {

namespace shear_detail {
extern "C" void on_signal(int sig) { g_signal = sig; }
}  // namespace shear_detail

int run_shear(const StageArgs& args, const Scene& scene) {
  return with_rule(scene, [&](auto rule) { return shear_detail::run_rule(args, scene, rule); });
}

}  // namespace granular
