#include "ocplab/app/reproduce_command.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ocplab/core/error.h"

namespace ocplab::cli {

int RunReproduce(const std::vector<bench::PaperEntry>& papers, const ReproduceRequest& request,
                 std::ostream& out, std::ostream& progress) {
  std::vector<const bench::PaperEntry*> selected;
  for (const auto& entry : papers) {
    if (request.paper == "all" || request.paper == entry.name) selected.push_back(&entry);
  }
  if (selected.empty()) {
    std::string allowed = "all";
    for (const auto& entry : papers) allowed += ", " + entry.name;
    throw InvalidInput("paper", request.paper,
                       papers.empty() ? "none: this program reproduces no paper"
                                      : "one of: " + allowed);
  }
  nlohmann::json reproductions = nlohmann::json::array();
  std::ostringstream summary;
  for (const bench::PaperEntry* entry : selected) {
    bench::PaperRunOptions options;
    options.progress = &progress;
    if (!request.out_directory.empty()) {
      options.out_directory = (std::filesystem::path(request.out_directory) / entry->name).string();
    }
    progress << entry->name << "\n";
    const bench::PaperReproduction reproduction = entry->reproduce(options);
    if (!options.out_directory.empty()) {
      bench::WriteRowTables(reproduction, options.out_directory, "tables");
    }
    if (request.json) {
      reproductions.push_back(bench::ToJson(reproduction));
    } else {
      bench::PrintReproduction(reproduction, out);
      out << "\n";
    }
    summary << bench::SummaryLine(reproduction) << "\n";
  }
  if (request.json) {
    out << (reproductions.size() == 1 ? reproductions.front()
                                      : nlohmann::json{{"reproductions", reproductions}})
               .dump(2)
        << "\n";
  } else {
    out << "Summary\n" << summary.str();
  }
  return 0;
}

}  // namespace ocplab::cli
