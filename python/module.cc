// ocplab._ocplab: the library API for Python (python/ocplab/__init__.py wraps it).
//
// Problems come from the same catalogue as the `ocplab` program: the validation problems,
// every problem registered with ocplab::RegisterProblem (also by a shared library loaded
// later, load_library), and the papers' problems.  Options arrive as the words of
// `ocplab solve` ("--nodes=20") and are read by the command line's own readers
// (app/solve_command.h), so that bad input raises ValueError with the command line's one-line
// message; every solve runs with the GIL released, one at a time (Ipopt with MUMPS is not
// thread-safe: two solves at once crash inside MUMPS), so that other Python threads run
// meanwhile and a second thread's solve waits for the first.  Results are the JSON objects of the
// command line turned into Python values (doubles unchanged) and the trajectory as NumPy
// arrays.
#include <dlfcn.h>
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "ocplab/app/arguments.h"
#include "ocplab/app/cli.h"
#include "ocplab/app/solve_command.h"
#include "ocplab/benchmarks/bench_matrix.h"
#include "ocplab/benchmarks/paper_reproduction.h"
#include "ocplab/benchmarks/sweep.h"
#include "ocplab/core/error.h"
#include "ocplab/papers/paper_problems.h"
#include "ocplab/papers/paper_registry.h"
#include "ocplab/solve/solve.h"
#include "ocplab/solve/solve_report.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/registry.h"

namespace py = pybind11;

namespace ocplab::python {
namespace {

/// The `ocplab` program's catalogue, built at each call so that problems registered by a
/// library loaded since are included.
CliCatalogue Catalogue() {
  CliCatalogue catalogue = DefaultCatalogue(papers::PaperProblems());
  catalogue.papers = papers::Papers();
  return catalogue;
}

/// Held (with the GIL released) by every call that solves.
std::mutex solve_mutex;

/// Releases the GIL, then waits for the other solves: the lock of one solving call.
class SolveLock {
 public:
  SolveLock() : lock_(solve_mutex) {}

 private:
  py::gil_scoped_release release_;  // first released, last reacquired
  std::lock_guard<std::mutex> lock_;
};

/// A JSON value as Python values: objects as dicts, arrays as lists, numbers as int or float
/// (the same double), null as None.
py::object ToPython(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return py::none();
    case nlohmann::json::value_t::boolean:
      return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer:
      return py::int_(value.get<long long>());
    case nlohmann::json::value_t::number_unsigned:
      return py::int_(value.get<unsigned long long>());
    case nlohmann::json::value_t::number_float:
      return py::float_(value.get<double>());
    case nlohmann::json::value_t::string:
      return py::str(value.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& item : value) list.append(ToPython(item));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = ToPython(item);
      return dict;
    }
    default:
      throw InternalError("JSON value of unexpected type");
  }
}

/// `words` (options of `ocplab solve`) parsed for `problem`.
cli::ParsedArguments ParseSolveWords(const std::string& problem,
                                     const std::vector<std::string>& words) {
  std::vector<std::string> all{problem};
  all.insert(all.end(), words.begin(), words.end());
  return cli::ParseArguments(cli::SolveCommandSpec(), all);
}

/// A solve's outcome (shared, so that copies in Python are cheap).
class PyResult {
 public:
  explicit PyResult(SolveResult result)
      : result_(std::make_shared<SolveResult>(std::move(result))) {}

  py::object Json() const { return ToPython(ToJson(*result_)); }
  const SolveResult& result() const { return *result_; }

  /// State and control at `times` by the method's interpolation: arrays (n, nx) and (n, nu).
  py::tuple Interpolate(const py::array_t<double, py::array::c_style | py::array::forcecast>&
                            times) const {
    if (times.ndim() != 1) throw InvalidInput("t", std::to_string(times.ndim()) + "-d", "1-d times");
    const Trajectory& trajectory = result_->trajectory();
    const auto n = static_cast<Eigen::Index>(times.shape(0));
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x(
        n, trajectory.state.dimension());
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> u(
        n, trajectory.control.dimension());
    const double* t = times.data();
    {
      py::gil_scoped_release release;
      for (Eigen::Index i = 0; i < n; ++i) {
        trajectory.State(t[i], std::span<double>(x.row(i).data(), x.cols()));
        trajectory.Control(t[i], std::span<double>(u.row(i).data(), u.cols()));
      }
    }
    return py::make_tuple(x, u);
  }

