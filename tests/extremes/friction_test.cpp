// Walton's friction from none to always sticking, with the three sticking
// restitutions: elastic (e = 1) collisions keep the energy exactly where the
// tangential restitution is -1 or +1 in every collision, and lose it, never
// gain it, otherwise.
#include "extremes.hpp"

using namespace granular;
using namespace granular::extremes;

namespace {

struct Case {
  double mu, beta0, e;
};

std::string label(const Case& c) {
  return "periodic, phi 0.4, e = " + short_number(c.e) + ", mu = " + short_number(c.mu) +
         ", beta0 = " + short_number(c.beta0);
}

Result run(const Case& c, Row& row, std::uint64_t collisions = kGasCollisions) {
  nlohmann::json j = periodic(kGasGrains, kGasPhi, c.e);
  j["collision"]["friction"] = c.mu;
  j["collision"]["beta0"] = c.beta0;
  const Scene scene = scene_from_json(j, "<extremes>");
  World w = initial_world(scene);
  const Result r = run_checked(scene, w, collisions);
  expect_invariants(r);
  EXPECT_LT(r.energy_rise, 1e-12) << "a collision added energy";
  row.set_grains(kGasGrains);
  return r;
}

}  // namespace

// mu = 0 is the smooth rule whatever beta0 says: no spin, energy kept.
TEST(Friction, ZeroIsSmooth) {
  const Case c{0.0, 0.4, 1.0};
  Row row(label(c));
  const Result r = run(c, row);
  EXPECT_LT(std::abs(r.energy_drift), 1e-10);
  row.set(r, "smooth rule (no spin): energy conserved");
}

// beta = min(beta0, -1 + ...) = -1 in every collision: no tangential impulse.
TEST(Friction, BetaMinusOneKeepsEnergyAtAnyMu) {
  for (double mu : {1e-9, 10.0}) {
    const Case c{mu, -1.0, 1.0};
    Row row(label(c));
    const Result r = run(c, row);
    EXPECT_LT(std::abs(r.energy_drift), 1e-10);
    row.set(r, "energy conserved");
  }
}

// mu = 1e-9: sliding in almost every collision with beta ~ -1 + 7e-9 |g_n|/|g_t|,
// so the loss is of order 1e-8 per collision, not zero and not more.
TEST(Friction, TinyMuLosesAlmostNothing) {
  for (double beta0 : {0.0, 1.0}) {
    const Case c{1e-9, beta0, 1.0};
    Row row(label(c));
    const Result r = run(c, row);
    EXPECT_LT(r.energy_drift, 0.0);
    EXPECT_GT(r.energy_drift, -1e-4);
    row.set(r, "energy non-increasing, loss ~ mu");
  }
}

// beta = +1 in every collision (mu so large that no contact slides): the
// tangential contact velocity reverses elastically and the energy is kept.
TEST(Friction, PerfectlyRoughElasticKeepsEnergy) {
  const Case c{1e9, 1.0, 1.0};
  Row row(label(c));
  const Result r = run(c, row);
  EXPECT_LT(std::abs(r.energy_drift), 1e-10);
  row.set(r, "energy conserved (translational + rotational)");
}

// mu = 10 sticks unless a contact is grazing (|g_t| > 70 |g_n| at e = 1):
// beta0 = 1 then loses energy only in those.
TEST(Friction, LargeMuSticksAndSlidesWhenGrazing) {
  const Case c{10.0, 1.0, 1.0};
  Row row(label(c));
  const Result r = run(c, row);
  EXPECT_LT(r.energy_drift, 0.0);
  row.set(r, "energy non-increasing (grazing contacts slide)");
}

TEST(Friction, LargeMuStickingWithoutTangentialRestitutionCools) {
  const Case c{10.0, 0.0, 1.0};
  Row row(label(c));
  const Result r = run(c, row, kGasCooling);
  EXPECT_LT(r.energy_drift, -0.5);
  row.set(r, "cools to " + short_number(1 + r.energy_drift) + " of E0");
}

TEST(Friction, LargeMuInelasticWithTcCools) {
  const Case c{10.0, 0.0, 0.5};
  Row row(label(c) + ", tc 1e-5 s");
  nlohmann::json j = periodic(kGasGrains, kGasPhi, c.e);
  j["collision"]["friction"] = c.mu;
  j["collision"]["beta0"] = c.beta0;
  j["collision"]["tc"] = 1e-5;
  const Scene scene = scene_from_json(j, "<extremes>");
  World w = initial_world(scene);
  const Result r = run_checked(scene, w, kGasCooling);
  expect_invariants(r);
  EXPECT_LT(r.energy_rise, 1e-12);
  EXPECT_LT(r.energy_drift, -0.5);
  row.set(r, "cools to " + short_number(1 + r.energy_drift) + " of E0", std::to_string(kGasGrains));
}
