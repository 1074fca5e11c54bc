// The files of a sweep's directory as the tests read them: a JSON file, and how many
// journal lines each case index has over every shard (journal-*.jsonl).
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace ocplab::test {

inline nlohmann::json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// Journal lines per case index, over all shards (torn lines not counted).
inline std::map<int, int> JournalCounts(const std::filesystem::path& directory) {
  std::map<int, int> counts;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (entry.path().filename().string().rfind("journal-", 0) != 0) continue;
    std::ifstream in(entry.path());
    std::string line;
    while (std::getline(in, line)) {
      const auto record = nlohmann::json::parse(line, nullptr, false);
      if (record.is_object()) ++counts[record["index"].get<int>()];
    }
  }
  return counts;
}

}  // namespace ocplab::test
