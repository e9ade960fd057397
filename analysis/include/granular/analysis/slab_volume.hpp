#pragma once
// Volume of a ball (and of a spherical shell) that lies inside a slab zlo < z < zhi.
// This is the exact ideal-gas normalisation of g(r) near walls.

namespace granular::analysis {

// Volume of the ball of radius r centred at height z0 that lies inside the slab.
// Caps cut by the two planes are disjoint (one below zlo, one above zhi), so
// both are subtracted independently; a cap is at most the whole ball.
double ball_volume_in_slab(double r, double z0, double zlo, double zhi);

// Volume of the shell r1 < |d| < r2 around z0 inside the slab.
double shell_volume_in_slab(double r1, double r2, double z0, double zlo, double zhi);

}  // namespace granular::analysis
