// An empty scratch directory of the running test process: the temporary directory's
// ocplab_<name>_<pid>, so that suites of several build trees may run side by side.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace ocplab::test {

/// Creates (emptied first) and returns the directory.
inline std::filesystem::path ScratchDirectory(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("ocplab_" + name + "_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ocplab::test
