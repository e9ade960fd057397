// The ETA's duration text: every field in range after rounding (a run's log
// once read "113m60s"), the unit switching at 2 min and 2 h.
#include <gtest/gtest.h>

#include <limits>

#include "granular/progress.hpp"

using granular::format_duration;

TEST(FormatDuration, SecondsBelowTwoMinutes) {
  EXPECT_EQ(format_duration(0.4), "0s");
  EXPECT_EQ(format_duration(119.4), "119s");
}

TEST(FormatDuration, RoundsBeforeSplittingMinutes) {
  EXPECT_EQ(format_duration(119.6), "2m00s");
  EXPECT_EQ(format_duration(6839.7), "114m00s");
  EXPECT_EQ(format_duration(6369.0), "106m09s");
}

TEST(FormatDuration, RoundsBeforeSplittingHours) {
  EXPECT_EQ(format_duration(7200.0), "2h00m");
  EXPECT_EQ(format_duration(3 * 3600 + 59 * 60 + 45.0), "4h00m");
  EXPECT_EQ(format_duration(3 * 3600 + 29 * 60 + 10.0), "3h29m");
}

TEST(FormatDuration, UnknownIsAQuestionMark) {
  EXPECT_EQ(format_duration(std::numeric_limits<double>::infinity()), "?");
  EXPECT_EQ(format_duration(std::numeric_limits<double>::quiet_NaN()), "?");
}
