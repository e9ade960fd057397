// The HDF5 inputs under a deterministic mutator (fixed seed): init.h5 given to
// shear, run.h5 to the three measure stages, a checkpoint to shear --resume,
// each spoilt by byte flips, truncations, or dataset edits through the HDF5
// API (other shapes, types, NaN, infinities, huge values, removal), with or
// without a fresh checksum. Every outcome must be exit 0 with the result of
// the untouched input (for an edit hidden by a fresh checksum: any result),
// or exit 2 with one line, the refusal, last (one_refusal); never a signal,
// a timeout, exit 1; the input byte-identical afterwards and nothing left
// beside the output.
//
//   hdf5-fuzzer [--cases N] [--seed S] [--keep]     (GRANULAR_FUZZ_CASES=N also sets N)
//
// ctest -L fuzz runs 120 cases (about 10 s); a long campaign:
// GRANULAR_FUZZ_CASES=20000 build/bin/hdf5-fuzzer. Exit 1 lists what failed.
#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <random>

#include "h5_edits.hpp"
#include "programs.hpp"

using namespace granular::testing;
using nlohmann::json;

namespace {

const std::string kScene = "fuzz";  // the scene's name, which progress lines carry

json scene() {
  json j = small_couette_measured(kScene, 12, 120, 0.1);
  j["run"]["end"] = {{"t_star", 6}};
  j["run"]["checkpoint_seconds"] = 0.02;
  return j;
}

std::vector<std::string> datasets(const fs::path& file) {
  std::vector<std::string> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  H5Ovisit(
      f, H5_INDEX_NAME, H5_ITER_INC,
      [](hid_t, const char* name, const H5O_info_t* info, void* data) -> herr_t {
        if (info->type == H5O_TYPE_DATASET)
          static_cast<std::vector<std::string>*>(data)->push_back("/" + std::string(name));
        return 0;
      },
      &out);
  H5Fclose(f);
  return out;
}

// Exit 2's contract: the refusal, "STAGE: ...", is the last line and the only one of its kind. Lines
// before it may only be the progress lines of a stage already at work ("STAGE fuzz: ..."): a warning
// ahead of a refusal reads as a second refusal.
bool one_refusal(const std::string& printed, const std::string& stage) {
  std::vector<std::string> lines;
  for (std::size_t at = 0, end; at < printed.size(); at = end + 1) {
    end = printed.find('\n', at);
    if (end == std::string::npos) return false;  // a line cut short
    lines.push_back(printed.substr(at, end - at));
  }
  if (lines.empty() || lines.back().rfind(stage + ": ", 0) != 0) return false;
  lines.pop_back();
  return std::all_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return l.rfind(stage + " " + kScene + ": ", 0) == 0; });
}

struct Target {
  std::string name, stage, input, seal;  // input: the file the stage reads; seal: its checksum's object
  fs::path baseline;  // the untouched input's result
};

class Campaign {
 public:
  Campaign(std::uint64_t seed, bool keep) : rng_(seed), keep_(keep) {}

  bool prepare() {
    dir_ = scratch("hdf5-fuzz");
    scene_ = write_scene(dir_, scene()).string();
    const std::string d = dir_.string();
    auto ok = [&](const std::string& stage, const std::string& args) {
      const auto o = program(dir_, stage, "--config " + scene_ + " " + args);
      if (o.code != 0) std::cerr << "hdf5-fuzzer: " << stage << " failed on the untouched files:\n" << o.err;
      return o.code == 0;
    };
    if (!ok("initialise", "--out " + d + "/init.h5") || !ok("shear", "--in " + d + "/init.h5 --out " + d + "/run.h5"))
      return false;
    for (const std::string s : {"measure-gr", "measure-order", "spectra"})
      if (!ok(s, "--in " + d + "/run.h5 --out " + d + "/" + s + ".h5")) return false;
    // A checkpoint: shear killed once its first checkpoint is there (every 0.02 s).
    const std::string part = d + "/part.h5";
    shell("(" + kBin + "/shear --config " + scene_ + " --in " + d + "/init.h5 --out " + part +
          " 2>/dev/null & pid=$!; while [ ! -e " + part +
          ".checkpoint ] && kill -0 $pid 2>/dev/null; do sleep 0.01; done;"
          " kill -9 $pid 2>/dev/null; wait $pid) 2>/dev/null");
    fs::remove(part + ".lock");
    if (!fs::exists(part + ".checkpoint")) {
      std::cerr << "hdf5-fuzzer: the run ended before a checkpoint; checkpoints not fuzzed\n";
    } else {
      fs::rename(part + ".checkpoint", dir_ / "checkpoint");
      targets_.push_back({"checkpoint", "shear", "checkpoint", "/checkpoint", dir_ / "run.h5"});
    }
    targets_.push_back({"init", "shear", "init.h5", "/parameters", dir_ / "run.h5"});
    for (const std::string s : {"measure-gr", "measure-order", "spectra"})
      targets_.push_back({"run-" + s, s, "run.h5", "/parameters", dir_ / (s + ".h5")});
    for (const Target& t : targets_) sets_[t.input] = datasets(dir_ / t.input);
    return true;
  }

