#pragma once
// Observers: what a run measures of its collisions, chosen at compile time as
// the collision rule is (Engine<Rule, Observers>). The loop calls a hook at
// each collision, after the impulse, with the Contact; an observer owns its
// sums and its settings, names its checkpoint group and lists the fields a
// checkpoint keeps (`fields`), and says what it needs of the loop
// (`reads_last_collision`). A scene that does not ask for an observer
// compiles without it: an empty ObserverSet is no work at all.
#include <array>
#include <tuple>
#include <type_traits>
#include <vector>

#include "granular/collision_rules.hpp"
#include "granular/state.hpp"

namespace granular {

// One collision, as the observers see it: at `time`, grain a with b (a grain,
// a wall particle, or -2 - side for a plane); dr = r_a - r_b (b's nearest
// image; zero for a plane), n the unit normal from b to a, g the contact's
// relative velocity before and dp the impulse a received (unit mass). The
// state's last_collision is still that before this collision.
template <bool kSpin>
struct Contact {
  static constexpr bool spin = kSpin;
  double time;
  int a, b;
  Vec3 dr, n, g, dp;
  const State& state;
};

// Kinetic energy (spin included) the grains gain from impulse dp at a contact point moving at g
// (relative, before): the impulse times the contact's mean velocity, dp . (g + g') / 2, so the
// same in every frame. `half_inverse_mass` 1 between grains, 1/2 against a wall (unit masses).
template <bool kSpin>
double energy_gain(const Vec3& dp, const Vec3& g, const Vec3& n, double half_inverse_mass) {
  double gain = dp.dot(g) + half_inverse_mass * dp.squaredNorm();
  if constexpr (kSpin) {  // the tangential impulse spins both grains up
    const double normal = dp.dot(n);
    gain += half_inverse_mass * (dp.squaredNorm() - normal * normal) / kSolidSphereQ;
  }
  return gain;
}

// The hooks an observer leaves out do nothing.
struct Observer {
  static constexpr bool reads_last_collision = false;
  template <class C>
  void on_pair(const C&) {}
  template <class C>
  void on_wall(const C&) {}
  template <class C>
  void on_plane(const C&, int /*side*/) {}
};

// An observer that sums one quantity, `sum`, its one checkpointed field.
template <class T>
struct Sum : Observer {
  T sum = zero();
  template <class Self, class F>
  static void fields(Self& self, F&& f) {
    f("sum", self.sum);
  }

 private:
  static T zero() {
    if constexpr (std::is_arithmetic_v<T>) return T{0};
    else if constexpr (std::is_same_v<T, std::array<Vec3, 2>>) return {Vec3::Zero(), Vec3::Zero()};
    else return T::Zero();
  }
};

// Collisions by kind.
struct Counts : Observer {
  static constexpr const char* name = "counts";
  std::uint64_t grain_grain = 0, grain_wall = 0, grain_plane = 0;
  template <class C>
  void on_pair(const C&) {
    ++grain_grain;
  }
  template <class C>
  void on_wall(const C&) {
    ++grain_wall;
  }
  template <class C>
  void on_plane(const C&, int) {
    ++grain_plane;
  }
  std::uint64_t total() const { return grain_grain + grain_wall + grain_plane; }
  template <class Self, class F>
  static void fields(Self& self, F&& f) {
    f("grain_grain", self.grain_grain);
    f("grain_wall", self.grain_wall);
    f("grain_plane", self.grain_plane);
  }
};

// The collision virial, sum over grain-grain collisions of r_ij . dp_i (unit mass): the
// compressibility factor of a periodic or Lees-Edwards scene.
struct Virial : Sum<double> {
  static constexpr const char* name = "virial";
  template <class C>
  void on_pair(const C& c) {
    sum += c.dr.dot(c.dp);
  }
};

// Its tensor, sum of r_ij dp_i^T: the collisional pressure tensor under Lees-Edwards.
struct VirialTensor : Sum<Eigen::Matrix3d> {
  static constexpr const char* name = "virial_tensor";
  template <class C>
  void on_pair(const C& c) {
    sum.noalias() += c.dr * c.dp.transpose();
  }
};

// The kinetic energy (with spin) the collisions took from the grains, unit mass.
struct Dissipation : Sum<double> {
  static constexpr const char* name = "dissipation";
  template <class C>
  void on_pair(const C& c) {
    sum -= energy_gain<C::spin>(c.dp, c.g, c.n, 1.0);
  }
  template <class C>
  void on_wall(const C& c) {
    sum -= energy_gain<C::spin>(c.dp, c.g, c.n, 0.5);
  }
  template <class C>
  void on_plane(const C& c, int) {
    sum -= energy_gain<C::spin>(c.dp, c.g, c.n, 0.5);
  }
};

// The momentum each wall (bottom, top) gives the grains: the wall stresses. Which wall a
// hemisphere belongs to is fixed when the walls are built (they move along x only).
class WallMomentum : public Sum<std::array<Vec3, 2>> {
 public:
  static constexpr const char* name = "wall_momentum";
  WallMomentum() = default;
  // A hemisphere above mid_z is of the top wall.
  WallMomentum(const State& s, double mid_z) : first_(s.grains) {
    for (int i = s.grains; i < s.size(); ++i) top_.push_back(s.r(2, i) > mid_z);
  }
  template <class C>
  void on_wall(const C& c) {
    sum[top_[c.b - first_]] += c.dp;
  }
  template <class C>
  void on_plane(const C& c, int side) {
    sum[side] += c.dp;
  }

 private:
  int first_ = 0;
  std::vector<std::uint8_t> top_;  // by wall particle, from the first
};

// The observers of a run: every hook goes to each, in order.
template <class... Os>
class ObserverSet {
 public:
  ObserverSet() = default;
  explicit ObserverSet(Os... os) requires(sizeof...(Os) > 0) : all_(std::move(os)...) {}

  static constexpr bool reads_last_collision = (false || ... || Os::reads_last_collision);
  template <class O>
  static constexpr bool has = (false || ... || std::is_same_v<O, Os>);

  template <class O>
  const O& get() const {
    return std::get<O>(all_);
  }
  template <class O>
  O& get() {
    return std::get<O>(all_);
  }
  // f(observer) for each, in order.
  template <class F>
  void each(F&& f) const {
    std::apply([&](const auto&... o) { (f(o), ...); }, all_);
  }
  template <class F>
  void each(F&& f) {
    std::apply([&](auto&... o) { (f(o), ...); }, all_);
  }

  template <class C>
  void on_pair(const C& c) {
    each([&](auto& o) { o.on_pair(c); });
  }
  template <class C>
  void on_wall(const C& c) {
    each([&](auto& o) { o.on_wall(c); });
  }
  template <class C>
  void on_plane(const C& c, int side) {
    each([&](auto& o) { o.on_plane(c, side); });
  }

 private:
  std::tuple<Os...> all_;
};

}  // namespace granular
