// The programs as users run them: bad scenes refused with exit 2 and no
// output, same seed same bits, a run stopped by SIGINT and resumed equal to an
// uninterrupted one, and a sheared Couette cell in momentum balance.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "granular/h5.hpp"
#include "programs.hpp"

using namespace granular::testing;
using nlohmann::json;

namespace {

json couette(double speed = 0.994, double e = 0.93) {
  return {{"name", "c"},
          {"seed", 5},
          {"geometry",
           {{"kind", "couette"},
            {"box", {0.5, 0.5, 0.497}},
            {"walls", {{"lattice", {10, 10}}, {"jitter", 0.1}, {"speed", speed}}}}},
          {"grains", {{"count", 1074}, {"solid_fraction", 0.565}}},
          {"collision", {{"restitution", e}}},
          {"run", {{"end", {{"t_star", 6}}}, {"sample", {{"t_star", 0.01}}}, {"snapshots", {{"t_star", {2, 4}}}}}}};
}

// The scene j written to a fresh folder `name`, initialised and sheared there: init.h5 and run.h5.
fs::path sheared(const std::string& name, const json& j) {
  const fs::path dir = scratch(name);
  const std::string s = write_scene(dir, j).string(), d = dir.string();
  EXPECT_EQ(shell(kBin + "/initialise --config " + s + " --out " + d + "/init.h5 2>/dev/null"), 0);
  EXPECT_EQ(shell(kBin + "/shear --config " + s + " --in " + d + "/init.h5 --out " + d + "/run.h5 2>/dev/null"), 0);
  return dir;
}

}  // namespace

TEST(Stages, BadScenesAreRefusedWithExitTwoAndNoOutput) {
  fs::path dir = scratch("bad");
  struct Case {
    std::string text, expect;
  };
  json tiny = couette();
  tiny["geometry"]["box"][2] = 0.03;
  json lattice = couette();
  lattice["geometry"]["walls"]["lattice"] = {40, 10};
  json crowded = couette();
  crowded["grains"]["solid_fraction"] = 0.63;
  json unknown = couette();
  unknown["grains"]["colour"] = "red";
  json wrong = couette();
  wrong["grains"]["count"] = "many";
  std::vector<Case> cases = {{"{\"name\": ", "malformed JSON"},
                             {unknown.dump(), "/grains"},
                             {wrong.dump(), "/grains/count: expected integer"},
                             {tiny.dump(), "/geometry/box/2"},
                             {lattice.dump(), "/geometry/walls/lattice/0"},
                             {crowded.dump(), "/grains/solid_fraction"}};
  for (const Case& c : cases) {
    std::ofstream(dir / "bad.json") << c.text;
    const int code = shell(kBin + "/initialise --config " + (dir / "bad.json").string() + " --out " +
                           (dir / "init.h5").string() + " 2> " + (dir / "err").string());
    const std::string err = slurp(dir / "err");
    EXPECT_EQ(code, 2) << c.text;
    EXPECT_NE(err.find("bad.json"), std::string::npos) << err;
    EXPECT_NE(err.find(c.expect), std::string::npos) << err;
    EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
    EXPECT_FALSE(fs::exists(dir / "init.h5"));
  }
  // An input written by the wrong stage.
  fs::path scene = write_scene(dir, couette());
  ASSERT_EQ(
      shell(kBin + "/initialise --config " + scene.string() + " --out " + (dir / "init.h5").string() + " 2>/dev/null"),
      0);
  EXPECT_EQ(shell(kBin + "/shear --config " + scene.string() + " --in " + (dir / "missing.h5").string() + " --out " +
                  (dir / "run.h5").string() + " 2>/dev/null"),
            2);
  std::ofstream(dir / "text.h5") << "not hdf5";
  EXPECT_EQ(shell(kBin + "/shear --config " + scene.string() + " --in " + (dir / "text.h5").string() + " --out " +
                  (dir / "run.h5").string() + " 2>/dev/null"),
            2);
  EXPECT_FALSE(fs::exists(dir / "run.h5"));
}