  // One mutated input, run and judged; false on a finding.
  bool one(int k) {
    const Target& t = targets_[k % targets_.size()];
    const fs::path folder = dir_ / ("case-" + std::to_string(k));
    fs::create_directories(folder);
    const bool checkpoint = t.name == "checkpoint";
    const fs::path input = checkpoint ? folder / "run.h5.checkpoint" : folder / t.input;
    fs::copy_file(dir_ / t.input, input);
    bool hidden = false;  // an edit behind a fresh checksum: any result may come
    const std::string what = mutate(input, t, hidden);
    const std::string before = slurp(input);
    const fs::path out = folder / "run.h5";
    const fs::path result = checkpoint ? out : folder / "out.h5";
    std::string args = "--config " + scene_ + " --out " + result.string();
    args += checkpoint ? " --in " + (dir_ / "init.h5").string() + " --resume" : " --in " + input.string();
    const fs::path err = folder / "stderr";
    const int code = shell("timeout -s KILL 30 " + kBin + "/" + t.stage + " " + args + " 2> " + err.string());
    const std::string printed = slurp(err);
    fs::remove(err);
    std::string finding;
    if (code == 2) {
      if (!one_refusal(printed, t.stage)) finding = "exit 2 without exactly one line";
    } else if (code == 0) {
      if (!hidden && !same_results(t.baseline, result))
        finding = "exit 0 with a result other than the untouched input's";
    } else {
      finding = code == 137 ? "killed after 30 s (a hang)" : "exit " + std::to_string(code);
    }
    // A run resumed to its end removes its checkpoint, as it should; any other input stays as it was.
    const bool consumed = checkpoint && code == 0;
    if (finding.empty() && !consumed && slurp(input) != before) finding = "the input changed";
    std::vector<std::string> expected;
    if (!consumed) expected.push_back(input.filename().string());
    if (code == 0) expected.push_back(result.filename().string());
    std::sort(expected.begin(), expected.end());
    if (finding.empty() && listing(folder) != expected) finding = "left files behind";
    ++outcomes_[code == 0   ? (hidden ? "exit 0 (edit behind a fresh checksum)" : "exit 0, same result")
                : code == 2 ? "exit 2, one line"
                            : "other"];
    if (!finding.empty()) {
      std::cout << "FINDING case " << k << " " << t.name << " (" << what << "): " << finding << "\n" << printed;
      if (keep_) return false;
    }
    fs::remove_all(folder);
    return finding.empty();
  }

  // Prints the outcomes and leaves them as a row of the stability table (<build>/stability-rows).
  void finish(int cases, std::uint64_t seed, int findings) {
    std::string summary;
    for (const auto& [kind, n] : outcomes_) {
      std::cout << "  " << kind << ": " << n << "\n";
      summary += (summary.empty() ? "" : ", ") + std::to_string(n) + " " + kind;
    }
    const fs::path rows = fs::path(GRANULAR_BIN_DIR) / ".." / "stability-rows";
    fs::create_directories(rows);
    // A file a campaign (cases, seed), so that campaigns run side by side each leave their row.
    std::ofstream(rows / ("hdf5-fuzzer-" + std::to_string(cases) + "-seed" + std::to_string(seed) + ".md"))
        << "| hostile: HDF5 inputs fuzzed (init.h5, run.h5, checkpoint; " << cases << " cases, seed " << seed
        << ") | - | - | - | - | " << (findings ? "**FAILED**: " + std::to_string(findings) + " findings; " : "")
        << summary << "; inputs byte-identical, nothing left behind | `hdf5-fuzzer` |\n";
    if (!keep_) fs::remove_all(dir_);
  }

