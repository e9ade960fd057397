// The three measure stages end to end on a run.h5 the test writes itself
// (synthetic_run.hpp): the stage contract (exit codes, provenance, refusing the
// wrong input, no file left on failure) and answers known from the construction.
#include "granular/analysis/run_layout.hpp"
#include "granular/content_seal.hpp"
#include "granular/error.hpp"
#include "granular/h5.hpp"
#include "synthetic_run.hpp"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>

using namespace granular;
using granular::analysis::testing::SyntheticRun;
namespace fs = std::filesystem;

namespace {

class Stages : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = fs::temp_directory_path() / ("granular-analysis-stages-" + std::to_string(::getpid()));
    scene_ = SyntheticRun::write(dir_);
    // The same scene with every window open (null: the whole run).
    nlohmann::json all = SyntheticRun::scene_json();
    all["analysis"] = nlohmann::json::object();
    fs::create_directories(dir_ / "all");
    std::ofstream(dir_ / "all" / "scene.json") << all.dump();
  }
  // GRANULAR_KEEP_TEST_FILES=1 keeps the files for a look with h5dump.
  static void TearDownTestSuite() {
    if (!std::getenv("GRANULAR_KEEP_TEST_FILES")) fs::remove_all(dir_);
  }

  // Runs a stage; returns its exit code.
  static int run(const std::string& stage, const std::string& in, const std::string& out,
                 const std::string& scene = scene_) {
    const std::string cmd = std::string(GRANULAR_BIN_DIR) + "/" + stage + " --config " + scene + " --in " + in +
                            " --out " + out + " 2>" + (dir_ / (stage + ".err")).string();
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static std::string path(const std::string& name) { return (dir_ / name).string(); }
  static std::string err(const std::string& stage) {
    std::ifstream in(dir_ / (stage + ".err"));
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  static fs::path dir_;
  static std::string scene_;
};
fs::path Stages::dir_;
std::string Stages::scene_;

double at_peak(const std::vector<double>& x, const std::vector<double>& y, double above = 0) {
  std::size_t best = 0;
  for (std::size_t k = 0; k < y.size(); ++k)
    if (x[k] > above && (x[best] <= above || y[k] > y[best])) best = k;
  return x[best];
}

}  // namespace

TEST_F(Stages, MeasureGr) {
  // A window over the whole run: three snapshots, the repeated final state once.
  ASSERT_EQ(run("measure-gr", path("run.h5"), path("gr-all.h5"), path("all/scene.json")), 0) << err("measure-gr");
  EXPECT_EQ(h5::read<double>(h5::File::open(path("gr-all.h5")), "/rdf/frame_time"),
            (std::vector<double>{50.0, 150.0, 250.0}));
  ASSERT_EQ(run("measure-gr", path("run.h5"), path("gr.h5")), 0) << err("measure-gr");
  const h5::File f = h5::File::open(path("gr.h5"));
  EXPECT_EQ(h5::read_attr_string(f, "/parameters", "stage"), "measure-gr");
  EXPECT_EQ(h5::read_attr_string(f, "/parameters", "input_sha256"), sha256_of_file(path("run.h5")));
  const auto r = h5::read<double>(f, "/rdf/r_star"), g = h5::read<double>(f, "/rdf/g");
  ASSERT_EQ(r.size(), 200u);
  ASSERT_EQ(g.size(), 200u);
  EXPECT_EQ(h5::read_attr_int(f, "/rdf", "frames"), 1);  // only the t* = 150 snapshot
  EXPECT_NEAR(at_peak(r, g), 2.0, 0.1);  // the crystal's contact shell
  EXPECT_EQ(h5::shape(f, "/projection/position"), (h5::Dims{static_cast<hsize_t>(SyntheticRun::grains()), 3}));
}

