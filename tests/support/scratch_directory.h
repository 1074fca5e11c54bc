// An empty scratch directory of the running test process: the temporary directory's
// ocplab_<name>_<pid>, so that suites of several build trees may run side by side.  Every
// directory made here is removed when the process exits normally; one left by a crash is
// emptied by the next process that gets the same pid and name.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace ocplab::test {

/// Creates (emptied first) and returns the directory.
inline std::filesystem::path ScratchDirectory(const std::string& name) {
  struct RemovedAtExit {
    std::vector<std::filesystem::path> directories;
    ~RemovedAtExit() {
      std::error_code ignored;  // a destructor must not throw
      for (const auto& directory : directories) std::filesystem::remove_all(directory, ignored);
    }
  };
  static RemovedAtExit created;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("ocplab_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  created.directories.push_back(dir);
  return dir;
}

}  // namespace ocplab::test
