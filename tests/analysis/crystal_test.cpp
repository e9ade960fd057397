// ten Wolde-Frenkel crystal detection: crystals are found, fluids are not, and
// the crystal's extent in z is where it was put.
#include "granular/analysis/crystal.hpp"

#include "granular/analysis/bond_order.hpp"
#include "lattices.hpp"

#include <gtest/gtest.h>

using namespace granular::analysis;
namespace lat = granular::analysis::testing;

namespace {

CrystalResult classify(const Positions& x, const Box& box) {
  const BondOrder order({6});
  const NeighbourList nl = nearest_neighbours(x, box, 12);
  const Eigen::MatrixXcd q6 = order.per_grain(order.bond_sums(nl), nl);
  return detect_crystal(q6, nl, x.col(2), CrystalCriterion{0.7, 7});
}

void shake(Positions& x, double amplitude, std::mt19937_64& rng) {
  std::normal_distribution<double> g(0.0, amplitude);
  for (long i = 0; i < x.rows(); ++i)
    for (int k = 0; k < 3; ++k) x(i, k) += g(rng);
}

}  // namespace

TEST(Crystal, ThermalFccAndHcpAreCrystalline) {
  std::mt19937_64 rng(21);
  for (auto c : {lat::fcc(4, 4, 4), lat::hcp(5, 3, 3)}) {
    shake(c.x, 0.04, rng);  // rms displacement 0.07 sigma
    const CrystalResult r = classify(c.x, c.box);
    EXPECT_EQ(r.crystalline_count, c.x.rows());
    EXPECT_EQ(r.largest_cluster, c.x.rows());
  }
}

TEST(Crystal, RandomFluidIsNot) {
  std::mt19937_64 rng(22);
  Box box;
  box.length = {7.0, 7.0, 7.0};
  box.periodic = {true, true, true};
  // phi = 0.3 by random sequential addition, and the ideal gas.
  const long n = static_cast<long>(0.3 * box.volume() / (3.14159265 / 6));
  for (const Positions& x : {lat::rsa(n, box, 1.0, rng), lat::uniform(n, box.length, rng)}) {
    const CrystalResult r = classify(x, box);
    EXPECT_LT(r.crystalline_count, n / 100) << "of " << n;
  }
}

TEST(Crystal, ExtentOfACrystalBesideAFluid) {
  // fcc in the lower part of a slab (z < 4.3), a gap, a random fluid above it.
  std::mt19937_64 rng(23);
  const auto c = lat::fcc(4, 4, 3);
  Box box = c.box;
  box.length.z() = 2 * c.box.length.z() + 1.0;
  box.periodic = {true, true, false};
  Box upper = c.box;
  upper.length.z() = c.box.length.z();
  Positions fluid = lat::rsa(c.x.rows() / 3, upper, 1.0, rng);  // phi about 0.25
  fluid.col(2).array() += c.box.length.z() + 1.0;
  Positions x(c.x.rows() + fluid.rows(), 3);
  x << c.x, fluid;
  shake(x, 0.02, rng);
  const CrystalResult r = classify(x, box);
  // Every crystalline grain in the crystal's half; most of the crystal found
  // (its two boundary layers lose neighbours to the gap and may drop out).
  for (long i = c.x.rows(); i < x.rows(); ++i) EXPECT_FALSE(r.crystalline[i]) << i;
  EXPECT_GT(r.largest_cluster, c.x.rows() / 2);
  EXPECT_GT(r.z_min, -0.2);
  EXPECT_LT(r.z_max, c.box.length.z());
  EXPECT_GT(r.z_max - r.z_min, 0.5 * c.box.length.z());
}
