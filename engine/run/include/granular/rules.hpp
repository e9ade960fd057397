#pragma once
// Picks the collision rule type a scene needs, once, and calls f with it.
#include "granular/collision_rules.hpp"
#include "granular/scene.hpp"

namespace granular {

template <class F>
decltype(auto) with_rule(const Scene& scene, F&& f) {
  const CollisionSpec& c = scene.collision;
  if (c.rough()) {
    if (c.V0) return f(Walton<VelocityRestitution>{{c.restitution, *c.V0}, c.friction, *c.beta0});
    return f(Walton<ConstantRestitution>{{c.restitution}, c.friction, *c.beta0});
  }
  if (c.V0) return f(Smooth<VelocityRestitution>{{c.restitution, *c.V0}});
  return f(Smooth<ConstantRestitution>{{c.restitution}});
}

}  // namespace granular