TEST_F(Stages, MeasureOrder) {
  ASSERT_EQ(run("measure-order", path("run.h5"), path("order.h5")), 0) << err("measure-order");
  const h5::File f = h5::File::open(path("order.h5"));
  EXPECT_EQ(h5::read<double>(f, "/order/time"), std::vector<double>{150.0});
  EXPECT_EQ(h5::read_attr_string(f, "/parameters", "stage"), "measure-order");
  EXPECT_EQ(h5::read<std::int64_t>(f, "/order/l"), (std::vector<std::int64_t>{4, 6, 8, 10}));
  // The crystal region is an fcc crystal with two free faces, whose grains
  // take farther neighbours: W6-hat stays fcc's, Q6 drops (docs/REFERENCES.md, "12-neighbour shells").
  const auto w = h5::read<double>(f, "/order/W_hat"), q = h5::read<double>(f, "/order/Q");
  EXPECT_NEAR(w[1], -0.013161, 0.002);
  EXPECT_LT(w[0], -0.1);
  EXPECT_GT(q[1], 0.4);
  // Grains inside the crystal, away from its faces, have fcc's own Q6.
  const auto x = h5::read<double>(f, "/projection/position"), qg = h5::read<double>(f, "/order/per_grain/Q");
  double q6 = 0;
  int inner = 0;
  for (long i = 0; i < SyntheticRun::crystal; ++i)
    if (x[3 * i + 2] > 0.25 && x[3 * i + 2] < 0.4) {
      q6 += qg[4 * i + 1];
      ++inner;
    }
  ASSERT_GT(inner, 50);
  EXPECT_NEAR(q6 / inner, 0.574524, 0.02);
  const auto c = h5::read<std::uint8_t>(f, "/order/crystalline");
  ASSERT_EQ(c.size(), static_cast<std::size_t>(SyntheticRun::grains()));
  const long crystal = std::count(c.begin(), c.begin() + SyntheticRun::crystal, 1);
  const long gas = std::count(c.begin() + SyntheticRun::crystal, c.end(), 1);
  EXPECT_GT(crystal, SyntheticRun::crystal * 3 / 4);
  EXPECT_EQ(gas, 0);
  EXPECT_LT(h5::read<double>(f, "/order/frames/z_max")[0], SyntheticRun::crystal_top() + SyntheticRun::sigma);
  // MSD: the still crystal does not move; the gas walks, <dZ*^2> = 0.05^2 per frame.
  const auto tau = h5::read<double>(f, "/msd/tau_star");
  const auto mc = h5::read<double>(f, "/msd/crystal"), mf = h5::read<double>(f, "/msd/fluid");
  ASSERT_EQ(tau.size(), 100u);
  EXPECT_NEAR(tau[0], 0.05, 1e-9);
  EXPECT_NEAR(mc.back(), 0.0, 1e-12);
  EXPECT_NEAR(mf.back() / (0.0025 * 100), 1.0, 0.25);
  EXPECT_GE(h5::read_attr_int(f, "/path", "grain"), SyntheticRun::crystal);
  EXPECT_EQ(h5::shape(f, "/path/position"), (h5::Dims{201, 3}));
}

TEST_F(Stages, Spectra) {
  ASSERT_EQ(run("spectra", path("run.h5"), path("spectra.h5")), 0) << err("spectra");
  const h5::File f = h5::File::open(path("spectra.h5"));
  EXPECT_EQ(h5::read_attr_string(f, "/parameters", "stage"), "spectra");
  EXPECT_NEAR(h5::read_attr_double(f, "/pdf", "mean"), SyntheticRun::mean_p, 0.02);
  // Variance: the line's 2^2 / 2 plus the noise's 1.
  EXPECT_NEAR(h5::read_attr_double(f, "/pdf", "std"), std::sqrt(3.0), 0.03);
  const auto fq = h5::read<double>(f, "/psd/frequency_hz"), p = h5::read<double>(f, "/psd/power");
  EXPECT_NEAR(at_peak(fq, p, 1.0), SyntheticRun::line_hz, fq[1]);
  const auto fw = h5::read<double>(f, "/psd/welch/frequency_hz"), pw = h5::read<double>(f, "/psd/welch/power");
  EXPECT_NEAR(at_peak(fw, pw, 1.0), SyntheticRun::line_hz, fw[1]);
  EXPECT_TRUE(h5::has_attr(f, "/fit", "low_slope"));
  EXPECT_NEAR(h5::read_attr_double(f, "/fit", "high_slope"), 0.0, 0.3);  // white noise above the line
  const auto ft = h5::read<double>(f, "/stft/frequency_hz");
  EXPECT_GE(ft.front(), 4.0);
  EXPECT_LE(ft.back(), 30.0);
  const h5::Dims d = h5::shape(f, "/stft/magnitude");
  ASSERT_EQ(d.size(), 2u);
  EXPECT_EQ(d[1], ft.size());
  const auto ts = h5::read<double>(f, "/stft/time_star");
  EXPECT_GT(ts.front(), 50.0);
  EXPECT_LT(ts.back(), 150.0);
}

