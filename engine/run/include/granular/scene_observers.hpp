#pragma once
// The observers a scene asks for, picked once as the rule is (rules.hpp):
// what its recorder reads and nothing more. A Couette cell measures its walls'
// stresses and the dissipation; a periodic gas its virial (the compressibility
// factor); Lees-Edwards the virial, its tensor and the dissipation. Free times
// come on top where run.free_times asks for them.
#include <type_traits>

#include "granular/free_times.hpp"
#include "granular/observers.hpp"
#include "granular/scene.hpp"

namespace granular {

// f(std::type_identity<Set>{}, std::bool_constant<kSliding>{}) with the scene's set and images.
template <class F>
decltype(auto) with_observers(const Scene& scene, F&& f) {
  auto pick = [&]<class... Os, bool kSliding>(std::type_identity<ObserverSet<Os...>>, std::bool_constant<kSliding> s) {
    if (scene.free_times()) return f(std::type_identity<ObserverSet<Os..., FreeTimes>>{}, s);
    return f(std::type_identity<ObserverSet<Os...>>{}, s);
  };
  if (scene.lees_edwards())
    return pick(std::type_identity<ObserverSet<Counts, Virial, VirialTensor, Dissipation>>{}, std::true_type{});
  if (scene.couette())
    return pick(std::type_identity<ObserverSet<Counts, WallMomentum, Dissipation>>{}, std::false_type{});
  return pick(std::type_identity<ObserverSet<Counts, Virial>>{}, std::false_type{});
}

// One observer for the scene and its initial state: the settings it owns.
template <class O>
O make_observer(const Scene& scene, const State& s) {
  if constexpr (std::is_same_v<O, WallMomentum>) return WallMomentum(s, 0.5 * scene.box.z());
  else if constexpr (std::is_same_v<O, FreeTimes>) return FreeTimes(scene.free_times_from, s.grains);
  else return O{};
}

// The scene's observers, their settings from the scene and the walls of `s`.
template <class Set>
Set make_observers(const Scene& scene, const State& s) {
  return [&]<class... Os>(std::type_identity<ObserverSet<Os...>>) {
    return Set(make_observer<Os>(scene, s)...);
  }(std::type_identity<Set>{});
}

}  // namespace granular
