#include "granular/engine.hpp"

namespace granular {

CellGrid make_cells(const Geometry& g, double diameter, double width, int particles) {
  Vec3 lo = Vec3::Zero(), extent = g.box;
  if (!g.periodic[2]) {
    lo.z() = -0.5 * diameter;
    extent.z() = g.box.z() + diameter;
  }
  return CellGrid(lo, extent, g.periodic, width, particles);
}

}  // namespace granular
