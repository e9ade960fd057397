#pragma once
// Peak memory of shear over a short and a long run of one init.h5, for
// memory_test.cpp (make test) and memory_long_test.cpp (make test-long): the
// long run within 1.1 times the short one, both under 30 MB plus 2 kB a grain.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <vector>

#include "programs.hpp"

namespace granular::testing::memory {

struct Peak {
  int code = -1;
  long kilobytes = 0;  // the largest resident set the program had (kiB)
};

// bin/<program> with `args`, stderr to `err`; fork and exec, so that wait4 gives the program's own peak.
inline Peak run_measured(const std::string& program, const std::vector<std::string>& args, const fs::path& err) {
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
  peak.kilobytes = usage.ru_maxrss;
  return peak;
}

struct Case {
  int grains;
  double phi, trajectory, short_t_star, long_t_star;
};

// One init.h5, sheared for the short and the long time; prints both peaks and holds them to the bounds.
inline void expect_flat(const std::string& name, const Case& c) {
  const fs::path dir = scratch("memory-" + name);
  auto scene = [&](double t_star) {
    nlohmann::json j = small_couette(name, 3, c.grains, c.phi, t_star);
    if (c.grains > 1000) {  // four times the cell's floor, grains of the same size
      j["geometry"]["box"] = {1.0, 1.0, 0.497};
      j["geometry"]["walls"]["lattice"] = {20, 20};
    }
    j["run"]["trajectory"] = {{"t_star", c.trajectory}};
    j["run"]["checkpoint_seconds"] = 0.2;
    return write_scene(dir, j, "scene-" + std::to_string(t_star) + ".json").string();
  };
  const std::string short_run = scene(c.short_t_star), long_run = scene(c.long_t_star);
  const std::string init = (dir / "init.h5").string();
  ASSERT_EQ(program(dir, "initialise", "--config " + short_run + " --out " + init).code, 0);
  auto shear = [&](const std::string& config) {
    const fs::path out = dir / "run.h5", err = dir / "shear.stderr";
    const Peak p = run_measured("shear", {"--config", config, "--in", init, "--out", out.string()}, err);
    EXPECT_EQ(p.code, 0) << slurp(err);
    fs::remove(out);
    return p.kilobytes;
  };
  const long short_peak = shear(short_run), long_peak = shear(long_run);
  std::printf("memory %s: %d grains at phi %g, a frame every %g t*: peak RSS %ld kB at %g t*, %ld kB at %g t*\n",
              name.c_str(), c.grains, c.phi, c.trajectory, short_peak, c.short_t_star, long_peak, c.long_t_star);
  const long bound = (30'000'000 + 2'000L * c.grains) / 1024;
  EXPECT_LE(long_peak, 1.1 * short_peak) << "the memory grows with the run";
  EXPECT_LE(short_peak, bound) << "over 30 MB + 2 kB a grain";
  EXPECT_LE(long_peak, bound) << "over 30 MB + 2 kB a grain";
  fs::remove_all(dir);
}

}  // namespace granular::testing::memory
