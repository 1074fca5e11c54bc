// The `ocplab` program run as a child process, as a user runs it: an argument vector (no
// shell), a working directory, limits on wall time and address space, stdout and stderr
// captured (or stdout sent to a file such as /dev/full, or closed).
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "ocplab/core/seconds_since.h"

namespace ocplab::test {

/// The program built beside the tests (CMake passes its path).
inline std::string ProgramPath() { return OCPLAB_PROGRAM_PATH; }

/// The children's address-space limit: none under AddressSanitizer, whose shadow memory
/// reserves terabytes of address space.
/// The factor on the children's wall-time limits: an instrumented program starts and runs
/// several times slower (a refusal of leo-altitude took 5.2 s under load).
#if defined(__SANITIZE_ADDRESS__)
inline constexpr double kChildMemoryLimit = 0.0;
inline constexpr double kChildTimeScale = 4.0;
#else
inline constexpr double kChildMemoryLimit = 3e9;
inline constexpr double kChildTimeScale = 1.0;
#endif

struct ChildLimits {
  double seconds = 60.0;                    ///< Wall time, then SIGKILL.
  double memory_bytes = kChildMemoryLimit;  ///< RLIMIT_AS of the child; 0: none.
  std::string directory = ".";              ///< Working directory of the child.
  std::optional<std::string> stdout_path;   ///< Set: stdout goes to this file instead.
  bool close_stdout = false;                ///< True: the child starts with stdout closed.
};

struct ChildResult {
  int exit_code = -1;  ///< -1 when ended by a signal.
  int signal = 0;      ///< The signal that ended it, or 0.
  bool timed_out = false;
  double seconds = 0.0;
  std::string out, err;
};

/// Runs `program` with `arguments` (argv[1...]) under `limits`.
inline ChildResult RunChild(const std::string& program, const std::vector<std::string>& arguments,
                            const ChildLimits& limits = {}) {
  int out_pipe[2], err_pipe[2];
  if (pipe(out_pipe) != 0 || pipe(err_pipe) != 0) return {};
  std::vector<std::string> words = {program};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t child = fork();
  if (child == 0) {
    if (chdir(limits.directory.c_str()) != 0) _exit(125);
    if (limits.memory_bytes > 0.0) {
      const rlimit memory{static_cast<rlim_t>(limits.memory_bytes),
                          static_cast<rlim_t>(limits.memory_bytes)};
      setrlimit(RLIMIT_AS, &memory);
    }
    if (limits.close_stdout) {
      close(1);
    } else if (limits.stdout_path) {
      const int fd = open(limits.stdout_path->c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (fd < 0) _exit(126);
      dup2(fd, 1);
      close(fd);
    } else {
      dup2(out_pipe[1], 1);
    }
    dup2(err_pipe[1], 2);
    close(out_pipe[0]);
    close(out_pipe[1]);
    close(err_pipe[0]);
    close(err_pipe[1]);
    execv(program.c_str(), argv.data());
    _exit(127);
  }
  close(out_pipe[1]);
  close(err_pipe[1]);
  ChildResult result;
  pollfd fds[2] = {{out_pipe[0], POLLIN, 0}, {err_pipe[0], POLLIN, 0}};
  std::string* sinks[2] = {&result.out, &result.err};
  int open_pipes = 2;
  while (open_pipes > 0) {
    const double elapsed = SecondsSince(start);
    if (elapsed > limits.seconds) {
      kill(child, SIGKILL);
      result.timed_out = true;
      break;
    }
    const int ready = poll(fds, 2, 50);
    if (ready < 0 && errno != EINTR) break;
    for (int i = 0; i < 2; ++i) {
      if (fds[i].fd < 0 || !(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char buffer[65536];
      const ssize_t n = read(fds[i].fd, buffer, sizeof buffer);
      if (n > 0) {
        sinks[i]->append(buffer, static_cast<size_t>(n));
      } else {
        close(fds[i].fd);
        fds[i].fd = -1;
        --open_pipes;
      }
    }
  }
  for (pollfd& fd : fds) {
    if (fd.fd >= 0) close(fd.fd);
  }
  int status = 0;
  while (waitpid(child, &status, 0) < 0 && errno == EINTR) {
  }
  result.seconds = SecondsSince(start);
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

}  // namespace ocplab::test
