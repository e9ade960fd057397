// init.h5 geometry checked by shear before the run: two grains at one place,
// grains overlapping by 10 %, a grain far outside the cell, a grain below a
// wall's backstop, a hemisphere out of its wall, a velocity far beyond any
// initialise draws, arrays of the wrong shape. Each edited file is resealed
// (a fresh checksum), so the geometry check itself is what refuses it: exit
// 2, one line naming the file, the dataset and the grain.
#include <gtest/gtest.h>

#include <cmath>

#include "extremes/extremes.hpp"
#include "h5_edits.hpp"
#include "programs.hpp"

using namespace granular::testing;
using nlohmann::json;

namespace {

json geometry_scene() { return small_couette("geometry", 9, 300, 0.35, 3); }

const std::string kPositions = "/particles/grains/position/value";

class InitialGeometry : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = scratch("initial-geometry");
    scene_ = write_scene(dir_, geometry_scene()).string();
    ASSERT_EQ(program(dir_, "initialise", "--config " + scene_ + " --out " + (dir_ / "init.h5").string()).code, 0);
    sigma_ = granular::h5::read_attr_double(granular::h5::File::open((dir_ / "init.h5").string()), "/particles/grains",
                                            "diameter");
    ASSERT_GT(sigma_, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // A resealed copy of init.h5 with the grain positions (N x 3, flat) edited.
  template <class Edit>
  static fs::path moved(const std::string& name, Edit edit) {
    return edited(name, [&](hid_t f) {
      std::vector<hsize_t> dims;
      auto r = h5_values<double>(f, kPositions, &dims);
      edit(r);
      h5_replace(f, kPositions, r, dims);
    });
  }
  template <class Edit>
  static fs::path edited(const std::string& name, Edit edit) {
    const fs::path p = dir_ / (name + ".init.h5");
    fs::copy_file(dir_ / "init.h5", p, fs::copy_options::overwrite_existing);
    h5_edit(p, edit);
    reseal(p, "/parameters");
    return p;
  }

  static void expect_refused(const fs::path& init, const std::string& key, const std::string& what) {
    ++tried_;
    const std::string before = slurp(init);
    const fs::path folder = dir_ / ("out-" + init.stem().string());
    fs::create_directories(folder);
    const auto o = program(dir_, "shear",
                           "--config " + scene_ + " --in " + init.string() + " --out " + (folder / "run.h5").string());
    EXPECT_EQ(o.code, 2) << init << "\n" << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_NE(o.err.find(init.string() + ": " + key), std::string::npos) << key << "\n" << o.err;
    EXPECT_NE(o.err.find(what), std::string::npos) << what << "\n" << o.err;
    EXPECT_NE(o.err.find("expected"), std::string::npos) << o.err;
    EXPECT_EQ(o.err.find("inelastic collapse"), std::string::npos) << o.err;
    EXPECT_EQ(slurp(init), before);
    EXPECT_TRUE(listing(folder).empty()) << o.err;
    refused_ += o.code == 2;
  }

  static fs::path dir_;
  static std::string scene_;
  static double sigma_;
  static int tried_, refused_;
};
fs::path InitialGeometry::dir_;
std::string InitialGeometry::scene_;
double InitialGeometry::sigma_ = 0;
int InitialGeometry::tried_ = 0, InitialGeometry::refused_ = 0;

}  // namespace

TEST_F(InitialGeometry, OverlappingGrainsAreRefused) {
  expect_refused(moved("same-place", [](std::vector<double>& r) { std::copy(r.begin(), r.begin() + 3, r.begin() + 3); }),
                 kPositions, "grain 0 overlaps grain 1");
  // Grain 1 at 0.9 sigma from grain 0, the rest as they were.
  expect_refused(moved("ten-percent",
                       [](std::vector<double>& r) {
                         for (int d = 0; d < 3; ++d) r[3 + d] = r[d];
                         r[5] = r[2] + (r[2] > 0.25 ? -0.9 : 0.9) * sigma_;
                       }),
                 kPositions, "overlaps");
}

TEST_F(InitialGeometry, GrainsOutsideTheCellAreRefused) {
  expect_refused(moved("far-outside", [](std::vector<double>& r) { r[3 * 7] = 10.0; }), kPositions,
                 "grain 7 at x = 10 is outside the cell");
  expect_refused(moved("below-wall", [](std::vector<double>& r) { r[3 * 11 + 2] = 0.2 * sigma_; }), kPositions,
                 "grain 11 at z");
  expect_refused(moved("above-wall", [](std::vector<double>& r) { r[3 * 12 + 2] = 0.497 + sigma_; }), kPositions,
                 "outside the backstops");
  expect_refused(edited("hemisphere",
                        [](hid_t f) {
                          std::vector<hsize_t> dims;
                          auto r = h5_values<double>(f, "/particles/walls/position/value", &dims);
                          r[3 * 4 + 2] = 0.1;
                          h5_replace(f, "/particles/walls/position/value", r, dims);
                        }),
                 "/particles/walls/position/value", "hemisphere 4");
}

TEST_F(InitialGeometry, VelocitiesAndShapesInitialiseCannotWriteAreRefused) {
  expect_refused(edited("fast",
                        [](hid_t f) {
                          std::vector<hsize_t> dims;
                          auto v = h5_values<double>(f, "/particles/grains/velocity/value", &dims);
                          v[3 * 5] = 1e300;
                          h5_replace(f, "/particles/grains/velocity/value", v, dims);
                        }),
                 "/particles/grains/velocity/value", "grain 5");
  expect_refused(edited("short-velocity",
                        [](hid_t f) {
                          auto v = h5_values<double>(f, "/particles/grains/velocity/value");
                          v.resize(v.size() - 3);
                          h5_replace(f, "/particles/grains/velocity/value", v, {1, v.size() / 3, 3});
                        }),
                 "/particles/grains/velocity/value", "expected 1 x 300 x 3");
  expect_refused(edited("flat-walls",
                        [](hid_t f) {
                          auto v = h5_values<double>(f, "/particles/walls/position/value");
                          h5_replace(f, "/particles/walls/position/value", v);
                        }),
                 "/particles/walls/position/value", "x 3");
  expect_refused(edited("no-frames",
                        [](hid_t f) {
                          h5_replace(f, kPositions, std::vector<double>{}, {0, 300, 3});
                        }),
                 kPositions, "expected 1 x 300 x 3");
}

// Last (one process runs them in order): the count, as a row of docs/STABILITY.md.
TEST_F(InitialGeometry, Summary) {
  granular::extremes::Row row("hostile: init.h5 geometry (overlaps, outside the cell, below a wall, shapes)");
  // The file as initialise wrote it runs.
  const auto o = program(
      dir_, "shear",
      "--config " + scene_ + " --in " + (dir_ / "init.h5").string() + " --out " + (dir_ / "run.h5").string());
  EXPECT_EQ(o.code, 0) << o.err;
  EXPECT_EQ(refused_, tried_);
  row.set_outcome(std::to_string(tried_) + " tried, " + std::to_string(refused_) +
                  " refused by shear, exit 2, one line naming file, dataset and grain; the untouched file runs");
}
