#include "granular/apart.hpp"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

#include "granular/error.hpp"

namespace granular {
namespace {

constexpr int kRefused = 2, kFailed = 3;

// The whole message, then _exit: no destructor of the parent's objects runs
// in the child (they would remove the parent's lock and temporaries).
[[noreturn]] void leave(int pipe, int code, const char* message) {
  for (std::size_t done = 0, n = std::strlen(message); done < n;) {
    const ssize_t w = ::write(pipe, message + done, n - done);
    if (w <= 0) break;
    done += static_cast<std::size_t>(w);
  }
  ::_exit(code);
}

}  // namespace

void check_apart(const std::function<void()>& check, const std::string& crashed) {
  int fds[2];
  if (::pipe(fds) != 0) throw std::runtime_error(std::string("cannot make a pipe: ") + std::strerror(errno));
  const pid_t child = ::fork();
  if (child < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("cannot fork: ") + std::strerror(errno));
  }
  if (child == 0) {
    ::close(fds[0]);
    const rlimit no_core{0, 0};
    ::setrlimit(RLIMIT_CORE, &no_core);  // a crash leaves no core file beside the input
    try {
      check();
    } catch (const InputError& e) {
      leave(fds[1], kRefused, e.what());
    } catch (const std::exception& e) {
      leave(fds[1], kFailed, e.what());
    }
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string message;
  char buffer[4096];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) != 0;) {
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) break;
    message.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) throw InputError(crashed + " (signal " + std::to_string(WTERMSIG(status)) + ")");
  if (!WIFEXITED(status)) throw std::runtime_error("the check of an input ended oddly");
  switch (WEXITSTATUS(status)) {
    case 0: return;
    case kRefused: throw InputError(message);
    default: throw std::runtime_error(message);
  }
}

}  // namespace granular
