#pragma once
// When does a pair touch? Overlap-safe and free of cancellation (Bannerman,
// Strobl, Formella & Poschel, Comput. Part. Mech. 1, 191, 2014): a pair that
// overlaps by round-off and approaches collides at once; one that recedes is
// left to separate. `growth` is d(sigma)/dt of a Lubachevsky-Stillinger
// compression (0 otherwise), which adds to the closing speed.
// docs/REFERENCES.md, "Overlap-safe prediction".
#include <cmath>
#include <limits>

#include "granular/state.hpp"

namespace granular {

constexpr double kNever = std::numeric_limits<double>::infinity();

// Time from now until |dr + dv t| = sigma + growth t, or kNever.
inline double pair_time(const Vec3& dr, const Vec3& dv, double sigma, double growth) {
  const double b = dr.dot(dv) - sigma * growth;  // half the rate of change of r^2 - sigma^2
  const double A = dv.squaredNorm() - growth * growth;
  const double C = dr.squaredNorm() - sigma * sigma;
  if (b >= 0) {
    if (A >= 0) return kNever;  // receding for ever
    if (C <= 0) return -b / A;  // overlapping and receding, but growth catches up then
  }
  const double disc = b * b - A * C;
  if (disc <= 0) return kNever;  // they miss
  const double t = C / (-b + std::sqrt(disc));
  return t > 0 ? t : 0.0;
}

// Time until a point at d (|d| <= h) moving at v reaches the sphere of
// radius h - shrink t about the origin. Exact without shrinking; while the
// radius shrinks (a compression), a bound that may come early, which only
// costs an extra update. Inlined whatever else the translation unit holds: a call
// costs 2 % of a collision (callgrind, a TU with many engines).
[[gnu::always_inline]] inline double exit_time(const Vec3& d, const Vec3& v, double h, double shrink) {
  const double C = d.squaredNorm() - h * h;
  if (C >= 0) return 0.0;
  if (shrink > 0) return (h - std::sqrt(d.squaredNorm())) / (v.norm() + shrink);
  const double A = v.squaredNorm();
  if (A == 0) return kNever;
  const double B = d.dot(v);
  const double root = std::sqrt(B * B - A * C);
  return B > 0 ? -C / (B + root) : (root - B) / A;
}

}  // namespace granular
