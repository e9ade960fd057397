// Faults around a run: shear killed by SIGKILL at random moments and resumed
// ends equal to an uninterrupted run; a disk that fills up (a file size limit)
// and an output folder that is not there stop with a clear error, exit 2,
// and the checkpoint intact; two runs writing into one folder at once do not
// clobber each other, and two given the same --out cannot both write it.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>

#include <fcntl.h>

#include <chrono>
#include <random>
#include <sstream>
#include <thread>

#include "extremes/extremes.hpp"
#include "programs.hpp"

extern char** environ;

using namespace granular::testing;
using nlohmann::json;

namespace {

// Several seconds of shear (long enough for eight kills 0.1 to 0.6 CPU s
// apart on a fast engine), with a checkpoint every 0.1 s.
json killable_scene(int seed = 5) {
  return {{"name", "faults"},
          {"seed", seed},
          {"geometry",
           {{"kind", "couette"}, {"box", {0.5, 0.5, 0.497}}, {"walls", {{"lattice", {10, 10}}, {"speed", 0.994}}}}},
          {"grains", {{"count", 800}, {"solid_fraction", 0.5}}},
          {"collision", {{"restitution", 0.93}}},
          {"run",
           {{"end", {{"t_star", 60}}},
            {"sample", {{"t_star", 0.01}}},
            {"snapshots", {{"t_star", {5, 15}}}},
            {"trajectory", {{"t_star", 0.1}}},
            {"checkpoint_seconds", 0.1}}}};
}

fs::path checkpoint_of(const fs::path& out) { return out.string() + ".checkpoint"; }

// Starts bin/shear with stderr to `err` (its last words if it stops on its own); returns its pid.
pid_t start_shear(const std::vector<std::string>& args, const fs::path& err) {
  std::vector<std::string> argv = {kBin + "/shear"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> c;
  for (auto& a : argv) c.push_back(a.data());
  c.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  EXPECT_EQ(posix_spawn(&pid, c[0], &actions, nullptr, c.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// CPU milliseconds a child has used (/proc/PID/stat: utime + stime); -1 once it has stopped.
long cpu_ms(pid_t pid) {
  std::ifstream f("/proc/" + std::to_string(pid) + "/stat");
  const std::string stat((std::istreambuf_iterator<char>(f)), {});
  const auto name_end = stat.rfind(')');  // the name in parentheses may hold spaces
  if (name_end == std::string::npos) return -1;
  std::istringstream fields(stat.substr(name_end + 1));
  std::string state;
  long skip = 0, utime = 0, stime = 0;
  fields >> state;
  for (int k = 0; k < 10; ++k) fields >> skip;  // ppid to cmajflt
  fields >> utime >> stime;
  if (!fields || state == "Z") return -1;
  return (utime + stime) * 1000 / ::sysconf(_SC_CLK_TCK);
}

// Waits until the child has run for `ms` of its own CPU time, or has stopped: a moment of
// its progress, the same on a loaded machine as on an idle one (wall time is not).
void wait_for_cpu(pid_t pid, int ms) {
  for (long used = cpu_ms(pid); used >= 0 && used < ms; used = cpu_ms(pid))
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

class Faults : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = scratch("faults");
    scene_ = write_scene(dir_, killable_scene()).string();
    init_ = (dir_ / "init.h5").string();
    reference_ = (dir_ / "reference.run.h5").string();
    ASSERT_EQ(program(dir_, "initialise", "--config " + scene_ + " --out " + init_).code, 0);
    const auto o = program(dir_, "shear", "--config " + scene_ + " --in " + init_ + " --out " + reference_);
    ASSERT_EQ(o.code, 0) << o.err;
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }
  static std::string shear_args(const fs::path& out) {
    return "--config " + scene_ + " --in " + init_ + " --out " + out.string() + " --resume";
  }
  static fs::path dir_;
  static std::string scene_, init_, reference_;
};
fs::path Faults::dir_;
std::string Faults::scene_, Faults::init_, Faults::reference_;

}  // namespace

TEST_F(Faults, KilledAtRandomMomentsAndResumedEqualsUninterrupted) {
  granular::extremes::Row row("faults: SIGKILL of shear at random moments, then --resume");
  const fs::path folder = dir_ / "killed";
  fs::create_directories(folder);
  const fs::path out = folder / "run.h5", err = dir_ / "killed.err";
  std::mt19937_64 rng(2026);  // the moments are random but the same every time
  std::uniform_int_distribution<int> ms(100, 600);
  int kills = 0, resumes_from_checkpoint = 0;
  for (int attempt = 0; attempt < 8; ++attempt) {
    if (fs::exists(checkpoint_of(out))) ++resumes_from_checkpoint;
    const pid_t pid = start_shear({"--config", scene_, "--in", init_, "--out", out.string(), "--resume"}, err);
    wait_for_cpu(pid, ms(rng));
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFSIGNALED(status)) {
      ++kills;
      EXPECT_FALSE(fs::exists(out)) << "a killed run left an output that looks finished";
    } else {
      EXPECT_EQ(WEXITSTATUS(status), 0) << "attempt " << attempt << ", stderr:\n" << slurp(err);
      break;  // it finished before the kill
    }
  }
  EXPECT_GE(kills, 4) << "the run should take longer than the kills";
  EXPECT_GE(resumes_from_checkpoint, 2) << "no kill came after a checkpoint";
  const auto o = program(folder, "shear", shear_args(out));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_TRUE(same_results(reference_, out)) << "resumed after " << kills << " kills";
  // Nothing of the killed runs is left: no checkpoint, temporaries or lock.
  EXPECT_EQ(listing(folder), std::vector<std::string>{"run.h5"});
  row.set_outcome(
      std::to_string(kills) + " kills (" + std::to_string(resumes_from_checkpoint) +
      " resumed from a checkpoint), final run.h5 equal to the uninterrupted one (h5diff), nothing left behind");
}

// A file size limit (ulimit -f, SIGXFSZ ignored) makes every write past it
// fail as on a full disk, for checkpoints and outputs alike.
TEST_F(Faults, FullDiskStopsWithAClearErrorAndKeepsTheCheckpoint) {
  granular::extremes::Row row("faults: disk full (file size limit) while checkpointing, then room again");
  const fs::path folder = dir_ / "full";
  fs::create_directories(folder);
  const fs::path out = folder / "run.h5";
  // A checkpoint to keep: stop a run by SIGINT.
  EXPECT_EQ(shell("timeout --preserve-status -s INT 0.8 " + kBin + "/shear " + shear_args(out) + " 2>/dev/null"), 130);
  const fs::path checkpoint = checkpoint_of(out);
  ASSERT_TRUE(fs::exists(checkpoint));
  const std::string before = slurp(checkpoint);
  // The next checkpoint does not fit: 16 KiB at most per file.
  const fs::path err = folder / "stderr";
  const int code = shell("sh -c 'trap \"\" XFSZ; ulimit -f 16; exec " + kBin + "/shear " + shear_args(out) + "' 2> " +
                         err.string());
  const std::string printed = slurp(err);
  fs::remove(err);
  EXPECT_EQ(code, 2) << printed;
  // After the progress lines ("resuming at ..."), the error: one line.
  const auto at = printed.find("\nshear: ");
  ASSERT_NE(at, std::string::npos) << printed;
  const std::string message = printed.substr(at + 1);
  EXPECT_EQ(std::count(message.begin(), message.end(), '\n'), 1) << message;
  EXPECT_NE(message.find("run.h5.checkpoint"), std::string::npos) << message;
  EXPECT_NE(message.find("File too large"), std::string::npos) << message;
  EXPECT_NE(message.find("expected"), std::string::npos) << message;
  EXPECT_NE(message.find("intact"), std::string::npos) << message;
  EXPECT_EQ(slurp(checkpoint), before) << "the checkpoint changed";
  // Beside it, the output it counts, still under its temporary name.
  const auto left = listing(folder);
  ASSERT_EQ(left.size(), 2u) << ::testing::PrintToString(left);
  EXPECT_EQ(left[0], "run.h5.checkpoint");
  EXPECT_EQ(left[1].rfind("run.h5.tmp-", 0), 0u) << left[1];
  // Room again: the run goes on from the kept checkpoint to the same end.
  const auto o = program(folder, "shear", shear_args(out));
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.err.find("resuming"), std::string::npos) << o.err;
  EXPECT_TRUE(same_results(reference_, out));
  // The final output not fitting: refused, nothing half-written left.
  fs::remove(out);
  const int final_code = shell("sh -c 'trap \"\" XFSZ; ulimit -f 4; exec " + kBin + "/measure-gr --config " + scene_ +
                               " --in " + reference_ + " --out " + (folder / "gr.h5").string() + "' 2> " + err.string());
  const std::string final_message = slurp(err);
  fs::remove(err);
  EXPECT_EQ(final_code, 2) << final_message;
  EXPECT_NE(final_message.find("gr.h5"), std::string::npos) << final_message;
  EXPECT_TRUE(listing(folder).empty()) << final_message;
  row.set_outcome("exit 2: \"" + message.substr(message.find("cannot write"), 60) +
                  "...\"; checkpoint byte-identical; resumed to the uninterrupted result");
}

TEST_F(Faults, OutputFolderMissingOrNotAFolder) {
  granular::extremes::Row row("faults: --out in a missing folder / under a regular file");
  std::ofstream(dir_ / "plain-file") << "x";
  int refused = 0;
  for (const fs::path& out : {dir_ / "absent-folder" / "run.h5", dir_ / "plain-file" / "run.h5"}) {
    const auto o = program(dir_, "shear", shear_args(out));
    EXPECT_EQ(o.code, 2) << o.err;
    EXPECT_EQ(std::count(o.err.begin(), o.err.end(), '\n'), 1) << o.err;
    EXPECT_NE(o.err.find(out.string() + ": --out"), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("expected an existing, writable folder"), std::string::npos) << o.err;
    refused += o.code == 2;
  }
  fs::remove(dir_ / "plain-file");
  // Root ignores permissions; anyone else also gets a read-only folder.
  if (::geteuid() != 0) {
    const fs::path ro = dir_ / "read-only";
    fs::create_directories(ro);
    fs::permissions(ro, fs::perms::owner_read | fs::perms::owner_exec);
    const auto o = program(dir_, "shear", shear_args(ro / "run.h5"));
    EXPECT_EQ(o.code, 2) << o.err;
    refused += o.code == 2;
    fs::permissions(ro, fs::perms::owner_all);
  }
  row.set_outcome(std::to_string(refused) + " refused at once, exit 2, naming --out");
}

TEST_F(Faults, TwoRunsInOneFolderDoNotClobberEachOther) {
  granular::extremes::Row row("faults: two runs in one folder at once; two writers of one --out");
  const fs::path folder = dir_ / "shared";
  fs::create_directories(folder);
  // Another scene beside the first, both run at once into the same folder.
  const std::string other = write_scene(folder, killable_scene(6), "other.json").string();
  const std::string f = folder.string();
  ASSERT_EQ(shell(kBin + "/initialise --config " + other + " --out " + f + "/other.init.h5 2>/dev/null"), 0);
  const std::string a = kBin + "/shear " + shear_args(folder / "a.run.h5");
  const std::string b = kBin + "/shear --config " + other + " --in " + f + "/other.init.h5 --out " + f + "/b.run.h5";
  EXPECT_EQ(shell("(" + a + " 2>/dev/null & " + b + " 2>/dev/null & wait %1 && wait %2)"), 0);
  EXPECT_TRUE(same_results(reference_, folder / "a.run.h5"));
  const fs::path alone = dir_ / "b-alone.run.h5";
  ASSERT_EQ(
      shell(kBin + "/shear --config " + other + " --in " + f + "/other.init.h5 --out " + alone.string() + " 2>/dev/null"),
      0);
  EXPECT_TRUE(same_results(alone, folder / "b.run.h5"));
  // The same --out twice at once: one writes, the other is refused at once.
  const fs::path same = folder / "same.run.h5";
  const std::string cmd = kBin + "/shear " + shear_args(same);
  EXPECT_EQ(shell("(" + cmd + " 2>" + f + "/first.err & sleep 0.3; " + cmd + " 2>" + f + "/second.err; echo $? > " + f +
                  "/second.code; wait)"),
            0);
  const std::string second = slurp(folder / "second.err");
  EXPECT_EQ(slurp(folder / "second.code"), "2\n") << second;
  EXPECT_NE(second.find("same.run.h5: --out: another process"), std::string::npos) << second;
  EXPECT_TRUE(same_results(reference_, same)) << slurp(folder / "first.err");
  for (const char* name : {"first.err", "second.err", "second.code", "other.json", "other.init.h5"})
    fs::remove(folder / name);
  EXPECT_EQ(listing(folder), (std::vector<std::string>{"a.run.h5", "b.run.h5", "same.run.h5"}));
  row.set_outcome("both runs equal to their runs alone; the second writer of one --out refused, exit 2");
}
