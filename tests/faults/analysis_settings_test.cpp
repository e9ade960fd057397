// Analysis settings and inputs once answered as internal errors (exit 1) or
// with NaN results and exit 0: an empty analysis.order.l, neighbours at or
// above the grain count, a huge cutoff_star, a tiny r_star_max, too few g(r)
// bins, a reversed fit band, measure-gr on grains all at one height,
// --config naming a folder, integer positions with a capped r_star_max, a
// centre far outside the cell. Each is refused with exit 2 and one line naming
// the key, and nothing is left in the output folder.
#include <gtest/gtest.h>

#include "extremes/extremes.hpp"
#include "h5_edits.hpp"
#include "programs.hpp"

using namespace granular::testing;
using nlohmann::json;

namespace {

json analysed_scene() { return small_couette_measured("analysis", 3, 400, 0.05); }

class AnalysisSettings : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = scratch("analysis-settings");
    const std::string good = write_scene(dir_, analysed_scene()).string(), d = dir_.string();
    ASSERT_EQ(program(dir_, "initialise", "--config " + good + " --out " + d + "/init.h5").code, 0);
    ASSERT_EQ(program(dir_, "shear", "--config " + good + " --in " + d + "/init.h5 --out " + d + "/run.h5").code, 0);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // A copy of run.h5 that `edit` changes and that is resealed: the checks behind the checksum.
  template <class Edit>
  static fs::path resealed_copy(const std::string& name, Edit edit) {
    const fs::path copy = dir_ / name;
    fs::copy_file(dir_ / "run.h5", copy);
    h5_edit(copy, edit);
    reseal(copy, "/parameters");
    return copy;
  }

  static void expect_refused(const std::string& stage, const std::string& name, const std::string& config,
                             const fs::path& in, const std::string& key) {
    ++tried_;
    const fs::path folder = dir_ / name;
    fs::create_directories(folder);
    const auto o = program(dir_, stage,
                           "--config " + config + " --in " + in.string() + " --out " + (folder / "out.h5").string());
    EXPECT_EQ(o.code, 2) << name << "\n" << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << name << "\n" << o.err;
    EXPECT_NE(o.err.find(key), std::string::npos) << name << ": " << key << "\n" << o.err;
    EXPECT_NE(o.err.find("expected"), std::string::npos) << name << "\n" << o.err;
    EXPECT_EQ(o.err.find("internal error"), std::string::npos) << name << "\n" << o.err;
    EXPECT_TRUE(listing(folder).empty()) << name;
    refused_ += o.code == 2;
  }
  static void setting(const std::string& stage, const std::string& name, const std::string& pointer, const json& value) {
    const std::string config = write_scene(dir_, with(analysed_scene(), pointer, value), name + ".json").string();
    expect_refused(stage, name, config, dir_ / "run.h5", pointer);
  }

  static fs::path dir_;
  static int tried_, refused_;
};
fs::path AnalysisSettings::dir_;
int AnalysisSettings::tried_ = 0, AnalysisSettings::refused_ = 0;

}  // namespace

TEST_F(AnalysisSettings, BondOrderSettingsOutOfReach) {
  setting("measure-order", "l-empty", "/analysis/order/l", json::array());
  setting("measure-order", "neighbours-all", "/analysis/order/neighbours", 400);
  setting("measure-order", "neighbours-more", "/analysis/order/neighbours", 999);
  setting("measure-order", "cutoff-huge", "/analysis/order/cutoff_star", 1e10);
}

TEST_F(AnalysisSettings, SettingsThatGaveNaN) {
  setting("measure-gr", "r-star-tiny", "/analysis/gr/r_star_max", 1e-10);
  setting("measure-gr", "bins-few", "/analysis/gr/bins", 5);
  setting("spectra", "fit-low-reversed", "/analysis/spectra/fit_low", {4.0, 0.5});
  setting("spectra", "fit-high-reversed", "/analysis/spectra/fit_high", {90.0, 30.0});
  setting("spectra", "stft-band-reversed", "/analysis/spectra/stft_band", {30.0, 4.0});
}

TEST_F(AnalysisSettings, DegeneratePositionsAndAFolderForAConfig) {
  // Every grain centre at one height in every snapshot (resealed: the check behind the checksum).
  const fs::path flat = resealed_copy("flat.run.h5", [](hid_t f) {
    std::vector<hsize_t> dims;
    auto r = h5_values<double>(f, "/particles/grains/position/value", &dims);
    for (std::size_t k = 2; k < r.size(); k += 3) r[k] = 0.25;
    h5_replace(f, "/particles/grains/position/value", r, dims);
  });
  expect_refused("measure-gr", "flat", (dir_ / "scene.json").string(), flat, "/particles/grains/position/value");
  fs::create_directories(dir_ / "a-folder.json");
  for (const std::string stage : {"measure-gr", "measure-order", "spectra"})
    expect_refused(stage, "folder-" + stage, (dir_ / "a-folder.json").string(), dir_ / "run.h5", "--config");
}

// hdf5-fuzzer case 1312 (seed 1): positions rewritten as int64 and resealed, with an r_star_max past
// half the periodic side. The note that it was capped once came ahead of the refusal, a second line.
TEST_F(AnalysisSettings, HdfFuzzerCase1312IntegerPositionsWithACappedRStarMax) {
  const fs::path ints = resealed_copy("int64.run.h5", [](hid_t f) {
    std::vector<hsize_t> dims;
    const auto r = h5_values<double>(f, "/particles/grains/position/value", &dims);
    h5_replace(f, "/particles/grains/position/value", std::vector<std::int64_t>(r.begin(), r.end()), dims);
  });
  const std::string config =
      write_scene(dir_, with(analysed_scene(), "/analysis/gr/r_star_max", 50), "capped.json").string();
  expect_refused("measure-gr", "int64-capped", config, ints, "/particles/grains/position/value");
}

// hdf5-fuzzer case 8123 (seed 2): a snapshot coordinate -1e300, resealed, made measure-order hang.
TEST_F(AnalysisSettings, HdfFuzzerCase8123ACentreFarOutsideTheCell) {
  const fs::path far = resealed_copy("far.run.h5", [](hid_t f) {
    std::vector<hsize_t> dims;
    auto r = h5_values<double>(f, "/particles/grains/position/value", &dims);
    r.back() = -1e300;  // the last snapshot, inside every window
    h5_replace(f, "/particles/grains/position/value", r, dims);
  });
  for (const std::string stage : {"measure-order", "measure-gr"})
    expect_refused(stage, "far-" + stage, (dir_ / "scene.json").string(), far, "/particles/grains/position/value");
}

// Last (one process runs them in order): the count, as a row of docs/STABILITY.md.
TEST_F(AnalysisSettings, Summary) {
  granular::extremes::Row row("hostile: analysis settings once exit 1 or NaN; flat snapshots; a folder as --config");
  EXPECT_EQ(refused_, tried_);
  row.set_outcome(std::to_string(tried_) + " tried, " + std::to_string(refused_) +
                  " refused, exit 2, one line naming the key; no internal error, no NaN result");
}
