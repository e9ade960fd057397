// OutputLock: one writer per output, and a writer that dies frees its output
// at once, even while a check it forked (check_apart) is still running: a
// stage killed during its input check must not leave a rerun refused.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "granular/apart.hpp"
#include "granular/error.hpp"
#include "granular/stage.hpp"
#include "programs.hpp"

using granular::check_apart;
using granular::OutputError;
using granular::OutputLock;

// A second process, as two stages given the same --out (the lock is a process's: one process's
// two locks would not exclude each other).
TEST(OutputLock, ASecondWriterIsRefused) {
  const auto dir = granular::testing::scratch("lock-second");
  const auto out = (dir / "run.h5").string();
  const OutputLock first(out);
  const pid_t second = ::fork();
  ASSERT_GE(second, 0);
  if (second == 0) {
    try {
      const OutputLock lock(out);
    } catch (const OutputError& e) {
      ::_exit(std::string(e.what()).find("another process (pid " + std::to_string(::getppid()) + ")") != std::string::npos
                  ? 0
                  : 1);
    }
    ::_exit(2);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(second, &status, 0), second);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "1: refused without the holder's pid; 2: not refused";
  std::filesystem::remove_all(dir);
}

TEST(OutputLock, AWriterKilledDuringItsCheckLeavesNoLock) {
  const auto dir = granular::testing::scratch("lock-killed");
  const auto out = (dir / "run.h5").string();
  const pid_t writer = ::fork();
  ASSERT_GE(writer, 0);
  if (writer == 0) {
    const OutputLock lock(out);
    // The check kills the writer, its parent, and lives on a while: as when a stage is killed
    // (SIGKILL, the out-of-memory killer, a scheduler) while it checks an input.
    check_apart(
        [] {
          ::kill(::getppid(), SIGKILL);
          // Off the test's output, which ctest reads to its end: it would wait for this orphan too.
          const int null = ::open("/dev/null", O_WRONLY);
          ::dup2(null, STDOUT_FILENO);
          ::dup2(null, STDERR_FILENO);
          ::sleep(2);
        },
        "crashed");
    ::_exit(3);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(writer, &status, 0), writer);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the writer should have been killed";
  try {
    const OutputLock again(out);
  } catch (const OutputError& e) {
    ADD_FAILURE() << "the killed writer's check still holds the output: " << e.what();
  }
  std::filesystem::remove_all(dir);
}
