// Which grain's path Fig 10 draws (pick_path_grain).
#include <gtest/gtest.h>

#include "granular/analysis/msd_record.hpp"

using granular::analysis::pick_path_grain;

namespace {
Eigen::VectorXd heights(std::initializer_list<double> z) {
  Eigen::VectorXd v(static_cast<long>(z.size()));
  long i = 0;
  for (double x : z) v[i++] = x;
  return v;
}
}  // namespace

// Grains 1, 2, 3 fluid at every origin (heights 0.1, 0.3, 0.5): the one at
// their median height.
TEST(PathGrain, AlwaysFluidNearestTheMedianHeight) {
  const std::vector<std::vector<int>> classes = {{0, 1, 1, 1, 0}, {0, 1, 1, 1, 1}};
  EXPECT_EQ(pick_path_grain(classes, heights({0.2, 0.1, 0.3, 0.5, 0.4})), 2);
}

// No grain fluid at every origin (a long run): the one fluid most often,
// not "no path".
TEST(PathGrain, NoneAlwaysFluidTakesTheMostOftenFluid) {
  const std::vector<std::vector<int>> classes = {{1, 0, 1}, {0, 1, 1}, {1, 1, 0}, {0, 1, 0}};
  EXPECT_EQ(pick_path_grain(classes, heights({0.1, 0.2, 0.3})), 1);
}

TEST(PathGrain, NeverFluidIsNoPath) {
  const std::vector<std::vector<int>> classes = {{0, 0}, {0, 0}};
  EXPECT_EQ(pick_path_grain(classes, heights({0.1, 0.2})), -1);
  EXPECT_EQ(pick_path_grain({}, heights({})), -1);
}