TEST(Stages, SameSeedSameBitsAndResumeEqualsUninterrupted) {
  fs::path dir = scratch("bits");
  json j = couette();
  // Long enough (1.9 CPU s on this machine) that both SIGINTs, 0.25 s into a run each, come
  // before its end, with room for an engine twice as fast (at 20 t* and 1.5 s a SIGINT each,
  // 3.1 CPU s, the second raced with the end). A SIGINT under load comes earlier in the run, not later.
  j["run"]["end"] = {{"t_star", 12}};
  j["run"]["checkpoint_seconds"] = 0.2;
  fs::path scene = write_scene(dir, j);
  const std::string s = scene.string(), d = dir.string();
  ASSERT_EQ(shell(kBin + "/initialise --config " + s + " --out " + d + "/a.init.h5 2>/dev/null"), 0);
  ASSERT_EQ(shell(kBin + "/initialise --config " + s + " --out " + d + "/b.init.h5 2>/dev/null"), 0);
  EXPECT_TRUE(same_results(dir / "a.init.h5", dir / "b.init.h5"));
  ASSERT_EQ(shell(kBin + "/shear --config " + s + " --in " + d + "/a.init.h5 --out " + d + "/a.run.h5 2>/dev/null"), 0);
  ASSERT_EQ(shell(kBin + "/shear --config " + s + " --in " + d + "/a.init.h5 --out " + d + "/b.run.h5 2>/dev/null"), 0);
  EXPECT_TRUE(same_results(dir / "a.run.h5", dir / "b.run.h5"));
  // Stopped twice by SIGINT, resumed each time.
  const std::string resume = kBin + "/shear --config " + s + " --in " + d + "/a.init.h5 --out " + d +
                             "/c.run.h5 --resume";
  EXPECT_EQ(shell("timeout --preserve-status -s INT 0.25 " + resume + " 2>/dev/null"), 130);
  EXPECT_FALSE(fs::exists(dir / "c.run.h5"));
  EXPECT_TRUE(fs::exists(dir / "c.run.h5.checkpoint"));
  EXPECT_EQ(shell("timeout --preserve-status -s INT 0.25 " + resume + " 2>/dev/null"), 130);
  ASSERT_EQ(shell(resume + " 2>/dev/null"), 0);
  EXPECT_FALSE(fs::exists(dir / "c.run.h5.checkpoint"));
  EXPECT_TRUE(same_results(dir / "a.run.h5", dir / "c.run.h5"));
}

TEST(Stages, ShearedCellIsInMomentumBalanceAndKeepsGrainsInside) {
  // Momentum balance, exactly: what the walls gave the grains (the integral
  // of the recorded stresses) is the change of the grains' momentum.
  const std::string d = sheared("couette", with(couette(), "/run/end", {{"t_star", 8}})).string();
  ASSERT_TRUE(fs::exists(d + "/run.h5"));
  using namespace granular;
  h5::File f = h5::File::open(d + "/run.h5"), init = h5::File::open(d + "/init.h5");
  const double sigma = h5::read_attr_double(f, "/particles/grains", "diameter");
  const double gamma = 2 * 0.994 / 0.497, dt = 0.01 * 0.497 / 0.994, area = 0.25;
  const double to_momentum = area * dt / (M_PI * sigma / (6 * gamma * gamma));  // P* sample -> momentum (unit mass)
  h5::Dims dims;
  auto v = h5::read<double>(f, "/particles/grains/velocity/value", &dims);
  auto v0 = h5::read<double>(init, "/particles/grains/velocity/value");
  const std::size_t n = dims[1], last = (dims[0] - 1) * n * 3;
  for (int axis : {0, 2}) {
    double change = 0;
    for (std::size_t i = 0; i < n; ++i) change += v[last + 3 * i + axis] - v0[3 * i + axis];
    const std::string kind = axis == 0 ? "shear" : "normal";
    auto top = h5::read<double>(f, "/observables/wall_" + kind + "_stress_top/value");
    auto bottom = h5::read<double>(f, "/observables/wall_" + kind + "_stress_bottom/value");
    ASSERT_EQ(top.size(), 800u);
    double given = 0, flux = 0;
    for (std::size_t k = 0; k < top.size(); ++k) {
      // top: P_top = -dp_z, tau_top = +dp_x; bottom: P_bottom = +dp_z, tau_bottom = -dp_x.
      given += (axis == 0 ? top[k] - bottom[k] : bottom[k] - top[k]) * to_momentum;
      flux += (std::abs(top[k]) + std::abs(bottom[k])) * to_momentum;
      if (axis == 2) {  // a wall can only push: normal stresses are never negative
        EXPECT_GE(top[k], 0.0);
        EXPECT_GE(bottom[k], 0.0);
      }
    }
    EXPECT_NEAR(given, change, 1e-9 * flux) << kind;
  }
  // Every snapshot: grains strictly between the walls.
  auto r = h5::read<double>(f, "/particles/grains/position/value", &dims);
  for (std::size_t k = 2; k < r.size(); k += 3) {
    EXPECT_GT(r[k], 0.0);
    EXPECT_LT(r[k], 0.497);
  }
  EXPECT_EQ(dims[0], 3u);  // two snapshots and the final state
}

