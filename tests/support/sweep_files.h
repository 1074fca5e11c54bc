// The files of a sweep's directory as the tests read them: a JSON file, the case indices of
// a journal shard, and how many journal lines each case index has over every shard
// (journal-*.jsonl).
#pragma once

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ocplab::test {

inline nlohmann::json ReadJson(const std::filesystem::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

/// The case indices of one journal shard's lines, in order (torn lines left out).
inline std::vector<int> ShardIndices(const std::filesystem::path& shard) {
  std::vector<int> indices;
  std::ifstream in(shard);
  std::string line;
  while (std::getline(in, line)) {
    const auto record = nlohmann::json::parse(line, nullptr, false);
    if (record.is_object()) indices.push_back(record["index"].get<int>());
  }
  return indices;
}

/// Journal lines per case index, over all shards (torn lines not counted).
inline std::map<int, int> JournalCounts(const std::filesystem::path& directory) {
  std::map<int, int> counts;
  for (const auto& entry : std::filesystem::directory_iterator(directory)) {
    if (entry.path().filename().string().rfind("journal-", 0) != 0) continue;
    for (const int index : ShardIndices(entry.path())) ++counts[index];
  }
  return counts;
}

}  // namespace ocplab::test
