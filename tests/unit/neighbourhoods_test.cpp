// The neighbourhood lists of a running gas: every entry links two particles
// whose neighbourhoods overlap, in both lists, and names the periodic image
// through which the pair is nearest, also after particles wrapped around the
// box at their updates.
#include <gtest/gtest.h>

#include "support.hpp"

using namespace granular;
using namespace granular::testing;

namespace {

Vec3 image_shift(int code, const Vec3& box) {
  const int sx = code % 3 - 1, sy = code / 3 % 3 - 1, sz = code / 9 - 1;
  return Vec3(sx, sy, sz).cwiseProduct(box);
}

}  // namespace

TEST(Neighbourhoods, EntriesNameTheNearestImageInBothListsAfterWrapping) {
  Scene scene = periodic_scene(400, 0.3);
  World w = packed_world(scene);
  State& s = w.state;
  Engine<Smooth<ConstantRestitution>> engine(w.geometry, s, {{1.0}});
  engine.start(0.0);
  engine.run(kNever, 40000, ~0ull);  // about a diameter of travel each: many wraps
  ASSERT_GT(engine.stats.neighbourhood_updates, 2000u);
  const double T = engine.now();
  const Neighbourhoods near = engine.neighbourhoods();
  std::size_t entries = 0, across = 0;
  for (int i = 0; i < s.size(); ++i)
    for (const std::int32_t entry : near.of(i)) {
      const int j = Near::partner(entry);
      const Vec3 d = s.position_at(i, T) - s.position_at(j, T) - image_shift(Near::image(entry), w.geometry.box);
      EXPECT_LT((d - w.geometry.minimum_image(s.position_at(i, T) - s.position_at(j, T))).norm(), 1e-12)
          << i << " sees " << j << " through the wrong image";
      EXPECT_LT(d.norm(), near.sphere[i].reach + near.sphere[j].reach + s.diameter)
          << i << " and " << j << " are not near";
      // j's entry for i: the opposite image.
      int back = 0;
      for (const std::int32_t e : near.of(j))
        if (Near::partner(e) == i) back += Near::image(e) == Near::opposite(Near::image(entry)) ? 1 : 100;
      EXPECT_EQ(back, 1) << j << " does not list " << i << " once, through the opposite image";
      ++entries;
      across += Near::image(entry) != image_code(0, 0, 0);
    }
  EXPECT_GT(across, entries / 20);  // the test saw pairs across the box sides
}

TEST(Neighbourhoods, ImageCodesRoundTrip) {
  for (int sz = -1; sz <= 1; ++sz)
    for (int sy = -1; sy <= 1; ++sy)
      for (int sx = -1; sx <= 1; ++sx) {
        const int code = image_code(sx, sy, sz);
        const std::int32_t entry = Near::pack(123456, code);
        EXPECT_EQ(Near::partner(entry), 123456);
        EXPECT_EQ(Near::image(entry), code);
        EXPECT_EQ(Near::opposite(code), image_code(-sx, -sy, -sz));
        EXPECT_EQ(image_shift(code, Vec3(1, 2, 3)), Vec3(sx, 2 * sy, 3 * sz));
      }
}