TEST(Stages, WallWorkIsTheEnergyGainedPlusTheDissipated) {
  // Energy balance, exactly: what the moving walls did (U times the integral of the shear stresses)
  // is the grains' gain in kinetic energy plus what the collisions dissipated.
  const std::string d = sheared("energy", with(couette(0.994, 0.84), "/run/end", {{"t_star", 4}})).string();
  ASSERT_TRUE(fs::exists(d + "/run.h5"));
  using namespace granular;
  h5::File f = h5::File::open(d + "/run.h5"), init = h5::File::open(d + "/init.h5");
  const double sigma = h5::read_attr_double(f, "/particles/grains", "diameter");
  const double U = 0.994, gamma = 2 * U / 0.497, dt = 0.01 * 0.497 / U, area = 0.25, volume = area * 0.497;
  const double stress_scale = M_PI * sigma / (6 * gamma * gamma);  // momentum per area and time (unit mass) -> P*
  h5::Dims dims;
  auto v = h5::read<double>(f, "/particles/grains/velocity/value", &dims);
  auto v0 = h5::read<double>(init, "/particles/grains/velocity/value");
  const std::size_t last = (dims[0] - 1) * dims[1] * 3;
  double gained = 0, scale = 0;
  for (std::size_t k = 0; k < 3 * dims[1]; ++k) {
    gained += 0.5 * (v[last + k] * v[last + k] - v0[k] * v0[k]);
    scale += 0.5 * v0[k] * v0[k];
  }
  auto top = h5::read<double>(f, "/observables/wall_shear_stress_top/value");
  auto bottom = h5::read<double>(f, "/observables/wall_shear_stress_bottom/value");
  auto lost = h5::read<double>(f, "/observables/dissipation/value");
  ASSERT_EQ(lost.size(), top.size());
  double work = 0, dissipated = 0;
  for (std::size_t k = 0; k < top.size(); ++k) {
    work += U * (top[k] + bottom[k]) * area * dt / stress_scale;
    dissipated += lost[k] * volume * dt * gamma / stress_scale;
  }
  EXPECT_GT(dissipated, 10 * scale);  // the walls drive it: far more than the start's energy went through
  EXPECT_NEAR(work, gained + dissipated, 1e-9 * work);
}

TEST(Stages, LeesEdwardsResumeEqualsUninterrupted) {
  fs::path dir = scratch("lees-edwards");
  json j = {{"name", "le"},
            {"seed", 4},
            {"geometry", {{"kind", "lees-edwards"}, {"box", {1.0, 1.0, 1.0}}, {"shear_rate", 2.0}}},
            {"grains", {{"count", 600}, {"solid_fraction", 0.4}}},
            {"collision", {{"restitution", 0.9}}},
            {"run",
             {{"end", {{"t_star", 100}}},  // 1 CPU s: four times the SIGINT's 0.25 s
              {"sample", {{"t_star", 0.1}}},
              {"free_times", {{"t_star", 5}}},
              {"checkpoint_seconds", 0.2}}}};
  fs::path scene = write_scene(dir, j);
  const std::string s = scene.string(), d = dir.string();
  ASSERT_EQ(shell(kBin + "/initialise --config " + s + " --out " + d + "/init.h5 2>/dev/null"), 0);
  ASSERT_EQ(shell(kBin + "/shear --config " + s + " --in " + d + "/init.h5 --out " + d + "/a.run.h5 2>/dev/null"), 0);
  const std::string resume = kBin + "/shear --config " + s + " --in " + d + "/init.h5 --out " + d + "/c.run.h5 --resume";
  EXPECT_EQ(shell("timeout --preserve-status -s INT 0.25 " + resume + " 2>/dev/null"), 130);
  EXPECT_TRUE(fs::exists(dir / "c.run.h5.checkpoint"));
  ASSERT_EQ(shell(resume + " 2>/dev/null"), 0);
  EXPECT_TRUE(same_results(dir / "a.run.h5", dir / "c.run.h5"));
  using namespace granular;
  h5::Dims dims;
  h5::read<double>(h5::File::open(d + "/a.run.h5"), "/observables/stress_tensor/value", &dims);
  EXPECT_EQ(dims, (h5::Dims{1000, 3, 3}));
}

TEST(Stages, StillWallsElasticConserveEnergyInelasticCools) {
  fs::path dir = scratch("still");
  for (double e : {1.0, 0.9}) {
    json j = couette(0.0, e);
    j["initialise"] = {{"temperature", 0.01}};
    j["run"] = {{"end", {{"time", 0.5}}}, {"sample", {{"time", 0.01}}}};
    fs::path scene = write_scene(dir, j);
    const std::string s = scene.string(), d = dir.string();
    ASSERT_EQ(shell(kBin + "/initialise --config " + s + " --out " + d + "/init.h5 2>/dev/null"), 0);
    ASSERT_EQ(shell(kBin + "/shear --config " + s + " --in " + d + "/init.h5 --out " + d + "/run.h5 2>/dev/null"), 0);
    granular::h5::File f = granular::h5::File::open(d + "/run.h5");
    auto ke = granular::h5::read<double>(f, "/observables/kinetic_energy_translational/value");
    const double first = ke.front(), last = ke.back();
    if (e == 1.0) {
      EXPECT_NEAR(last / first, 1.0, 1e-10);
    } else {
      EXPECT_LT(last, 0.5 * first);
    }
    fs::remove(dir / "run.h5");
    fs::remove(dir / "init.h5");
  }
}