 private:
  std::shared_ptr<const SolveResult> result_;
};

PyResult SolveWords(const std::string& problem_name, const std::vector<std::string>& words) {
  const CliCatalogue catalogue = Catalogue();
  const ProblemEntry& entry = catalogue.problems.Find(problem_name);
  const cli::ParsedArguments arguments = ParseSolveWords(entry.name, words);
  SolveOptions options = cli::ReadSolveOptions(arguments);
  std::shared_ptr<const Problem> problem = entry.Make(arguments.Values("--set"));
  CheckNlpFits(*problem, options);
  const SolveLock lock;
  // max_seconds bounds the solve from its turn on, as --max-seconds bounds the command.
  options.deadline = std::chrono::steady_clock::now() +
                     std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                         std::chrono::duration<double>(options.solver_options.max_seconds));
  return PyResult(Solve(std::move(problem), options));
}

py::list SweepRows(const std::string& problem,
                   const std::vector<std::pair<std::string, std::vector<std::string>>>& grid,
                   const std::vector<std::vector<std::string>>& cases,
                   const std::vector<std::string>& words) {
  const CliCatalogue catalogue = Catalogue();
  bench::SweepRequest request;
  request.problem = catalogue.problems.Find(problem).name;
  for (const auto& [parameter, values] : grid) request.grid.push_back({parameter, values});
  request.cases = cases;
  const cli::ParsedArguments arguments = ParseSolveWords(request.problem, words);
  request.assignments = arguments.Values("--set");
  request.options = cli::ReadSolveOptions(arguments);
  std::vector<bench::SweepRow> rows;
  {
    const SolveLock lock;
    rows = bench::Sweep(request, catalogue.problems);
  }
  py::list list;
  for (const auto& row : rows) list.append(ToPython(row));
  return list;
}

py::list BenchRows(const std::vector<std::string>& problems,
                   const std::vector<std::string>& transcriptions,
                   const std::vector<std::string>& solvers, const std::vector<int>& nodes,
                   int segments, int repeats, const std::vector<std::string>& words) {
  const CliCatalogue catalogue = Catalogue();
  bench::BenchRequest request;
  request.problems = problems;
  request.transcriptions = transcriptions;
  request.solvers = solvers;
  request.nodes = nodes;
  request.segments = segments;
  request.repeats = repeats;
  const cli::ParsedArguments arguments = ParseSolveWords("bench", words);
  request.assignments = arguments.Values("--set");
  const SolveOptions options = cli::ReadSolveOptions(arguments);
  request.options = options.solver_options;
  request.warm_start = options.feasibility_warm_start ? "ceres" : "";
  std::vector<bench::BenchCell> cells;
  {
    const SolveLock lock;
    std::ostream no_progress(nullptr);
    cells = bench::RunBenchMatrix(catalogue.problems, request, no_progress);
  }
  py::list list;
  for (const bench::BenchCell& cell : cells) {
    nlohmann::json row = {{"problem", cell.problem},
                          {"transcription", cell.transcription},
                          {"solver", cell.solver},
                          {"nodes", cell.nodes},
                          {"refused", cell.refused},
                          {"succeeded", cell.succeeded},
                          {"reason", cell.reason},
                          {"median_time_s",
                           {{"total", cell.median_total},
                            {"setup", cell.median_setup},
                            {"evaluation", cell.median_evaluation},
                            {"solver", cell.median_solver},
                            {"verification", cell.median_verification}}},
                          {"runs", cell.runs}};
    list.append(ToPython(row));
  }
  return list;
}

py::list ReproduceRows(const std::string& paper) {
  const CliCatalogue catalogue = Catalogue();
  std::vector<const bench::PaperEntry*> selected;
  std::string allowed = "all";
  for (const auto& entry : catalogue.papers) {
    if (paper == "all" || paper == entry.name) selected.push_back(&entry);
    allowed += ", " + entry.name;
  }
  if (selected.empty()) throw InvalidInput("paper", paper, "one of: " + allowed);
  py::list list;
  for (const bench::PaperEntry* entry : selected) {
    nlohmann::json reproduction;
    {
      const SolveLock lock;
      reproduction = bench::ToJson(entry->reproduce({}));
    }
    for (nlohmann::json& row : reproduction["rows"]) {
      row["paper"] = entry->name;
      list.append(ToPython(row));
    }
  }
  return list;
}

