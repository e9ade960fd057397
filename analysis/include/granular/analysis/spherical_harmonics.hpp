#pragma once
// Spherical harmonics Y_lm of one direction for every l <= lmax and -l <= m <= l,
// orthonormal with the Condon-Shortley phase (the convention of std::sph_legendre).
#include <Eigen/Core>

#include <complex>
#include <vector>

namespace granular::analysis {

class SphericalHarmonics {
 public:
  explicit SphericalHarmonics(int lmax);

  int lmax() const { return lmax_; }
  // Position of Y_lm in the output: l^2 + l + m.
  static int index(int l, int m) { return l * l + l + m; }
  int size() const { return (lmax_ + 1) * (lmax_ + 1); }

  // Fills out[index(l, m)]; the direction need not be normalised (it must be nonzero).
  void evaluate(const Eigen::Vector3d& direction, std::complex<double>* out);

 private:
  int lmax_;
  std::vector<double> legendre_;  // GSL workspace: normalised P_l^m(cos theta), m >= 0
};

}  // namespace granular::analysis
