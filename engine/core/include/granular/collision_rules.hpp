#pragma once
// Collision rules, chosen once per scene; the event loop is a template over
// them. A rule maps the contact velocity g (of particle 1 relative to 2, at
// the contact point) and the unit normal n (from 2 to 1) to the impulse per
// unit mass on particle 1. `reduced` is the reduced mass over the grain mass:
// 1/2 between grains, 1 against an infinitely massive wall.
//
// Walton's model (docs/REFERENCES.md, "One collision"), q = 4I/(m sigma^2):
//   dp = -reduced [(1 + e)(g_n - closing) n + q/(1+q) (1 + beta) g_t]
//   beta = min(beta0, -1 + mu (1 + e)(1 + 1/q) |g_n| / |g_t|)
// `closing` is the growth speed of a compression, 0 otherwise.
#include <algorithm>
#include <cmath>

#include "granular/state.hpp"

namespace granular {

inline constexpr double kSolidSphereQ = 0.4;  // K = 4 I / (m sigma^2) of a solid sphere

// Constant normal restitution.
struct ConstantRestitution {
  double e = 1;
  double operator()(double /*vn*/) const { return e; }
};

// e(Vn) = 1 - (1 - e)(Vn / V0)^(1/5), kept in [0, 1]. Written so that an
// overflowing Vn / V0 (V0 near the smallest double) gives 0, not 0 x inf = NaN.
struct VelocityRestitution {
  double e = 1, V0 = 1;
  double operator()(double vn) const {
    if (e >= 1) return 1.0;
    const double loss = (1 - e) * std::pow(vn / V0, 0.2);
    return loss < 1 ? 1 - loss : 0.0;
  }
};

template <class Restitution>
struct Smooth {
  static constexpr bool has_spin = false;
  Restitution restitution;

  // `elastic`: the TC model switched dissipation off for this collision. Inlined, as
  // Walton's, whatever else the translation unit holds.
  [[gnu::always_inline]] Vec3 impulse(const Vec3& n, const Vec3& g, double reduced, double closing, bool elastic) const {
    const double gn = g.dot(n) - closing;
    const double e = elastic ? 1.0 : restitution(std::abs(gn));
    return -reduced * (1 + e) * gn * n;
  }
};

template <class Restitution>
struct Walton {
  static constexpr bool has_spin = true;
  Restitution restitution;
  double mu = 0, beta0 = -1;

  [[gnu::always_inline]] Vec3 impulse(const Vec3& n, const Vec3& g, double reduced, double closing, bool elastic) const {
    const double gn = g.dot(n) - closing;
    const Vec3 gt = g - g.dot(n) * n;
    if (elastic) return -reduced * 2 * gn * n;  // TC: elastic and frictionless
    const double e = restitution(std::abs(gn));
    const double gt_norm = gt.norm();
    double beta = beta0;
    if (gt_norm > 0) beta = std::min(beta0, -1 + mu * (1 + e) * (1 + 1 / kSolidSphereQ) * std::abs(gn) / gt_norm);
    constexpr double qq = kSolidSphereQ / (1 + kSolidSphereQ);
    return -reduced * ((1 + e) * gn * n + qq * (1 + beta) * gt);
  }
};

// Spin change of a grain of diameter sigma from impulse dp at its contact
// point -(sigma/2) n: dw = -(sigma/2) n x dp / I, I = q (sigma/2)^2 (unit mass).
inline Vec3 spin_change(const Vec3& n, const Vec3& dp, double sigma) {
  return -(2 / (kSolidSphereQ * sigma)) * n.cross(dp);
}

}  // namespace granular