py::list Problems() {
  py::list list;
  const CliCatalogue catalogue = Catalogue();
  for (const ProblemEntry& entry : catalogue.problems.entries()) {
    py::list parameters;
    for (const ParameterSpec& spec : entry.parameters) {
      py::dict parameter;
      parameter["name"] = spec.name;
      parameter["description"] = spec.description;
      parameter["unit"] = spec.unit;
      if (spec.is_choice()) {
        parameter["default"] = spec.default_choice;
        parameter["choices"] = spec.choices;
      } else {
        parameter["default"] = spec.default_value;
        parameter["minimum"] = spec.minimum;
        parameter["maximum"] = spec.maximum;
      }
      parameter["allowed"] = spec.AllowedText();
      parameters.append(parameter);
    }
    py::dict problem;
    problem["name"] = entry.name;
    problem["description"] = entry.description;
    problem["parameters"] = parameters;
    list.append(problem);
  }
  return list;
}

py::list Transcriptions() {
  py::list list;
  for (const auto& transcription : transcriptions::AllTranscriptions()) {
    py::dict item;
    item["name"] = std::string(transcription->name());
    item["description"] = std::string(transcription->description());
    item["min_nodes"] = transcription->min_nodes();
    item["max_nodes"] = transcription->max_nodes();
    item["max_segments"] = transcription->max_segments();
    list.append(item);
  }
  return list;
}

std::vector<std::string> PaperNames() {
  std::vector<std::string> names;
  for (const auto& entry : papers::Papers()) names.push_back(entry.name);
  return names;
}

/// Loads a shared library with its symbols global, so that the problems it registers at load
/// time (ocplab::RegisterProblem) join the catalogue.
void LoadLibrary(const std::string& path) {
  if (!dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL)) {
    const char* reason = dlerror();
    throw InvalidInput("library", path, std::string("a loadable shared library (") +
                                            (reason ? reason : "unknown error") + ")");
  }
}

}  // namespace
}  // namespace ocplab::python

PYBIND11_MODULE(_ocplab, module) {
  using namespace ocplab::python;
  module.doc() = "ocplab's library API (use the ocplab package)";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const ocplab::InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<PyResult>(module, "Result")
      .def("json", &PyResult::Json, "The object of `ocplab solve --json` as Python values.")
      .def("interpolate", &PyResult::Interpolate, py::arg("t"),
           "State and control at the times t by the method's interpolation.")
      .def_property_readonly(
          "t", [](const PyResult& r) { return r.result().trajectory().nodes.times; })
      .def_property_readonly("x",
                             [](const PyResult& r) { return r.result().trajectory().nodes.states; })
      .def_property_readonly(
          "u", [](const PyResult& r) { return r.result().trajectory().nodes.controls; })
      .def_property_readonly(
          "costates", [](const PyResult& r) { return r.result().trajectory().nodes.costates; })
      .def_property_readonly(
          "state_names", [](const PyResult& r) { return r.result().problem().setup().state_names; })
      .def_property_readonly(
          "control_names",
          [](const PyResult& r) { return r.result().problem().setup().control_names; });
  module.def("problems", &Problems);
  module.def("transcriptions", &Transcriptions);
  module.def("solvers", &ocplab::solvers::SolverNames);
  module.def("papers", &PaperNames);
  module.def("solve", &SolveWords, py::arg("problem"), py::arg("words"));
  module.def("sweep", &SweepRows, py::arg("problem"), py::arg("grid"), py::arg("cases"),
             py::arg("words"));
  module.def("bench", &BenchRows, py::arg("problems"), py::arg("transcriptions"),
             py::arg("solvers"), py::arg("nodes"), py::arg("segments"), py::arg("repeats"),
             py::arg("words"));
  module.def("reproduce", &ReproduceRows, py::arg("paper"));
  module.def("load_library", &LoadLibrary, py::arg("path"));
}
