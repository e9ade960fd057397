// The neighbourhood lists of a running gas: every entry links two particles
// whose neighbourhoods overlap, in both lists, and names the periodic image
// through which the pair is nearest, also after particles wrapped around the
// box at their updates. Lists too long for their line, which a gas makes
// rarely, read entry for entry as plain vectors would.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "support.hpp"

using namespace granular;
using namespace granular::testing;

namespace {

Vec3 image_shift(int code, const Vec3& box) {
  const int sx = code % 3 - 1, sy = code / 3 % 3 - 1, sz = code / 9 - 1;
  return Vec3(sx, sy, sz).cwiseProduct(box);
}

// The lists as plain vectors, with the same appends and swap-with-last removals.
struct Plain {
  std::vector<std::vector<std::int32_t>> list;
  void link(int i, int j, int image) {
    list[i].push_back(Near::pack(j, image));
    list[j].push_back(Near::pack(i, Near::opposite(image)));
  }
  void unlink(int i) {
    for (const std::int32_t e : list[i]) {
      auto& l = list[Near::partner(e)];
      *std::find_if(l.begin(), l.end(), [&](std::int32_t x) { return Near::partner(x) == i; }) = l.back();
      l.pop_back();
    }
    list[i].clear();
  }
};

void expect_same_lists(const Neighbourhoods& near, const Plain& plain, const char* when) {
  std::size_t longer = 0;
  for (std::size_t i = 0; i < plain.list.size(); ++i) {
    const auto of = near.of(static_cast<int>(i));
    EXPECT_EQ(std::vector<std::int32_t>(of.begin(), of.end()), plain.list[i]) << "list " << i << " " << when;
    longer += plain.list[i].size() > 15;
  }
  EXPECT_EQ(near.long_lists(), longer) << when;
}

}  // namespace

TEST(Neighbourhoods, LongListsSpillAndReturnInTheOrderOfPlainVectors) {
  constexpr int n = 80;
  Neighbourhoods near;
  near.reset(n);
  Plain plain{std::vector<std::vector<std::int32_t>>(n)};
  std::vector<std::vector<bool>> linked(n, std::vector<bool>(n, false));
  std::mt19937 random(3);
  auto link = [&](int i, int j) {
    if (i == j || linked[i][j]) return;
    const int image = static_cast<int>(random() % 27);
    near.link(i, j, image);
    plain.link(i, j, image);
    linked[i][j] = linked[j][i] = true;
  };
  auto unlink = [&](int i) {
    near.unlink(i);
    plain.unlink(i);
    for (int j = 0; j < n; ++j) linked[i][j] = linked[j][i] = false;
  };
  for (int j = 1; j < 60; ++j) link(0, j);  // past one line, past two (chunks widen)
  for (int j = 2; j < 40; ++j) link(1, j);
  expect_same_lists(near, plain, "after the hubs");
  ASSERT_GE(near.long_lists(), 2u);
  for (int step = 0; step < 3000; ++step) {
    const int i = static_cast<int>(random() % n);
    if (random() % 4 == 0) unlink(i);
    else
      for (int k = 0; k < 6; ++k) link(i, static_cast<int>(random() % 20));  // crowds the first 20 lists
    if (step % 100 == 0) expect_same_lists(near, plain, "in the random steps");
  }
  expect_same_lists(near, plain, "after the random steps");
  // Stored again: the new k is the old order[k], each list in its order.
  std::vector<std::int32_t> order(n), to(n);
  for (int k = 0; k < n; ++k) order[k] = k;
  std::shuffle(order.begin(), order.end(), random);
  for (int k = 0; k < n; ++k) to[order[k]] = k;
  near.renumber(order, to);
  Plain moved{std::vector<std::vector<std::int32_t>>(n)};
  for (int k = 0; k < n; ++k)
    for (const std::int32_t e : plain.list[order[k]])
      moved.list[k].push_back(Near::pack(to[Near::partner(e)], Near::image(e)));
  expect_same_lists(near, moved, "after renumbering");
  ASSERT_GE(near.long_lists(), 1u);
  for (int k = 0; k < n; ++k) {
    near.unlink(k);
    moved.unlink(k);
  }
  expect_same_lists(near, moved, "after unlinking all");
}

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
