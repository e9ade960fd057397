// Solid fraction from a near vacuum to the edge of jamming: the dilute and
// dense elastic gases keep their energy; at and above random close packing
// packing is refused before any work (the scene itself is valid: a crystal
// made elsewhere can be that dense), and just below it the compression either
// reaches the target or gives up with a message naming /grains/solid_fraction.
#include "extremes.hpp"
#include "granular/error.hpp"

using namespace granular;
using namespace granular::extremes;

namespace {

void elastic(int n, double phi, std::uint64_t collisions) {
  Row row("periodic, phi " + short_number(phi) + ", e = 1");
  const Scene scene = scene_from_json(periodic(n, phi), "<extremes>");
  World w = initial_world(scene);
  const Result r = run_checked(scene, w, collisions);
  expect_invariants(r);
  EXPECT_EQ(r.collisions, collisions);
  EXPECT_LT(std::abs(r.energy_drift), 1e-10);
  row.set(r, "energy conserved", std::to_string(n));
}

std::string refusal(const nlohmann::json& j) {
  try {
    require_packable(scene_from_json(j, "scene.json"));
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

// A free path of ~100 cells per collision: cell crossings dominate, 1160 neighbourhood
// renewals a collision (engine-bench --n 1000 --phi 0.001): 5000 collisions are 6e6 of them.
TEST(Density, NearVacuum) { elastic(1000, 1e-3, 5000); }
TEST(Density, Dense) { elastic(500, 0.58, 300000); }

TEST(Density, AtAndAboveRandomClosePackingRefusedBeforeAnyWork) {
  Row row("periodic, phi 0.645 / 0.70 / 0.75; Couette phi 0.61");
  for (double phi : {0.645, 0.70}) {
    const std::string why = refusal(periodic(500, phi));
    EXPECT_NE(why.find("scene.json: /grains/solid_fraction"), std::string::npos) << why;
    EXPECT_NE(why.find("random close packing"), std::string::npos) << why;
  }
  const std::string schema = refusal(periodic(500, 0.75));  // above the fcc limit 0.7405: the schema's range
  EXPECT_NE(schema.find("/grains/solid_fraction"), std::string::npos) << schema;
  EXPECT_NE(schema.find("exclusiveMaximum"), std::string::npos) << schema;
  // Between walls the hemispheres take their share: 0.61 of the box is 0.647 of the free volume.
  const std::string walls = refusal(couette(1100, 0.61));
  EXPECT_NE(walls.find("/grains/solid_fraction"), std::string::npos) << walls;
  row.set_outcome("refused by initialise: \"" + walls.substr(walls.find("the grains")) + "\"");
}

// phi 0.63, just under the refusal: reach it and run, or give up clearly.
TEST(Density, EdgeOfJammingReachedOrRefused) {
  Row row("periodic, phi 0.63, e = 1");
  row.set_grains(500);
  nlohmann::json j = periodic(500, 0.63);
  j["initialise"]["max_collisions_per_grain"] = 4000;
  const Scene scene = scene_from_json(j, "scene.json");
  World w = make_world(scene);
  try {
    compress(scene, w);
  } catch (const InputError& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find("scene.json: /grains/solid_fraction: the compression jammed"), std::string::npos) << why;
    row.set_outcome("compression gives up: \"" + why.substr(why.find("the compression")) + "\"");
    return;
  }
  thermalise(scene, w);
  const Result r = run_checked(scene, w, 300000);
  expect_invariants(r);
  EXPECT_LT(std::abs(r.energy_drift), 1e-10);
  row.set(r, "reached; energy conserved");
}
