#include "granular/thermal.hpp"

#include <cmath>

namespace granular {

void thermalise(const Scene& scene, World& world) {
  State& s = world.state;
  std::mt19937_64 rng = random_stream(scene, Stream::Thermal);
  std::normal_distribution<double> normal(0.0, 1.0);
  for (int i = 0; i < s.grains; ++i) s.v.col(i) = Vec3(normal(rng), normal(rng), normal(rng));
  Vec3 mean = s.v.leftCols(s.grains).rowwise().mean();
  s.v.leftCols(s.grains).colwise() -= mean;
  const double T = s.grains > 1 ? s.v.leftCols(s.grains).squaredNorm() / (3.0 * s.grains) : 0.0;
  const double scale = T > 0 ? std::sqrt(scene.temperature / T) : 0.0;
  s.v.leftCols(s.grains) *= scale;
  for (int i = 0; i < s.grains; ++i) s.v(0, i) += shear_profile(scene, s.r(2, i));
  if (s.has_spin()) s.w.setZero();
}

double fluctuation_temperature(const Scene& scene, const State& s) {
  double sum = 0;
  for (int i = 0; i < s.grains; ++i) {
    Vec3 u = s.v.col(i);
    u.x() -= shear_profile(scene, s.r(2, i));
    sum += u.squaredNorm();
  }
  return s.grains ? sum / (3.0 * s.grains) : 0.0;
}

}  // namespace granular
