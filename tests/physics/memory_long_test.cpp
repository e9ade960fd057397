// The cases of docs/PERFORMANCE.md ("Memory in long runs"), make test-long's
// (label long): about 75 s and 800 MB of disk, one run at a time.
#include "memory.hpp"

using granular::testing::memory::expect_flat;

// The run: 1000 grains at phi 0.5, a frame every 0.002 t*, 8 and 128 t*.
TEST(MemoryLong, AThousandGrainsFor128TStar) { expect_flat("long", {1000, 0.5, 0.002, 8, 128}); }

TEST(MemoryLong, FourThousandGrains) { expect_flat("4000", {4000, 0.5, 0.002, 0.5, 8}); }

TEST(MemoryLong, AFrameEvery5e5TStar) { expect_flat("frequent", {1000, 0.5, 0.00005, 0.125, 2}); }
