// The `ocplab` program started in the background, for tests that signal it (SIGINT,
// SIGKILL) or its worker processes while it runs: its stdout and stderr go to /dev/null.
#pragma once

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <string>
#include <vector>

#include "tests/support/child_process.h"

namespace ocplab::test {

/// Starts the program with `arguments` (argv[1...]); returns its process id.
inline pid_t StartProgram(const std::vector<std::string>& arguments) {
  std::vector<std::string> words = {ProgramPath()};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  const pid_t child = fork();
  if (child == 0) {
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execv(argv[0], argv.data());
    _exit(127);
  }
  return child;
}

/// The child processes of `parent` (the workers of a command), from /proc.
inline std::vector<pid_t> ChildrenOf(pid_t parent) {
  std::ifstream in("/proc/" + std::to_string(parent) + "/task/" + std::to_string(parent) +
                   "/children");
  std::vector<pid_t> children;
  pid_t pid;
  while (in >> pid) children.push_back(pid);
  return children;
}

/// Waits for `pid`; its exit code, or minus the signal that ended it.
inline int WaitForExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status);
}

}  // namespace ocplab::test
