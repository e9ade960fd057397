#pragma once
// The stage contract shared by every program: flags, exit codes, atomic
// output, provenance, and refusing an input written by the wrong stage.
#include <functional>
#include <string>

#include "granular/h5.hpp"
#include "granular/scene.hpp"

namespace granular {

struct StageSpec {
  std::string name;  // "shear"
  std::string description;  // one paragraph for --help
  std::string input_stage;  // stage that must have written --in; empty: no --in
  bool resumable = false;  // offers --resume
  bool shares_packings = false;  // offers --packings DIR (packing_store.hpp)
};

struct StageArgs {
  std::string config, in, out;
  bool resume = false;
  std::string packings = {};  // empty: none shared
};

// Parses the flags, loads the scene, runs `body`, and maps what it throws to
// the exit codes: 0 done, 2 bad input (InputError, bad flags), 1 anything else.
int run_stage(int argc, char** argv, const StageSpec& spec,
              const std::function<int(const StageArgs&, const Scene&)>& body);

// Opens `path` for reading and checks that `stage` wrote it.
h5::File open_input(const std::string& path, const std::string& stage);

// One writer per output: an advisory lock on OUT.lock, held while the stage
// runs, so that two programs given the same --out cannot clobber each other
// (the second is refused at once). A record lock of this process (fcntl): a
// check it forks does not inherit it, so a stage killed during one frees its
// output at once; two locks of one process do not exclude each other.
// Creating the lock also shows early that the output folder is there and
// writable. The file goes when the lock does.
// With `wait`, the second waits for the first instead (a shared packing, packing_store.hpp).
class OutputLock {
 public:
  explicit OutputLock(const std::string& out, bool wait = false);
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  ~OutputLock();

 private:
  std::string path_;
  int fd_ = -1;
};

// Removes files beside `out` whose names start with `out` + `infix`, left by
// a killed process (temporaries carry the writer's pid), but `keep`. Call it
// holding the output's lock: then no live process owns them. run_stage does it
// for OUT.tmp- before the body of a stage that cannot resume; one that can
// (shear) keeps the temporary its checkpoint was taken of and does it itself.
void remove_leftovers(const std::string& out, const std::string& infix, const std::string& keep = {});

// Where the checkpoint of a resumable stage writing `out` lives.
inline std::string checkpoint_path(const std::string& out) { return out + ".checkpoint"; }

// An output written under a temporary name and renamed when complete, so a
// killed stage never leaves a file that looks finished.
class AtomicOutput {
 public:
  explicit AtomicOutput(std::string path);
  // Goes on writing a temporary an earlier process left (a resumed run's).
  AtomicOutput(std::string path, std::string temporary);
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput();  // removes the temporary file unless committed or kept
  const std::string& temporary() const { return temporary_; }
  // Whether a failure leaves the temporary (a checkpoint refers to it).
  void keep_on_failure(bool keep) { keep_ = keep; }
  void commit();

 private:
  std::string path_, temporary_;
  bool committed_ = false, keep_ = false;
};

// Writes --out atomically: a temporary file with the provenance, filled by
// `fill`, renamed only when complete.
void write_output(const StageArgs& args, const Scene& scene, const std::string& stage,
                  const std::function<void(const h5::File&)>& fill);

// /h5md (H5MD 1.1 header) and /parameters attributes: scene_json, stage,
// version, input_sha256 (empty without an input).
void write_provenance(const h5::File& f, const Scene& scene, const std::string& stage, const std::string& input_path);

}  // namespace granular
