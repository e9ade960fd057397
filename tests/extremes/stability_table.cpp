// Assembles the stability table from the rows the extremes, faults and fuzz
// cases wrote (one file each in <build>/stability-rows) into OUT. Rows of
// cases that did not run this time are kept from BASE (default OUT), so
// running one case updates its row only. ctest writes <build>/STABILITY.md
// from docs/STABILITY.md (tests never write into the source tree); `make
// stability` runs the cases and writes docs/STABILITY.md. Exit 1 if a row
// says a case failed.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

// The last cell of a row is the test's id and the scene: the key.
std::string key_of(const std::string& row) {
  const auto end = row.find_last_of('|');
  const auto id = row.rfind("| `", end);
  const auto scene_end = row.find(" |", 2);
  return row.substr(id, end - id) + row.substr(0, scene_end);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4) {
    std::cerr << "usage: stability-table ROWS_DIR OUT [BASE]\n";
    return 2;
  }
  const fs::path rows = argv[1], doc = argv[2], base = argc == 4 ? argv[3] : argv[2];
  std::map<std::string, std::string> table;
  std::ifstream old(base);
  for (std::string line; std::getline(old, line);)
    if (line.rfind("| ", 0) == 0 && line.find("| `") != std::string::npos) table[key_of(line)] = line;
  int fresh = 0, failed = 0;
  if (fs::exists(rows)) {
    for (const auto& f : fs::directory_iterator(rows)) {
      std::ifstream in(f.path());
      std::string line;
      std::getline(in, line);
      if (line.empty()) continue;
      table[key_of(line)] = line;
      ++fresh;
      if (line.find("**FAILED**") != std::string::npos) ++failed;
    }
  }
  const std::string text = [&] {
    std::ostringstream out;
    out << "# Stability at the extremes\n\n"
           "Written by `make stability` (the `extremes`, `faults` and `fuzz` tests, then tests/extremes/\n"
           "stability_table.cpp; `ctest` alone writes build/STABILITY.md), one row per case: do not edit by\n"
           "hand. Rows `hostile:` are the hostile-use cases of issue 19. Every extremes case checks after each block "
           "of its run that no position,\n"
           "velocity or spin is NaN, that no pair (grain-grain, grain-hemisphere) and no grain-backstop contact\n"
           "overlaps by more than 1e-9 sigma, that every grain centre is inside the cell, and that the run ends;\n"
           "energy is checked where it must be conserved (elastic, with tangential restitution -1 or +1 in\n"
           "every collision, still walls) and where it must only fall (inelastic). Worst overlap is over\n"
           "sigma; energy drift is (E_end - E_0) / E_0 of the translational plus rotational kinetic energy\n"
           "(a sheared cell heats: not a drift). `(programs)`: run through `initialise` and `shear`.\n\n"
           "| scene | grains | collisions | worst overlap | energy drift | outcome | test |\n"
           "|---|---|---|---|---|---|---|\n";
    for (const auto& [key, line] : table) out << line << "\n";
    out << "\n## Bad input, faults, fuzzing\n\n"
           "- `ctest -L faults`: tests/faults/bad_input_test.cpp gives every stage bad scenes (malformed,\n"
           "  unknown keys, wrong types, out of range, contradictions), bad flags and bad HDF5 inputs\n"
           "  (missing, not HDF5, empty, a folder, truncated, written by the wrong stage or for another\n"
           "  scene, missing datasets and attributes, NaN in positions, velocities and time series); each\n"
           "  must print one line naming the file, the key or path and what was expected, exit 2, and\n"
           "  leave its folder as it was (its row above counts them). tests/faults/faults_test.cpp kills\n"
           "  `shear` with SIGKILL at random moments and resumes it to the uninterrupted result, fills the\n"
           "  disk (a file size limit) while a checkpoint is written, points --out into a missing folder,\n"
           "  and runs two programs into one folder and two onto one --out at once.\n"
           "- `ctest -L faults`, the hostile cases (tests/faults/{outputs,checkpoint,initial_geometry,\n"
           "  scene_refusals,analysis_settings,scene_mismatch}_test.cpp): --out a device, a FIFO, a folder\n"
           "  or an input; damaged checkpoints (flipped bytes, indices out of range, short series, NaN,\n"
           "  observer fields of the wrong size or range, another version's layout);\n"
           "  init.h5 geometry (overlaps, grains outside the cell or below a wall); scenes that never end;\n"
           "  analysis settings once exit 1 or NaN; a file used with another scene. Each must end in exit 2\n"
           "  with one line (or a correct result), the inputs byte-identical, nothing left behind.\n"
           "- `ctest -L fuzz`: the scene parser under libFuzzer (clang, ASan, UBSan), 80000 inputs with\n"
           "  seed 1 from tests/fuzz/corpus and the paper's scenes (the same inputs on any machine; a long\n"
           "  campaign: tests/fuzz/CMakeLists.txt); a crash lands in build/fuzz-artifacts/ and, once\n"
           "  fixed, goes to tests/fuzz/regressions/, which tests/faults/fuzz_regressions_test.cpp replays\n"
           "  in every build. And tests/fuzz/hdf5_fuzz.cpp (GCC, every build): 120 mutations with seed 1\n"
           "  of init.h5 (to shear), run.h5 (to the measure stages) and a checkpoint (to shear --resume):\n"
           "  bit flips, truncations, dataset edits (NaN, infinities, huge values, other shapes and types,\n"
           "  removal) with and without a fresh checksum, each under a 30 s timeout. Every outcome must be\n"
           "  exit 0 with the untouched input's result (any result for an edit behind a fresh checksum:\n"
           "  the checksum is what guards against silent change), or exit 2 with one line, the refusal, last\n"
           "  and with nothing before it but progress lines (`STAGE NAME: ...`; a warning ahead of a refusal\n"
           "  is a finding); never a signal, a hang or exit 1; the input byte-identical and nothing left\n"
           "  behind. A long campaign: `GRANULAR_FUZZ_CASES=20000 build/bin/hdf5-fuzzer [--seed S] [--keep]`;\n"
           "  a finding, once fixed, is kept as a test making the same edit (tests/fuzz/regressions/README.md).\n"
           "- Long campaigns of the HDF5 fuzzer. 3000 cases of seed 1 found case 1312 (positions rewritten\n"
           "  as int64, resealed): measure-gr printed its note that r_star_max exceeds half the periodic side\n"
           "  ahead of the refusal, two lines; the note now comes with the success line. 10000 cases of seed 2\n"
           "  found case 8123 (one snapshot coordinate -1e300, resealed): measure-order ran past the 30 s\n"
           "  timeout; a snapshot centre more than a cell length outside the cell is now refused. The other\n"
           "  9999 held (2235 exit 0 behind a fresh checksum, 1111 exit 0 with the same result, 6653 exit 2\n"
           "  with one line). Both findings are tests (AnalysisSettings.HdfFuzzerCase1312..., ...Case8123...).\n"
           "  After the fixes, 20000 cases of seed 1 and 20000 of seed 2 found nothing (their rows above):\n"
           "  16.6 minutes each, the two side by side on 2 cores (`hdf5-fuzzer --cases 20000 --seed S`).\n\n"
           "## Known limits\n\n"
           "- A cooling gas (no shear, e < 1) whose run.end is only a collision count: its collisions come\n"
           "  ever more slowly in simulated time (Haff's law), so a fine run.sample records many samples\n"
           "  before the count is reached; shear stops it (exit 2, /run/sample) at 1e7 samples, or past a\n"
           "  million at over 1000 samples per collision. Give such a run an end in time.\n"
           "- A checkpoint or input edited and then given a fresh checksum is trusted beyond its structure:\n"
           "  sizes, indices, finiteness and the cell are checked, but a changed velocity is another state,\n"
           "  not a damaged one.\n"
           "- HDF5 parses a file before any checksum of ours is read: a flipped byte in its metadata is\n"
           "  caught by the 1.8 format's own metadata checksums (the library refuses the file).\n"
           "- A run that ends only by collisions ends early, with a note, when no event is left (grains at\n"
           "  rest, a lone grain) or no collision came in max(1e7, 1000 N) events (a lone grain drifting\n"
           "  along a wall): it could never reach its count.\n"
           "- The full disk is simulated by a file size limit (EFBIG), the unwritable folder by a missing\n"
           "  one or a path through a regular file: the tests run as root, which no permission stops.\n"
           "- A stage killed by SIGKILL leaves OUT.lock and OUT.tmp-PID (shear: OUT.checkpoint.writing-PID)\n"
           "  behind; the next run of the same output removes them, but for the OUT.tmp-PID a checkpoint\n"
           "  counts, which `shear --resume` goes on writing.\n";
    return out.str();
  }();
  std::ofstream(doc) << text;
  std::cout << "stability-table: " << fresh << " rows from this run, " << table.size() << " in " << doc.string()
            << (failed ? ", " + std::to_string(failed) + " failed" : std::string()) << "\n";
  return failed ? 1 : 0;
}
