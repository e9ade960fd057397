// A growing file's metadata cache never evicts (its metadata reaches the disk
// only when flushed), so it holds every chunk-index node a run touches:
// flush() must leave it empty, and the file as it was, open and growing.
#include <gtest/gtest.h>

#include <numeric>

#include "granular/h5.hpp"
#include "programs.hpp"

using namespace granular;

namespace {

// Bytes the file's metadata cache holds now.
std::size_t cached(const h5::File& f) {
  std::size_t max = 0, min = 0, current = 0;
  int entries = 0;
  EXPECT_GE(H5Fget_mdc_size(f.id(), &max, &min, &current, &entries), 0);
  return current;
}

}  // namespace

TEST(H5Growing, FlushEmptiesTheMetadataCacheAndKeepsTheFile) {
  const auto dir = granular::testing::scratch("h5-growing");
  const std::string path = (dir / "run.h5").string();
  h5::File f = h5::File::create_growing(path);
  h5::create_extendible<float>(f, "/frames", {10, 3}, 1);  // a chunk a frame: an index entry each
  std::vector<float> frame(30);
  std::vector<float> all;
  for (int k = 0; k < 4000; ++k) {
    std::iota(frame.begin(), frame.end(), static_cast<float>(30 * k));
    h5::append(f, "/frames", frame);
    all.insert(all.end(), frame.begin(), frame.end());
  }
  const std::size_t before = cached(f);
  f.flush();
  const std::size_t after = cached(f);
  EXPECT_GT(before, std::size_t{128} << 10) << "4000 chunks should fill the cache (" << before << " bytes)";
  EXPECT_LT(after, std::size_t{16} << 10) << "flush() left " << after << " bytes of " << before << " in the cache";
  // Still open and growing, with every frame written before.
  h5::append(f, "/frames", frame);
  all.insert(all.end(), frame.begin(), frame.end());
  EXPECT_EQ(h5::read<float>(f, "/frames"), all);
  f.finish();
  EXPECT_EQ(h5::read<float>(h5::File::open(path), "/frames"), all);
  std::filesystem::remove_all(dir);
}
