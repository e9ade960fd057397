// g(r*) against structures whose answer is known: the ideal gas (g = 1 at every
// r, in a periodic box and in a walled slab) and the shells of a perfect fcc.
#include "granular/analysis/rdf.hpp"

#include "granular/analysis/slab_volume.hpp"
#include "lattices.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace granular::analysis;
namespace lat = granular::analysis::testing;

namespace {

// The largest deviation of g from 1, in units of its Poisson noise: ordered
// pairs are counted twice, so the relative noise of a bin is sqrt(2 / ideal).
double worst_pull(const RdfResult& r, long centres) {
  double worst = 0;
  for (std::size_t b = 0; b < r.g.size(); ++b) {
    const double ideal = r.mean_count[b] * static_cast<double>(centres) / r.g[b];
    worst = std::max(worst, std::abs(r.g[b] - 1.0) / std::sqrt(2.0 / ideal));
  }
  return worst;
}

}  // namespace

TEST(Rdf, IdealGasInAPeriodicBoxIsOne) {
  std::mt19937_64 rng(1);
  Box box;
  box.length = {1.0, 1.0, 1.0};
  box.periodic = {true, true, true};
  const double radius = 0.01;
  Rdf rdf(radius, 40.0, 40);  // r up to 0.4
  const long n = 1500, frames = 6;
  for (int f = 0; f < frames; ++f) rdf.add_frame(lat::uniform(n, box.length, rng), box);
  const RdfResult r = rdf.result();
  EXPECT_EQ(r.frames, frames);
  EXPECT_NEAR(r.r_star.front(), 0.5, 1e-12);
  // 40 bins: the largest of 40 standard normals stays below 4.5.
  EXPECT_LT(worst_pull(r, n * frames), 4.5);
}

TEST(Rdf, IdealGasInASlabIsOneEvenForShellsWiderThanTheSlab) {
  std::mt19937_64 rng(2);
  Box box;
  box.length = {1.0, 1.0, 0.25};
  box.periodic = {true, true, false};
  const double radius = 0.01;
  Rdf rdf(radius, 40.0, 40);  // r up to 0.4 > slab thickness 0.25
  const long n = 1500, frames = 8;
  for (int f = 0; f < frames; ++f) rdf.add_frame(lat::uniform(n, box.length, rng), box, 0.0, 0.25);
  const RdfResult r = rdf.result();
  EXPECT_LT(worst_pull(r, n * frames), 4.5);
  // The naive full-shell normalisation would be wrong by far more than the noise:
  // at the last bin, most of the shell lies outside the slab.
  const double r1 = 0.39, r2 = 0.40;
  double inside = 0;
  for (int k = 0; k < 1000; ++k) inside += shell_volume_in_slab(r1, r2, (k + 0.5) * 0.25e-3, 0.0, 0.25);
  inside /= 1000.0;
  const double full = 4.0 / 3.0 * std::numbers::pi * (r2 * r2 * r2 - r1 * r1 * r1);
  EXPECT_LT(r.g.back() * inside / full, 0.5);
}

TEST(Rdf, PerfectFccShellCounts) {
  const double sigma = 1.0;
  const auto c = lat::fcc(4, 4, 4, sigma);  // side 4 sqrt(2) > 2 x 2.2 sigma
  Rdf rdf(sigma / 2, 4.4, 440);             // r* up to 4.4, bins of 0.01
  rdf.add_frame(c.x, c.box);
  const RdfResult r = rdf.result();
  auto count_near = [&](double r_star) {
    double n = 0;
    for (std::size_t b = 0; b < r.r_star.size(); ++b)
      if (std::abs(r.r_star[b] - r_star) < 0.03) n += r.mean_count[b];
    return n;
  };
  // r* = r / R = 2 r / sigma.
  EXPECT_DOUBLE_EQ(count_near(2.0), 12.0);
  EXPECT_DOUBLE_EQ(count_near(2.0 * std::sqrt(2.0)), 6.0);
  EXPECT_DOUBLE_EQ(count_near(2.0 * std::sqrt(3.0)), 24.0);
  EXPECT_DOUBLE_EQ(count_near(4.0), 12.0);
  // Nothing between the shells and nothing inside contact.
  double total = 0;
  for (double m : r.mean_count) total += m;
  EXPECT_DOUBLE_EQ(total, 12.0 + 6.0 + 24.0 + 12.0);
}

TEST(Rdf, RefusesShellsBeyondHalfThePeriodicSide) {
  Box box;
  box.length = {1.0, 1.0, 1.0};
  box.periodic = {true, true, true};
  Rdf rdf(0.01, 60.0, 10);  // r up to 0.6
  std::mt19937_64 rng(3);
  EXPECT_THROW(rdf.add_frame(lat::uniform(10, box.length, rng), box), std::invalid_argument);
}

TEST(Rdf, ContactValueExtrapolatesTheFirstBins) {
  RdfResult r;
  for (int b = 0; b < 200; ++b) {
    r.r_star.push_back(1.0 + 0.01 * (b + 0.5));
    r.g.push_back(r.r_star.back() < 2.0 ? 0.0 : 3.0 - 2.0 * (r.r_star.back() - 2.0));
  }
  EXPECT_NEAR(contact_value(r), 3.0, 1e-12);
  EXPECT_TRUE(std::isnan(contact_value(r, 2.0, 0.005)));
}
