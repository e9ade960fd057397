// The six engines of Walton<VelocityRestitution> (shear_loop.hpp).
#include "shear_loop.hpp"

namespace granular::shear_detail {
template int run_rule(const StageArgs&, const Scene&, Walton<VelocityRestitution>);
}  // namespace granular::shear_detail