TEST_F(Stages, RefuseTheWrongInputWithExit2AndLeaveNoFile) {
  ASSERT_EQ(run("measure-gr", path("run.h5"), path("gr2.h5")), 0);
  for (const char* stage : {"measure-gr", "measure-order", "spectra"}) {
    const std::string out = path(std::string(stage) + "-bad.h5");
    EXPECT_EQ(run(stage, path("gr2.h5"), out), 2) << stage;  // written by measure-gr, not shear
    EXPECT_NE(err(stage).find("/parameters@stage"), std::string::npos) << err(stage);
    EXPECT_EQ(run(stage, path("missing.h5"), out), 2) << stage;
    EXPECT_EQ(run(stage, path("run.h5"), out, path("missing.json")), 2) << stage;
    EXPECT_FALSE(fs::exists(out)) << stage;
  }
}

TEST_F(Stages, RefuseARunMadeForAnotherScene) {
  nlohmann::json other = SyntheticRun::scene_json();
  other["grains"]["count"] = SyntheticRun::grains() - 1;
  fs::create_directories(dir_ / "other");
  std::ofstream(dir_ / "other" / "scene.json") << other.dump();
  for (const char* stage : {"measure-gr", "measure-order", "spectra"}) {
    EXPECT_EQ(run(stage, path("run.h5"), path("other/out.h5"), path("other/scene.json")), 2) << stage;
    EXPECT_NE(err(stage).find("another scene"), std::string::npos) << err(stage);
  }
}

TEST_F(Stages, SpectraRefusesAPeriodicScene) {
  const std::string scene = SyntheticRun::write(dir_ / "periodic", "periodic");
  EXPECT_EQ(run("spectra", path("periodic/run.h5"), path("periodic/spectra.h5"), scene), 2);
  EXPECT_NE(err("spectra").find("Couette"), std::string::npos) << err("spectra");
}

// The cell list and the minimum image do not follow sliding images: the
// measurement box of a Lees-Edwards scene is refused (the stages exit 2), not
// taken as periodic.
TEST_F(Stages, TheMeasurementBoxRefusesALeesEdwardsScene) {
  const nlohmann::json le = {{"name", "le"},
                             {"geometry", {{"kind", "lees-edwards"}, {"box", {1.0, 1.0, 1.0}}, {"shear_rate", 1.0}}},
                             {"grains", {{"count", 2000}, {"solid_fraction", 0.3}}},
                             {"run", {{"end", {{"t_star", 1.0}}}}}};
  fs::create_directories(dir_ / "lees-edwards");
  const std::string scene = path("lees-edwards/scene.json");
  std::ofstream(scene) << le.dump();
  try {
    (void)analysis::box_of(load_scene(scene));
    ADD_FAILURE() << "box_of took a Lees-Edwards scene";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("Lees-Edwards"), std::string::npos) << e.what();
  }
}

TEST_F(Stages, HelpNamesEveryFlag) {
  for (const char* stage : {"measure-gr", "measure-order", "spectra"}) {
    const std::string cmd = std::string(GRANULAR_BIN_DIR) + "/" + stage + " --help > " + path("help.txt");
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    std::ifstream in(path("help.txt"));
    const std::string help(std::istreambuf_iterator<char>(in), {});
    for (const char* flag : {"--config", "--in", "--out"}) EXPECT_NE(help.find(flag), std::string::npos) << stage;
  }
}
