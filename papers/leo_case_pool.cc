#include "ocplab/papers/leo_case_pool.h"

#include <algorithm>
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

fs::path ResultPath(const std::string& directory, int index) {
  return fs::path(directory) / ("result-" + std::to_string(index) + ".json");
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

LeoCaseRunner LeoWorkerRunner(const bench::WorkerProcesses& workers) {
  return [workers](const std::vector<LeoTask>& tasks, const LeoReproductionOptions& options,
                   const std::function<void(size_t)>&,
                   const std::function<void(size_t, LeoCaseResult)>& done) {
    const bench::RunDirectory run("ocplab-leo");
    json list = json::array();
    for (const LeoTask& task : tasks) list.push_back(LeoTaskToJson(task));
    json solver_options = json::array();
    for (const auto& option : options.solver_options) solver_options.push_back(option.ToString());
    const json file = {{"tasks", list},
                       {"solver", options.solver},
                       {"solver_options", solver_options},
                       {"verification_tolerance", options.verification_tolerance}};
    if (!bench::WriteWholeFile((fs::path(run.path()) / "tasks.json").string(), file.dump())) {
      throw OutputError("cannot write " + (fs::path(run.path()) / "tasks.json").string());
    }
    bench::CasePoolOptions pool;
    pool.program = workers.program;
    pool.arguments = workers.arguments(run.path());
    pool.jobs = workers.jobs;
    // Longest first (the full model's cycles by length; the T = Drag baselines and the
    // averaged model take small meshes), so that no long solve starts last and leaves the
    // other workers idle; the results are read back by index whatever the order.
    const auto cost = [&](int i) {
      const LeoTask& task = tasks[i];
      const bool cycle = task.problem == "leo-altitude" && task.leo_case.strategy == "cycle";
      return cycle ? task.leo_case.period_days : 0.0;
    };
    std::vector<int> indices;
    for (size_t i = 0; i < tasks.size(); ++i) indices.push_back(static_cast<int>(i));
    std::stable_sort(indices.begin(), indices.end(),
                     [&](int a, int b) { return cost(a) > cost(b); });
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
    return bench::WriteWholeFile(ResultPath(run_directory, index).string(),
                                LeoCaseResultToJson(result).dump()) ? 0 : 4;
  });
  return 0;
}

}  // namespace ocplab::papers
