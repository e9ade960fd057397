// Normal restitution from elastic to nearly fully inelastic, with and
// without the TC model: elastic gases keep their energy, inelastic ones only
// lose it, and a gas that collapses without tc is stopped with the message
// naming /collision/tc instead of looping.
#include "extremes.hpp"
#include "programs.hpp"

using namespace granular;
using namespace granular::extremes;
using granular::testing::program;
using granular::testing::scratch;
using granular::testing::write_scene;

namespace {

// About 1/500 of the initial mean free time of the gas above (5e-3 s).
constexpr double kTc = 1e-5;

Scene gas(double e, bool tc) {
  nlohmann::json j = periodic(kGasGrains, kGasPhi, e);
  if (tc) j["collision"]["tc"] = kTc;
  return scene_from_json(j, "<extremes>");
}

std::string label(double e, bool tc) {
  return "periodic, phi 0.4, e = " + (e == 1 - 1e-12 ? std::string("1 - 1e-12") : short_number(e)) +
         (tc ? ", tc 1e-5 s" : "");
}

void inelastic(double e, bool tc) {
  Row row(label(e, tc));
  const Scene scene = gas(e, tc);
  World w = initial_world(scene);
  const Result r = run_checked(scene, w, kGasCooling);
  expect_invariants(r);
  EXPECT_LT(r.energy_rise, 1e-12) << "an inelastic collision added energy";
  EXPECT_LT(r.energy_drift, -0.5) << "a gas with e = " << e << " should have cooled over 200 collisions per grain";
  row.set(r, "cooled to " + short_number(1 + r.energy_drift) + " of E0", std::to_string(kGasGrains));
}

}  // namespace

TEST(Restitution, ElasticKeepsEnergy) {
  for (bool tc : {false, true}) {
    Row row(label(1.0, tc));
    const Scene scene = gas(1.0, tc);
    World w = initial_world(scene);
    const Result r = run_checked(scene, w, kGasCollisions);
    expect_invariants(r);
    EXPECT_LT(std::abs(r.energy_drift), 1e-10);
    row.set(r, "energy conserved", std::to_string(kGasGrains));
  }
}

TEST(Restitution, NearlyElasticLosesAlmostNothing) {
  Row row(label(1 - 1e-12, false));
  const Scene scene = gas(1 - 1e-12, false);
  World w = initial_world(scene);
  const Result r = run_checked(scene, w, kGasCollisions);
  expect_invariants(r);
  EXPECT_LT(r.energy_rise, 1e-12);
  // Each collision keeps all but ~1e-12 of the pair's normal energy.
  EXPECT_LT(r.energy_drift, 1e-12);
  EXPECT_GT(r.energy_drift, -1e-8);
  row.set(r, "energy drift within round-off of the 1e-12 loss", std::to_string(kGasGrains));
}

TEST(Restitution, HalfCoolsWithoutTc) { inelastic(0.5, false); }
TEST(Restitution, HalfCoolsWithTc) { inelastic(0.5, true); }
TEST(Restitution, PointOneCoolsWithTc) { inelastic(0.1, true); }

// Without tc the e = 0.1 gas collapses within a few thousand collisions: the
// shear program must stop with the TC message, exit 2, and leave no output.
// shear on `j` run to 2e7 collisions in `dir`, after initialise (which must succeed).
static granular::testing::Outcome run_to_collapse(const std::filesystem::path& dir, nlohmann::json j) {
  j["run"] = {{"end", {{"collisions", 20000000}}}, {"sample", {{"time", 1e-3}}}};
  const std::string s = write_scene(dir, j).string(), d = dir.string();
  EXPECT_EQ(program(dir, "initialise", "--config " + s + " --out " + d + "/init.h5").code, 0);
  return program(dir, "shear", "--config " + s + " --in " + d + "/init.h5 --out " + d + "/run.h5");
}

TEST(Restitution, PointOneWithoutTcStopsWithTheTcMessage) {
  Row row(label(0.1, false) + " (programs)");
  const auto dir = scratch("extremes-collapse");
  nlohmann::json j = periodic(kGasGrains, kGasPhi, 0.1);
  const auto o = run_to_collapse(dir, j);
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("/collision/tc"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("inelastic collapse"), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "run.h5"));
  row.set_grains(kGasGrains);
  const auto at = std::min(o.err.find("/collision/tc"), o.err.size());
  row.set_outcome("shear stops: \"" + o.err.substr(at, o.err.find(" at t") - at) + "\", exit " + std::to_string(o.code));
  std::filesystem::remove_all(dir);
}

// With the TC model on but its time too short (0: no collision is elastic), the collapse message asks
// for a longer tc, not for setting one (it once did).
TEST(Restitution, PointOneWithTcZeroAsksForALongerTc) {
  Row row(label(0.1, false) + ", tc 0 s (programs)");
  const auto dir = scratch("extremes-collapse-tc");
  nlohmann::json j = periodic(kGasGrains, kGasPhi, 0.1);
  j["collision"]["tc"] = 0.0;
  const auto o = run_to_collapse(dir, j);
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("inelastic collapse"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("tc = 0 s; expected a longer collision.tc"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("expected collision.tc, the TC model's time"), std::string::npos) << o.err;
  EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
  row.set_grains(kGasGrains);
  row.set_outcome("shear stops asking for a longer tc, exit " + std::to_string(o.code));
  std::filesystem::remove_all(dir);
}

// A sheared cell at low restitution: with tc it runs; without, it either runs
// or stops with the TC message, never anything else.
TEST(Restitution, ShearedCellAtLowRestitution) {
  for (double e : {0.5, 0.1}) {
    for (bool tc : {true, false}) {
      Row row("Couette, phi 0.45, U 0.994, e = " + short_number(e) + (tc ? ", tc 1e-6 s" : "") + " (programs)");
      const auto dir = scratch("extremes-sheared");
      nlohmann::json j = couette(600, 0.45, 0.994, e);
      if (tc) j["collision"]["tc"] = 1e-6;
      j["run"] = {{"end", {{"collisions", 400000}}}, {"sample", {{"t_star", 0.05}}}};
      const std::string s = write_scene(dir, j).string(), d = dir.string();
      ASSERT_EQ(program(dir, "initialise", "--config " + s + " --out " + d + "/init.h5").code, 0);
      const auto o = program(dir, "shear", "--config " + s + " --in " + d + "/init.h5 --out " + d + "/run.h5");
      if (tc) {
        EXPECT_EQ(o.code, 0) << o.err;
      }
      const bool stopped = o.code == 2 && o.err.find("/collision/tc") != std::string::npos;
      EXPECT_TRUE(o.code == 0 || stopped) << o.err;
      row.set_grains(600);
      if (o.code == 0) {
        const Scene scene = load_scene(s);
        const auto inv = final_state_invariants(scene, dir / "run.h5");
        EXPECT_TRUE(inv.finite);
        EXPECT_LT(inv.overlap, kOverlapLimit);
        EXPECT_LT(inv.outside, kOverlapLimit);
        Result r;
        r.collisions = 400000;
        r.energy_drift = NAN;  // the walls heat the cell
        r.worst_overlap = inv.overlap;
        row.set(r, "ran to its end (final state checked)");
      } else {
        row.set_outcome(stopped ? "shear stops with the TC message, exit 2" : "exit " + std::to_string(o.code));
      }
      std::filesystem::remove_all(dir);
    }
  }
}
