#pragma once
// Numbers the grains in the order of the cells they are in, z slowest, so
// that grains near in space are near in memory: a prediction's partners then
// share cache lines. Grains have no identity before this (random points), so
// the order is free to choose; walls keep theirs.
#include "granular/world.hpp"

namespace granular {

void order_grains_by_space(World& world, double cell_width);

}  // namespace granular
