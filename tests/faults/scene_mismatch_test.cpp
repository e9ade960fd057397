// A file analysed or continued with another scene: spectra given a scene with
// another wall speed once reported 3333 Hz for a run at 662.7 Hz, exit 0.
// Every stage compares the scene stored in its input (/parameters@scene_json)
// with the one given over the keys of scene_match.hpp and refuses the first
// that differs; what may differ (analysis settings, the run's observers, the
// name; for init.h5 also the collision law) still runs.
#include <gtest/gtest.h>

#include "extremes/extremes.hpp"
#include "programs.hpp"

using namespace granular::testing;
using nlohmann::json;

namespace {

json base_scene() { return small_couette_measured("mismatch", 8, 300, 0.05); }

class SceneMismatch : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = scratch("scene-mismatch");
    const std::string good = write_scene(dir_, base_scene()).string(), d = dir_.string();
    ASSERT_EQ(program(dir_, "initialise", "--config " + good + " --out " + d + "/init.h5").code, 0);
    ASSERT_EQ(program(dir_, "shear", "--config " + good + " --in " + d + "/init.h5 --out " + d + "/run.h5").code, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  static auto run(const std::string& stage, const json& j, const std::string& in, const std::string& name) {
    const std::string config = write_scene(dir_, j, name + ".json").string();
    const fs::path out = dir_ / (name + ".out.h5");
    auto o = program(dir_, stage, "--config " + config + " --in " + (dir_ / in).string() + " --out " + out.string());
    fs::remove(out);
    fs::remove(config);
    return o;
  }
  static void expect_refused(const std::string& stage, const std::string& in, const std::string& pointer,
                             const json& value) {
    ++tried_;
    const auto o = run(stage, with(base_scene(), pointer, value), in, "refused");
    EXPECT_EQ(o.code, 2) << stage << " " << pointer << "\n" << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_NE(o.err.find(in + ": /parameters@scene_json: " + pointer + " is "), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("expected"), std::string::npos) << o.err;
    refused_ += o.code == 2;
  }
  static void expect_accepted(const std::string& stage, const std::string& in, const std::string& pointer,
                              const json& value) {
    const auto o = run(stage, with(base_scene(), pointer, value), in, "accepted");
    EXPECT_EQ(o.code, 0) << stage << " " << pointer << "\n" << o.err;
  }

  static fs::path dir_;
  static int tried_, refused_;
};
fs::path SceneMismatch::dir_;
int SceneMismatch::tried_ = 0, SceneMismatch::refused_ = 0;

}  // namespace

TEST_F(SceneMismatch, ARunAnalysedWithAnotherSceneIsRefused) {
  expect_refused("spectra", "run.h5", "/geometry/walls/speed", 3.0);
  expect_refused("spectra", "run.h5", "/grains/density", 7800.0);
  expect_refused("measure-gr", "run.h5", "/collision/restitution", 0.5);
  expect_refused("measure-order", "run.h5", "/seed", 9);
  expect_refused("measure-gr", "run.h5", "/geometry/walls/jitter", 0.3);
  expect_refused("spectra", "run.h5", "/collision/tc", 1e-6);
}

TEST_F(SceneMismatch, APackingRunWithAnotherSceneIsRefused) {
  expect_refused("shear", "init.h5", "/seed", 9);
  expect_refused("shear", "init.h5", "/geometry/walls/speed", 2.0);
  expect_refused("shear", "init.h5", "/initialise/temperature", 0.01);
}

TEST_F(SceneMismatch, WhatMayDifferStillRuns) {
  expect_accepted("spectra", "run.h5", "/analysis/spectra/pdf_bins", 30);
  expect_accepted("measure-gr", "run.h5", "/name", "renamed");
  expect_accepted("measure-order", "run.h5", "/run/snapshots", {{"t_star", {1, 2, 3, 3.5}}});
  expect_accepted("spectra", "run.h5", "/run/checkpoint_seconds", 10);
  // One packing serves any collision law, length and observers (the tradeoff sweep).
  expect_accepted("shear", "init.h5", "/collision/tc", 1e-6);
  expect_accepted("shear", "init.h5", "/run/end", {{"t_star", 2}});
  expect_accepted("shear", "init.h5", "/grains/density", 7800.0);
}

// Last (one process runs them in order): the count, as a row of docs/STABILITY.md.
TEST_F(SceneMismatch, Summary) {
  granular::extremes::Row row("hostile: init.h5 / run.h5 used with another scene (wall speed, density, seed...)");
  EXPECT_EQ(refused_, tried_);
  row.set_outcome(std::to_string(tried_) + " tried, " + std::to_string(refused_) +
                  " refused naming the first differing JSON pointer, exit 2; analysis, /run and /name may differ");
}
