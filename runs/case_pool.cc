#include "ocplab/runs/case_pool.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <filesystem>
#include <map>

#include "ocplab/core/error.h"

namespace ocplab::runs {
namespace {

struct Worker {
  pid_t pid = -1;
  int to = -1;    ///< The parent's end of the worker's descriptor 3.
  int from = -1;  ///< The parent's end of the worker's descriptor 4.
  int index = -1; ///< The case it holds, or -1.
  std::string buffer;
};

/// A descriptor at 10 or above, close-on-exec (so that dup2 onto 3 and 4 never meets it).
int HighDescriptor(int fd) {
  const int high = fcntl(fd, F_DUPFD_CLOEXEC, 10);
  close(fd);
  if (high < 0) throw OutputError(std::string("cannot create a pipe: ") + std::strerror(errno));
  return high;
}

Worker Spawn(const CasePoolOptions& options, int id) {
  int to_pipe[2], from_pipe[2];
  if (pipe2(to_pipe, O_CLOEXEC) != 0 || pipe2(from_pipe, O_CLOEXEC) != 0) {
    throw OutputError(std::string("cannot create a pipe: ") + std::strerror(errno));
  }
  for (int* fd : {&to_pipe[0], &to_pipe[1], &from_pipe[0], &from_pipe[1]}) *fd = HighDescriptor(*fd);
  std::vector<std::string> words = {options.program};
  words.insert(words.end(), options.arguments.begin(), options.arguments.end());
  words.push_back("--worker");
  words.push_back(std::to_string(id));
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid < 0) throw OutputError(std::string("cannot start a worker: ") + std::strerror(errno));
  if (pid == 0) {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    signal(SIGINT, SIG_IGN);
    dup2(to_pipe[0], 3);
    dup2(from_pipe[1], 4);
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) dup2(null, 1);
    execv(argv[0], argv.data());
    _exit(127);
  }
  close(to_pipe[0]);
  close(from_pipe[1]);
  Worker worker;
  worker.pid = pid;
  worker.to = to_pipe[1];
  worker.from = from_pipe[0];
  return worker;
}

/// How the worker `pid` ended, in words.
std::string Reap(pid_t pid) {
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return "the worker process could not be waited for";
  }
  if (WIFSIGNALED(status)) {
    return "the worker process ended by signal " + std::to_string(WTERMSIG(status)) +
           " (" + strsignal(WTERMSIG(status)) + ")";
  }
  return "the worker process exited with code " + std::to_string(WEXITSTATUS(status));
}

bool Stopped(const CasePoolOptions& options) {
  return options.stop && options.stop->load();
}

}  // namespace

void RunCasePool(const CasePoolOptions& options, const std::vector<int>& indices,
                 const std::function<void(int, int)>& done,
                 const std::function<void(int, const std::string&)>& lost) {
  std::deque<int> pending(indices.begin(), indices.end());
  std::map<int, int> losses;
  std::vector<Worker> workers;
  int started = 0;
  while (true) {
    const bool stopping = Stopped(options);
    size_t idle = 0;
    for (const Worker& worker : workers) idle += worker.index < 0 && worker.to >= 0;
    while (!stopping && static_cast<int>(workers.size()) < options.jobs && pending.size() > idle) {
      workers.push_back(Spawn(options, ++started));
      ++idle;
    }
    for (Worker& worker : workers) {
      if (worker.index >= 0 || worker.to < 0) continue;
      if (!stopping && !pending.empty()) {
        worker.index = pending.front();
        pending.pop_front();
        const std::string line = std::to_string(worker.index) + "\n";
        if (write(worker.to, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
          close(worker.to);  // the worker is gone; its end of file below reports the case
          worker.to = -1;
        }
      } else {
        close(worker.to);  // nothing more: the worker exits
        worker.to = -1;
      }
    }
    if (workers.empty()) break;
    std::vector<pollfd> fds;
    for (const Worker& worker : workers) fds.push_back({worker.from, POLLIN, 0});
    if (poll(fds.data(), fds.size(), 200) < 0) {
      if (errno == EINTR) continue;
      throw OutputError(std::string("cannot wait for the workers: ") + std::strerror(errno));
    }
    for (size_t w = 0; w < workers.size(); ++w) {
      if (!(fds[w].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      Worker& worker = workers[w];
      char chunk[256];
      const ssize_t n = read(worker.from, chunk, sizeof chunk);
      if (n < 0 && errno == EINTR) continue;
      if (n > 0) {
        worker.buffer.append(chunk, static_cast<size_t>(n));
        size_t newline;
        while ((newline = worker.buffer.find('\n')) != std::string::npos) {
          const std::string answer = worker.buffer.substr(0, newline);
          worker.buffer.erase(0, newline + 1);
          const size_t space = answer.find(' ');
          const int code = space == std::string::npos ? 0 : std::atoi(answer.c_str() + space + 1);
          if (worker.index >= 0) done(worker.index, code);
          worker.index = -1;
        }
        continue;
      }
      // End of file: the worker has exited (at the end of its input, or killed).
      close(worker.from);
      worker.from = -1;
      if (worker.to >= 0) close(worker.to);
      const std::string reason = Reap(worker.pid);
      if (worker.index >= 0) {
        if (++losses[worker.index] < 2) {
          pending.push_front(worker.index);
        } else {
          lost(worker.index, reason + ", twice");
        }
      }
      worker.pid = -1;
    }
    std::erase_if(workers, [](const Worker& worker) { return worker.pid < 0; });
  }
}

RunDirectory::RunDirectory(const std::string& prefix) {
  std::string pattern = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (!mkdtemp(pattern.data())) {
    throw OutputError("cannot create a directory " + pattern + ": " + std::strerror(errno));
  }
  path_ = pattern;
}

RunDirectory::~RunDirectory() {
  std::error_code error;
  std::filesystem::remove_all(path_, error);
}

bool WriteWholeFile(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".partial";
  const int fd = open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    written += static_cast<size_t>(n);
  }
  const bool closed = close(fd) == 0;
  return written == text.size() && closed && rename(temporary.c_str(), path.c_str()) == 0;
}

void ServeCases(const std::function<int(int)>& run) {
  std::string buffer;
  char chunk[256];
  while (true) {
    const ssize_t n = read(3, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    buffer.append(chunk, static_cast<size_t>(n));
    size_t newline;
    while ((newline = buffer.find('\n')) != std::string::npos) {
      const int index = std::atoi(buffer.substr(0, newline).c_str());
      buffer.erase(0, newline + 1);
      const std::string line = std::to_string(index) + " " + std::to_string(run(index)) + "\n";
      size_t written = 0;
      while (written < line.size()) {
        const ssize_t m = write(4, line.data() + written, line.size() - written);
        if (m < 0 && errno == EINTR) continue;
        if (m <= 0) return;  // the parent is gone
        written += static_cast<size_t>(m);
      }
    }
  }
}

}  // namespace ocplab::runs
