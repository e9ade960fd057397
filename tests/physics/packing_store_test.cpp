// initialise --packings: scenes that differ only outside the packing keys
// share one packing, taken as initialise would make it (every dataset and attribute); any
// packing key apart makes another; an entry that is not a packing is refused.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "programs.hpp"

using namespace granular::testing;
using nlohmann::json;

namespace {

json packed_scene() { return small_couette("p", 3, 400, 0.5, 1); }

Outcome initialise(const fs::path& dir, const json& scene, const std::string& out, const std::string& store) {
  const fs::path s = write_scene(dir, scene, out + ".json");
  return program(dir, "initialise",
                 "--config " + s.string() + " --out " + (dir / out).string() +
                     (store.empty() ? std::string() : " --packings " + (dir / store).string()));
}

}  // namespace

TEST(PackingStore, AnotherCollisionLawTakesThePackingAsInitialiseWouldMakeIt) {
  const fs::path dir = scratch("packing-store");
  const json rough = with(with(with(packed_scene(), "/collision/friction", 0.4), "/collision/beta0", 0.35), "/name",
                          "rough");
  const json smooth = with(packed_scene(), "/run/end", json{{"t_star", 7}});
  ASSERT_EQ(initialise(dir, rough, "rough.h5", "store").code, 0);
  ASSERT_EQ(listing(dir / "store").size(), 1u);
  const Outcome shared = initialise(dir, smooth, "shared.h5", "store");
  ASSERT_EQ(shared.code, 0) << shared.err;
  EXPECT_NE(shared.err.find("(the packing " + (dir / "store").string()), std::string::npos) << shared.err;
  ASSERT_EQ(initialise(dir, smooth, "made.h5", "").code, 0);
  // Every dataset and attribute, /parameters too (the object headers' times may differ).
  EXPECT_EQ(shell("h5diff -q " + (dir / "shared.h5").string() + " " + (dir / "made.h5").string() + " >/dev/null 2>&1"),
            0);
  EXPECT_EQ(listing(dir / "store").size(), 1u);
}

TEST(PackingStore, EachPackingKeyApartMakesAnotherPacking) {
  const fs::path dir = scratch("packing-keys");
  ASSERT_EQ(initialise(dir, packed_scene(), "a.h5", "store").code, 0);
  const std::vector<std::pair<std::string, json>> changes = {{"/seed", 4},
                                                             {"/grains/solid_fraction", 0.45},
                                                             {"/grains/count", 399},
                                                             {"/geometry/walls/speed", 0.5},
                                                             {"/initialise/temperature", 0.001}};
  std::size_t n = 1;
  for (const auto& [pointer, value] : changes) {
    const Outcome o = initialise(dir, with(packed_scene(), pointer, value), "b.h5", "store");
    ASSERT_EQ(o.code, 0) << pointer << ": " << o.err;
    EXPECT_EQ(o.err.find("(the packing"), std::string::npos) << pointer << " took another scene's packing";
    EXPECT_EQ(listing(dir / "store").size(), ++n) << pointer;
  }
}

TEST(PackingStore, AnEntryThatIsNotAPackingIsRefusedAndNothingIsWritten) {
  const fs::path dir = scratch("packing-bad");
  ASSERT_EQ(initialise(dir, packed_scene(), "a.h5", "store").code, 0);
  const fs::path entry = dir / "store" / listing(dir / "store").at(0);
  std::ofstream(entry, std::ios::trunc) << "not HDF5";
  const Outcome o = initialise(dir, packed_scene(), "b.h5", "store");
  EXPECT_EQ(o.code, 2);
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_NE(o.err.find(entry.string()), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir / "b.h5"));
  EXPECT_EQ(slurp(entry), "not HDF5");
}
