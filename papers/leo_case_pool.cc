#include "ocplab/papers/leo_case_pool.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "ocplab/benchmarks/case_pool.h"
#include "ocplab/core/error.h"
#include "ocplab/papers/leo_case_json.h"

namespace ocplab::papers {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// A fresh directory under the temporary directory, removed with everything in it.
class RunDirectory {
 public:
  RunDirectory() {
    std::string pattern = (fs::temp_directory_path() / "ocplab-leo-XXXXXX").string();
    if (!mkdtemp(pattern.data())) {
      throw OutputError("cannot create a directory " + pattern + ": " + std::strerror(errno));
    }
    path_ = pattern;
  }
  ~RunDirectory() {
    std::error_code error;
    fs::remove_all(path_, error);
  }
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

fs::path ResultPath(const std::string& directory, int index) {
  return fs::path(directory) / ("result-" + std::to_string(index) + ".json");
}

/// Writes `text` to `path` whole (a temporary file renamed over it); false when it fails.
bool WriteWhole(const fs::path& path, const std::string& text) {
  const std::string temporary = path.string() + ".partial";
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

/// The result of a task no worker finished.
LeoCaseResult LostResult(const LeoTask& task, const std::string& reason) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  LeoCaseResult result;
  result.leo_case = task.leo_case;
  result.problem = task.problem;
  result.transcription = task.method.transcription;
  result.status = "worker_lost";
  result.seconds = result.solver_seconds = result.evaluation_seconds = kNaN;
  result.verification = {kNaN, kNaN, kNaN, kNaN, kNaN, false, reason};
  return result;
}

LeoCaseResult ReadResult(const std::string& directory, int index, const LeoTask& task) {
  std::ifstream in(ResultPath(directory, index));
  const json value = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!in.is_open() || value.is_discarded()) {
    return LostResult(task, "the worker's result could not be read");
  }
  try {
    return LeoCaseResultFromJson(value);
  } catch (const std::exception& e) {
    return LostResult(task, std::string("the worker's result could not be read: ") + e.what());
  }
}

}  // namespace

LeoCaseRunner LeoWorkerRunner(const bench::PaperWorkers& workers) {
  return [workers](const std::vector<LeoTask>& tasks, const LeoReproductionOptions& options,
                   const std::function<void(size_t)>&,
                   const std::function<void(size_t, LeoCaseResult)>& done) {
    const RunDirectory run;
    json list = json::array();
    for (const LeoTask& task : tasks) list.push_back(LeoTaskToJson(task));
    json solver_options = json::array();
    for (const auto& option : options.solver_options) solver_options.push_back(option.ToString());
    const json file = {{"tasks", list},
                       {"solver", options.solver},
                       {"solver_options", solver_options},
                       {"verification_tolerance", options.verification_tolerance}};
    if (!WriteWhole(fs::path(run.path()) / "tasks.json", file.dump())) {
      throw OutputError("cannot write " + (fs::path(run.path()) / "tasks.json").string());
    }
    bench::CasePoolOptions pool;
    pool.program = workers.program;
    pool.arguments = workers.arguments(run.path());
    pool.jobs = workers.jobs;
    std::vector<int> indices;
    for (size_t i = 0; i < tasks.size(); ++i) indices.push_back(static_cast<int>(i));
    bench::RunCasePool(
        pool, indices,
        [&](int index, int) { done(index, ReadResult(run.path(), index, tasks[index])); },
        [&](int index, const std::string& reason) { done(index, LostResult(tasks[index], reason)); });
  };
}

int ServeLeoTasks(const std::string& run_directory, const std::string& /*worker*/) {
  const fs::path path = fs::path(run_directory) / "tasks.json";
  std::ifstream in(path);
  const json file = json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (!in.is_open() || file.is_discarded()) throw OutputError("cannot read " + path.string());
  LeoReproductionOptions options;
  std::vector<LeoTask> tasks;
  try {
    for (const json& task : file.at("tasks")) tasks.push_back(LeoTaskFromJson(task));
    options.solver = file.at("solver").get<std::string>();
    for (const json& option : file.at("solver_options")) {
      options.solver_options.push_back(solvers::SolverOption::Parse(option.get<std::string>()));
    }
    options.verification_tolerance = file.at("verification_tolerance").get<double>();
  } catch (const std::exception& e) {
    throw OutputError("cannot read " + path.string() + ": " + e.what());
  }
  bench::ServeCases([&](int index) {
    if (index < 0 || index >= static_cast<int>(tasks.size())) return 2;
    const LeoTask& task = tasks[index];
    const LeoCaseResult result = SolveLeoCase(task.leo_case, task.problem, task.method, options);
    return WriteWhole(ResultPath(run_directory, index), LeoCaseResultToJson(result).dump()) ? 0 : 4;
  });
  return 0;
}

}  // namespace ocplab::papers
