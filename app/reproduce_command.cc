#include "ocplab/app/reproduce_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "ocplab/app/exit_codes.h"
#include "ocplab/app/jobs_option.h"
#include "ocplab/app/progress.h"
#include "ocplab/core/error.h"
#include "ocplab/solve/output_directory.h"

namespace ocplab::cli {

CommandSpec ReproduceCommandSpec(const std::vector<bench::PaperEntry>& papers) {
  std::string names;
  for (const auto& entry : papers) names += entry.name + ", ";
  return {"reproduce",
          "reproduce a paper's tables (or all papers) beside ours",
          {{"paper", names + "or all"}},
          {{"--json", "", "print one JSON object instead of the tables", false, ""},
           {"--out", "DIR", "write the tables (CSV, Markdown) and figures in DIR/PAPER", false, ""},
           {"--quiet", "", "no progress lines on stderr", false, ""},
           {"--jobs", "N",
            "worker processes for the solves of leo-altitude, " + kJobsRange.Text() +
                " (the other papers' few solves run in this process); 1: every solve in "
                "this process",
            false, "the number of cores"},
           {"--run", "DIR", "internal: the files of a parallel reproduction (with --worker)",
            false, ""},
           {"--worker", "ID", "internal: serve the solves of a parallel reproduction", false,
            ""}}};
}

int RunReproduceCommand(const std::vector<bench::PaperEntry>& papers,
                        const ParsedArguments& arguments, std::ostream& out, std::ostream& err,
                        const CommandContext& context) {
  const std::string& paper = arguments.positionals().front();
  std::vector<const bench::PaperEntry*> selected;
  for (const auto& entry : papers) {
    if (paper == "all" || paper == entry.name) selected.push_back(&entry);
  }
  if (selected.empty()) {
    std::string allowed = "all";
    for (const auto& entry : papers) allowed += ", " + entry.name;
    throw InvalidInput(
        "paper", paper,
        papers.empty() ? "none: this program reproduces no paper" : "one of: " + allowed);
  }
  if (const auto worker = arguments.Value("--worker")) {
    const std::optional<std::string> run = arguments.Value("--run");
    if (!run) throw InvalidInput("--run", "", "the directory of the run the worker serves");
    if (selected.size() != 1 || !selected.front()->serve) {
      throw InvalidInput("paper", paper, "a paper whose solves run in worker processes");
    }
    return selected.front()->serve(*run, *worker);
  }
  if (const auto run = arguments.Value("--run")) {
    throw InvalidInput("--run", *run, "only with --worker (internal to parallel reproductions)");
  }
  RefuseMpiRanks("reproduce");
  const int jobs = JobsOption(arguments, context, CoreCount());
  const bool json = arguments.Has("--json");
  const std::optional<std::string> out_directory = arguments.Value("--out");
  if (out_directory) {
    PrepareOutputDirectory("--out", *out_directory);
    for (const bench::PaperEntry* entry : selected) {
      PrepareOutputDirectory("--out",
                             (std::filesystem::path(*out_directory) / entry->name).string());
    }
  }
  const Progress progress(context.quiet ? nullptr : &err);
  nlohmann::json reproductions = nlohmann::json::array();
  std::ostringstream summary;
  int code = kExitSuccess;
  for (const bench::PaperEntry* entry : selected) {
    bench::PaperRunOptions options;
    options.progress = progress.stream();
    options.solver_progress = progress.SolverCallback();
    options.workers.jobs = jobs;
    options.workers.arguments = [name = entry->name](const std::string& run_directory) {
      return std::vector<std::string>{"reproduce", name, "--run", run_directory, "--quiet"};
    };
    if (out_directory) {
      options.out_directory = (std::filesystem::path(*out_directory) / entry->name).string();
    }
    progress.Line(entry->name + ": start" +
                  (entry->serve && jobs > 1 ? ", " + std::to_string(jobs) + " worker processes"
                                            : std::string()));
    const bench::PaperReproduction reproduction = entry->reproduce(options);
    char done[64];
    std::snprintf(done, sizeof done, ": done in %.1f s", reproduction.seconds);
    progress.Line(entry->name + done);
    if (!options.out_directory.empty()) {
      bench::WriteRowTables(reproduction, options.out_directory, "tables");
    }
    if (json) {
      reproductions.push_back(bench::ToJson(reproduction));
    } else {
      bench::PrintReproduction(reproduction, out);
      out << "\n";
    }
    summary << bench::SummaryLine(reproduction) << "\n";
    if (bench::UnverifiedRows(reproduction) > 0) code = kExitUnverified;
  }
  if (json) {
    out << (reproductions.size() == 1 ? reproductions.front()
                                      : nlohmann::json{{"reproductions", reproductions}})
               .dump(2)
        << "\n";
  } else {
    out << "Summary\n" << summary.str();
  }
  return code;
}

}  // namespace ocplab::cli
