#include "ocplab/runs/sweep_journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>

#include "ocplab/core/error.h"

namespace ocplab::runs {
namespace {

namespace fs = std::filesystem;

bool IsShard(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.rfind("journal-", 0) == 0 && path.extension() == ".jsonl";
}

/// Appends the scalar leaves of `value` under `prefix` (objects as dotted names; arrays
/// and nested arrays left out).
void Flatten(const nlohmann::json& value, const std::string& prefix,
             std::vector<std::pair<std::string, nlohmann::json>>& cells) {
  if (value.is_object()) {
    for (const auto& [key, item] : value.items()) Flatten(item, prefix + "." + key, cells);
  } else if (!value.is_array()) {
    cells.emplace_back(prefix, value);
  }
}

std::string CsvCell(const nlohmann::json& value) {
  std::string text = value.is_string() ? value.get<std::string>()
                     : value.is_null() ? std::string()
                                       : value.dump();
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

JournalWriter::JournalWriter(const std::string& directory, const std::string& worker)
    : path_((fs::path(directory) / ("journal-" + worker + ".jsonl")).string()) {
  fd_ = open(path_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) throw OutputError("cannot open " + path_ + ": " + std::strerror(errno));
  // A line torn by a killed writer is ended, so that the next line stands on its own.
  const off_t size = lseek(fd_, 0, SEEK_END);
  char last = '\n';
  if (size > 0 && pread(fd_, &last, 1, size - 1) == 1 && last != '\n' &&
      write(fd_, "\n", 1) != 1) {
    throw OutputError("cannot write " + path_ + ": " + std::strerror(errno));
  }
}

JournalWriter::~JournalWriter() {
  if (fd_ >= 0) close(fd_);
}

void JournalWriter::Append(int index, const SweepRow& row) {
  const std::string line = nlohmann::json{{"index", index}, {"row", row}}.dump() + "\n";
  size_t written = 0;
  while (written < line.size()) {
    const ssize_t n = write(fd_, line.data() + written, line.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw OutputError("cannot write " + path_ + ": " + std::strerror(errno));
    written += static_cast<size_t>(n);
  }
}

bool HasJournal(const std::string& directory) {
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    if (IsShard(entry.path())) return true;
  }
  return false;
}

std::map<int, SweepRow> ReadJournal(const std::string& directory) {
  std::set<fs::path> shards;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    if (IsShard(entry.path())) shards.insert(entry.path());
  }
  std::map<int, SweepRow> rows;
  for (const fs::path& shard : shards) {
    std::ifstream in(shard);
    std::string line;
    while (std::getline(in, line)) {
      const nlohmann::json record = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
      if (!record.is_object() || !record.contains("index") || !record["index"].is_number_integer() ||
          !record.contains("row") || !record["row"].is_object()) {
        continue;  // a line torn by a killed process
      }
      const int index = record["index"].get<int>();
      const auto found = rows.find(index);
      if (found == rows.end() || found->second.value("status", "") == "worker_lost") {
        rows[index] = record["row"];
      }
    }
  }
  return rows;
}

void WriteSweepResults(const std::string& directory, const std::string& problem, int cases,
                       const std::map<int, SweepRow>& rows) {
  nlohmann::json array = nlohmann::json::array();
  std::vector<std::string> columns = {"index"};
  std::set<std::string> known = {"index"};
  std::vector<std::map<std::string, nlohmann::json>> lines;
  for (const auto& [index, row] : rows) {
    nlohmann::json indexed = row;
    indexed["index"] = index;
    array.push_back(indexed);
    std::vector<std::pair<std::string, nlohmann::json>> cells = {{"index", index}};
    if (row.contains("case")) {
      for (const auto& [key, value] : row["case"].items()) cells.emplace_back(key, value);
    }
    for (const char* field : {"status", "verdict", "objective", "iterations", "derived", "time_s",
                              "nlp", "verification"}) {
      if (row.contains(field)) Flatten(row[field], field, cells);
    }
    std::map<std::string, nlohmann::json> line;
    for (auto& [name, value] : cells) {
      if (known.insert(name).second) columns.push_back(name);
      line[name] = value;
    }
    lines.push_back(std::move(line));
  }
  const fs::path json_path = fs::path(directory) / "results.json";
  std::ofstream json(json_path);
  json << nlohmann::json{{"problem", problem}, {"cases", cases}, {"rows", array}}.dump(2) << "\n";
  json.flush();
  if (!json) throw OutputError("cannot write " + json_path.string());
  const fs::path csv_path = fs::path(directory) / "results.csv";
  std::ofstream csv(csv_path);
  for (size_t c = 0; c < columns.size(); ++c) csv << (c ? "," : "") << CsvCell(columns[c]);
  csv << "\n";
  for (const auto& line : lines) {
    for (size_t c = 0; c < columns.size(); ++c) {
      const auto found = line.find(columns[c]);
      csv << (c ? "," : "") << (found == line.end() ? std::string() : CsvCell(found->second));
    }
    csv << "\n";
  }
  csv.flush();
  if (!csv) throw OutputError("cannot write " + csv_path.string());
}

}  // namespace ocplab::runs
