// shear's peak memory does not grow with the run: a run 16 times longer, with
// a trajectory frame every 0.0005 t* and a checkpoint every 0.2 s, peaks
// within 1.1 times the short one, and both under 30 MB plus 2 kB a grain.
// The long variant of docs/PERFORMANCE.md (1000 grains, 8 and 128 t*) is the
// same measurement at the size.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "programs.hpp"

using namespace granular::testing;

namespace {

struct Peak {
  int code = -1;
  long kilobytes = 0;  // the largest resident set the program had
};

// bin/<program> with `args`, stderr to `err`; fork and exec, so that wait4 gives the program's own peak.
Peak run_measured(const std::string& program, const std::vector<std::string>& args, const fs::path& err) {
  const std::string path = kBin + "/" + program;
  std::vector<std::string> words{path};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) ::dup2(fd, 2);
    ::execv(path.c_str(), argv.data());
    ::_exit(127);
  }
  Peak peak;
  int status = 0;
  rusage usage{};
  if (pid < 0 || ::wait4(pid, &status, 0, &usage) != pid) return peak;
  peak.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  peak.kilobytes = usage.ru_maxrss;  // kB on Linux
  return peak;
}

}  // namespace

TEST(Memory, PeakDoesNotGrowWithTheRunOrItsTrajectory) {
  const int grains = 500;
  const fs::path dir = scratch("memory");
  auto scene = [&](double t_star) {
    nlohmann::json j = small_couette("memory", 3, grains, 0.5, t_star);
    j["run"]["trajectory"] = {{"t_star", 0.0005}};
    j["run"]["checkpoint_seconds"] = 0.2;
    return write_scene(dir, j, "scene-" + std::to_string(t_star) + ".json").string();
  };
  const std::string short_run = scene(0.25), long_run = scene(4.0), init = (dir / "init.h5").string();
  ASSERT_EQ(program(dir, "initialise", "--config " + short_run + " --out " + init).code, 0);
  auto shear = [&](const std::string& config, const std::string& out) {
    const Peak p = run_measured("shear", {"--config", config, "--in", init, "--out", (dir / out).string()},
                                dir / (out + ".stderr"));
    EXPECT_EQ(p.code, 0) << slurp(dir / (out + ".stderr"));
    return p.kilobytes;
  };
  const long short_peak = shear(short_run, "short.h5");  // 500 frames
  const long long_peak = shear(long_run, "long.h5");  // 8000 frames, 48 MB of trajectory
  const long bound = (30'000'000 + 2'000 * grains) / 1024;  // ru_maxrss counts kiB
  EXPECT_LE(long_peak, 1.1 * short_peak) << "peak RSS " << short_peak << " kB at 0.25 t*, " << long_peak
                                         << " kB at 4 t*: the memory grows with the run";
  EXPECT_LE(short_peak, bound) << "peak RSS " << short_peak << " kB, over 30 MB + 2 kB a grain";
  EXPECT_LE(long_peak, bound) << "peak RSS " << long_peak << " kB, over 30 MB + 2 kB a grain";
  fs::remove_all(dir);
}
