#include "ocplab/solve/output_directory.h"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "ocplab/core/error.h"

namespace ocplab {

void PrepareOutputDirectory(const std::string& field, const std::string& directory) {
  namespace fs = std::filesystem;
  const std::string allowed = "a directory that can be created and written";
  if (directory.empty()) throw InvalidInput(field, directory, allowed + " (the path is empty)");
  std::error_code error;
  const fs::path path(directory);
  if (fs::exists(path, error) && !fs::is_directory(path, error)) {
    throw InvalidInput(field, directory, allowed + "; this path exists and is not a directory");
  }
  fs::create_directories(path, error);
  if (error) throw InvalidInput(field, directory, allowed + "; " + error.message());
  const fs::path probe = path / ".ocplab-write-probe";
  bool written = false;
  {
    std::ofstream file(probe, std::ios::binary | std::ios::trunc);
    file << "probe\n";
    file.flush();
    written = static_cast<bool>(file);
  }
  fs::remove(probe, error);
  if (!written) throw InvalidInput(field, directory, allowed + "; a file cannot be written in it");
}

}  // namespace ocplab
