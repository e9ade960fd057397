#pragma once
// Grains numbered along a space-filling curve: a packing grown from random
// points numbers its grains at random in space, so the partners of a grain
// lie all over memory and every prediction and neighbourhood update misses
// the cache. Numbered in Morton order of small cells, neighbours in space are
// mostly neighbours in memory. Which grain carries which number decides no
// physics; this only renames them.
#include "granular/world.hpp"

namespace granular {

// Renumbers the grains (not the walls) of `world` in Morton order of cells
// about `cell` wide, carrying every per-grain array along. Stable: grains in
// the same cell keep their relative order.
void order_by_space(World& world, double cell);

}  // namespace granular