 private:
  std::string mutate(const fs::path& input, const Target& t, bool& hidden) {
    std::uniform_int_distribution<int> pick(0, 9);
    const int how = pick(rng_);
    const auto size = fs::file_size(input);
    if (how <= 2) {  // one to three flipped bits anywhere
      std::string at;
      for (int n = 0; n <= how; ++n) {
        const auto offset = std::uniform_int_distribution<std::uint64_t>(0, size - 1)(rng_);
        flip_bit(input, offset, static_cast<int>(rng_() % 8));
        at += " " + std::to_string(offset);
      }
      return "bits flipped at" + at;
    }
    if (how == 3) {
      const auto keep = std::uniform_int_distribution<std::uint64_t>(0, size - 1)(rng_);
      fs::resize_file(input, keep);
      return "truncated to " + std::to_string(keep) + " of " + std::to_string(size) + " bytes";
    }
    const auto& sets = sets_.at(t.input);
    const std::string set = sets[rng_() % sets.size()];
    const std::string edit = edit_dataset(input, set);
    hidden = how >= 7;  // behind a fresh checksum
    if (hidden) reseal(input, t.seal);
    return set + ": " + edit + (hidden ? ", resealed" : "");
  }

  std::string edit_dataset(const fs::path& input, const std::string& set) {
    std::string done;
    const int kind = static_cast<int>(rng_() % 9);
    h5_edit(input, [&](hid_t f) {
      std::vector<hsize_t> dims;
      std::vector<double> v = h5_values<double>(f, set, &dims);
      const std::size_t at = v.empty() ? 0 : rng_() % v.size();
      const double values[] = {NAN, INFINITY, -INFINITY, 1e300, -1e300, -1, 4294967296.0, 0};
      switch (kind) {
        case 0:
        case 1:
        case 2: {
          if (v.empty()) break;
          const double x = values[rng_() % 8];
          v[at] = x;
          h5_replace(f, set, v, dims);
          done = "value " + std::to_string(at) + " = " + std::to_string(x);
          break;
        }
        case 3:
          if (!v.empty()) v.pop_back();
          h5_replace(f, set, v);
          done = "one value fewer, flat";
          break;
        case 4:
          v.push_back(v.empty() ? 1.0 : v.back());
          h5_replace(f, set, v);
          done = "one value more, flat";
          break;
        case 5: {
          std::vector<float> w(v.begin(), v.end());
          h5_replace(f, set, w, dims);
          done = "as float32";
          break;
        }
        case 6: {
          std::vector<std::int64_t> w;
          for (double x : v) w.push_back(std::isfinite(x) && std::abs(x) < 9e18 ? static_cast<std::int64_t>(x) : 0);
          h5_replace(f, set, w, dims);
          done = "as int64";
          break;
        }
        case 7:
          H5Ldelete(f, set.c_str(), H5P_DEFAULT);
          done = "removed";
          break;
        default: {
          std::vector<double> w(v.size() * 2);
          std::copy(v.begin(), v.end(), w.begin());
          if (!dims.empty()) dims[0] *= 2;
          h5_replace(f, set, w, dims);
          done = "first dimension doubled";
        }
      }
    });
    return done.empty() ? "left as it was" : done;
  }

  std::mt19937_64 rng_;
  bool keep_;
  fs::path dir_;
  std::string scene_;
  std::vector<Target> targets_;
  std::map<std::string, std::vector<std::string>> sets_;
  std::map<std::string, int> outcomes_;
};

}  // namespace

int main(int argc, char** argv) {
  int cases = std::getenv("GRANULAR_FUZZ_CASES") ? std::atoi(std::getenv("GRANULAR_FUZZ_CASES")) : 120;
  std::uint64_t seed = 1;
  bool keep = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--cases" && i + 1 < argc) cases = std::atoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--keep") keep = true;
    else {
      std::cout << "usage: hdf5-fuzzer [--cases N] [--seed S] [--keep]\n"
                   "Mutates init.h5, run.h5 and a checkpoint (byte flips, truncations, dataset edits with and\n"
                   "without a fresh checksum) and runs the stage that reads each; exit 1 on any outcome but exit 0\n"
                   "with the untouched input's result or exit 2 with one line. GRANULAR_FUZZ_CASES=N sets N\n"
                   "(default 120, about 10 s). --keep stops at the first finding and keeps its folder.\n";
      return a == "--help" || a == "-h" ? 0 : 2;
    }
  }
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  Campaign campaign(seed, keep);
  if (!campaign.prepare()) return 1;
  int findings = 0;
  for (int k = 0; k < cases; ++k) {
    if (!campaign.one(k)) {
      ++findings;
      if (keep) break;
    }
  }
  std::cout << "hdf5-fuzzer: " << cases << " cases, seed " << seed << ", " << findings << " findings\n";
  campaign.finish(cases, seed, findings);
  return findings ? 1 : 0;
}
