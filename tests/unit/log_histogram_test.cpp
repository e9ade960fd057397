// The free-time histogram bins a time by its binary exponent and a few edges
// (no logarithm): every time must land in the bin whose written edges hold
// it, edges[k] <= dt < edges[k + 1], found here by binary search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "granular/log_histogram.hpp"

using namespace granular;

namespace {

std::size_t by_search(const std::vector<double>& edges, double dt) {
  if (!(dt >= edges.front())) return 0;
  return static_cast<std::size_t>(std::upper_bound(edges.begin(), edges.end(), dt) - edges.begin());
}

}  // namespace

TEST(LogHistogram, EveryTimeLandsBetweenItsWrittenEdges) {
  const std::vector<double> edges = LogHistogram::edges();
  ASSERT_EQ(edges.size() + 1, LogHistogram().counts.size());
  std::vector<double> times;
  for (const double e : edges)  // at, just below and just above every edge
    for (const double t : {e, std::nextafter(e, 0.0), std::nextafter(e, INFINITY)}) times.push_back(t);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> decade(-14.0, 6.0);
  for (int k = 0; k < 200000; ++k) times.push_back(std::pow(10.0, decade(rng)));
  for (const double t : times) ASSERT_EQ(LogHistogram::bin(t), by_search(edges, t)) << "dt " << t;
}

TEST(LogHistogram, ZeroNegativeNanAndInfinityGoToTheEnds) {
  const std::size_t last = LogHistogram().counts.size() - 1;
  EXPECT_EQ(LogHistogram::bin(0.0), 0u);
  EXPECT_EQ(LogHistogram::bin(-1.0), 0u);
  EXPECT_EQ(LogHistogram::bin(std::numeric_limits<double>::denorm_min()), 0u);
  EXPECT_EQ(LogHistogram::bin(NAN), 0u);
  EXPECT_EQ(LogHistogram::bin(INFINITY), last);
  EXPECT_EQ(LogHistogram::bin(1e300), last);
  LogHistogram h;
  for (const double t : {1e-3, 2e-3, 1e-13, 1e5}) h.add(t);
  EXPECT_EQ(h.samples, 4u);
  EXPECT_EQ(h.counts.front(), 1u);
  EXPECT_EQ(h.counts.back(), 1u);
  EXPECT_DOUBLE_EQ(h.sum, 1e-3 + 2e-3 + 1e-13 + 1e5);
}
