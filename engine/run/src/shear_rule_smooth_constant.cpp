// The six engines of Smooth<ConstantRestitution> (shear_loop.hpp).
#include "shear_loop.hpp"

namespace granular::shear_detail {
template int run_rule(const StageArgs&, const Scene&, Smooth<ConstantRestitution>);
}  // namespace granular::shear_detail
