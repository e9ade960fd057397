// shear's peak memory does not grow with the run: 500 grains for 0.25 and
// 4 t*, a frame every 0.0005 t* (500 and 8000 frames, 48 MB of trajectory),
// a checkpoint every 0.2 s. The build before this test peaked at 27 and
// 122 MB. The larger cases are make test-long's (memory_long_test.cpp).
#include "memory.hpp"

using granular::testing::memory::expect_flat;

TEST(Memory, PeakDoesNotGrowWithTheRunOrItsTrajectory) { expect_flat("default", {500, 0.5, 0.0005, 0.25, 4}); }
