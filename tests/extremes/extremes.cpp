// The extremes matrix's helpers (extremes.hpp), compiled once: the engines of
// every rule that run_checked instantiates, and the scenes' JSON, would
// otherwise be compiled again in every suite that includes the header.
#include "extremes.hpp"

namespace granular::extremes {

nlohmann::json periodic(int n, double phi, double e) {
  return {{"name", "periodic"},
          {"seed", 11},
          {"geometry", {{"kind", "periodic"}, {"box", {1.0, 1.0, 1.0}}}},
          {"grains", {{"count", n}, {"solid_fraction", phi}}},
          {"collision", {{"restitution", e}}},
          {"initialise", {{"temperature", 1.0}}}};
}
nlohmann::json couette(int n, double phi, double speed, double e) {
  return {{"name", "couette"},
          {"seed", 11},
          {"geometry",
           {{"kind", "couette"},
            {"box", {0.5, 0.5, 0.497}},
            {"walls", {{"lattice", {10, 10}}, {"jitter", 0.1}, {"speed", speed}}}}},
          {"grains", {{"count", n}, {"solid_fraction", phi}}},
          {"collision", {{"restitution", e}}},
          {"initialise", {{"temperature", 1e-4}}}};
}

Invariants check(const World& w, double sigma, double T) {
  Invariants out;
  const State& s = w.state;
  const Geometry& g = w.geometry;
  for (int i = 0; i < s.grains; ++i) {
    const Vec3 r = s.position_at(i, T);
    if (!r.allFinite() || !s.v.col(i).allFinite() || (s.has_spin() && !s.w.col(i).allFinite())) out.finite = false;
    for (int d = 0; d < 3; ++d) {
      // Between walls: strictly between the backstops. Along a periodic side
      // the engine wraps a grain when it renews its neighbourhood, so it may
      // be past the side by less than its neighbourhood's reach (under sigma).
      const bool walled = d == 2 && g.planes;
      const double slack = walled ? 0.0 : sigma;
      const double lo = (walled ? g.z_min : 0.0) - slack, hi = (walled ? g.z_max : g.box[d]) + slack;
      out.outside = std::max({out.outside, (lo - r[d]) / sigma, (r[d] - hi) / sigma});
    }
  }
  if (out.finite) out.overlap = largest_overlap(w, sigma, T);
  return out;
}

Invariants final_state_invariants(const Scene& scene, const std::filesystem::path& run) {
  World w = make_world(scene);
  const h5::File f = h5::File::open(run.string());
  h5::Dims dims;
  const auto r = h5::read<double>(f, "/particles/grains/position/value", &dims);
  const std::size_t last = (dims[0] - 1) * dims[1] * 3;
  State& s = w.state;
  std::copy(r.begin() + static_cast<long>(last), r.end(), s.r.data());
  if (s.walls() > 0) {
    const auto rw = h5::read<double>(f, "/particles/walls/position/value");
    std::copy(rw.begin(), rw.end(), s.r.data() + 3 * s.grains);
  }
  s.t.setZero();
  return check(w, scene.diameter, 0.0);
}

World initial_world(const Scene& scene) {
  World w = make_world(scene);
  compress(scene, w);
  thermalise(scene, w);
  return w;
}

Result run_checked(const Scene& scene, World& w, std::uint64_t collisions, int blocks) {
  return with_rule(scene, [&](auto rule) {
    using Rule = decltype(rule);
    Engine<Rule> engine(w.geometry, w.state, rule, scene.collision.tc);
    engine.start(0.0);
    Result r;
    const double E0 = kinetic_energy(w.state);
    double previous = E0;
    std::uint64_t budget = 10000 * collisions + 10000000;
    for (int b = 1; b <= blocks; ++b) {
      const std::uint64_t target = collisions * b / blocks;
      StopReason why = StopReason::Budget;
      while (budget > 0) {
        const std::uint64_t events = std::min<std::uint64_t>(budget, 1 << 20);
        budget -= events;
        why = engine.run(scene.end_time, target, events);
        if (why != StopReason::Budget) break;
      }
      const Invariants inv = check(w, scene.diameter, engine.now());
      r.finite = r.finite && inv.finite;
      r.worst_overlap = std::max(r.worst_overlap, inv.overlap);
      r.worst_outside = std::max(r.worst_outside, inv.outside);
      const double E = kinetic_energy(w.state);
      if (E0 > 0) r.energy_rise = std::max(r.energy_rise, (E - previous) / E0);
      previous = E;
      r.collisions = engine.stats.collisions;
      r.end_time = engine.now();
      r.ended = why != StopReason::Budget;
      if (why != StopReason::Collisions) break;
    }
    r.energy_drift = E0 > 0 ? (kinetic_energy(w.state) - E0) / E0 : 0.0;
    return r;
  });
}

Row::~Row() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string id = std::string(info->test_suite_name()) + "." + info->name();
  std::string file = id + "." + scene_;
  for (char& c : file)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.') c = '_';
  bool failed = false;  // a failure since this row began, not earlier in the same test
  for (int k = parts_; k < result()->total_part_count(); ++k)
    failed = failed || result()->GetTestPartResult(k).failed();
  std::filesystem::path dir = std::filesystem::path(GRANULAR_BIN_DIR) / ".." / "stability-rows";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / (file + ".md")) << "| " << scene_ << " | " << grains_ << " | " << collisions_ << " | " << overlap_
                                      << " | " << drift_ << " | " << (failed ? "**FAILED**: " : "") << outcome_
                                      << " | `" << id << "` |\n";
}

const ::testing::TestResult* Row::result() { return ::testing::UnitTest::GetInstance()->current_test_info()->result(); }

}  // namespace granular::extremes
