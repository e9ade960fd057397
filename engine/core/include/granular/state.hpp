#pragma once
// Particle state as structure of arrays. Each particle carries its own local
// time (delayed states): its position is exact at t(i) and it is moved only
// when it takes part in an event. Particles [0, grains) are grains; the rest
// are wall hemispheres of infinite mass, fixed velocity and no spin.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace granular {

using Vec3 = Eigen::Vector3d;
using Image3 = Eigen::Matrix<std::int32_t, 3, Eigen::Dynamic>;

// Brings a position back into [0, box) along the periodic sides, counting
// the box lengths it crossed in `image`. (Between neighbourhood updates a
// particle may be a little outside the box.)
template <class Position, class Image>
void wrap_periodic(Position&& r, Image&& image, const Eigen::Vector3d& box, const std::array<bool, 3>& periodic) {
  for (int k = 0; k < 3; ++k) {
    if (!periodic[k]) continue;
    while (r[k] >= box[k]) {
      r[k] -= box[k];
      ++image[k];
    }
    while (r[k] < 0) {
      r[k] += box[k];
      --image[k];
    }
  }
}

struct State {
  int grains = 0;
  double diameter = 0;  // contact distance between any two particles
  Eigen::Matrix3Xd r, v;  // position (exact at t), velocity
  Eigen::Matrix3Xd w;  // spin of grains; no columns at all in smooth scenes
  Eigen::VectorXd t;  // local time
  Image3 image;  // periodic images crossed, to unwrap positions
  std::vector<std::uint32_t> counter;  // bumped at every velocity change: invalidates events
  Eigen::VectorXd last_collision;  // grains: time of the last collision (-inf: none yet)

  int size() const { return static_cast<int>(r.cols()); }
  int walls() const { return size() - grains; }
  bool is_wall(int i) const { return i >= grains; }
  bool has_spin() const { return w.cols() > 0; }

  // Allocates `grains` + `walls` particles; spin only when asked.
  void resize(int grains, int walls, bool spin);
  // Position of particle i at time T (free flight), without moving it.
  Vec3 position_at(int i, double T) const { return r.col(i) + v.col(i) * (T - t[i]); }
};

}  // namespace granular
