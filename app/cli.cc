#include "ocplab/app/cli.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>

#include "ocplab/app/multiphase_command.h"
#include "ocplab/app/reproduce_command.h"
#include "ocplab/app/validate_command.h"
#include "ocplab/benchmarks/bench_matrix.h"
#include "ocplab/core/error.h"
#include "ocplab/problems/validation/validation_problems.h"
#include "ocplab/solve/solve.h"
#include "ocplab/solve/solve_report.h"
#include "ocplab/solvers/registry.h"
#include "ocplab/transcriptions/registry.h"

namespace ocplab {
namespace cli {
namespace {

void PrintList(const CliCatalogue& catalogue, std::ostream& out) {
  out << "problems:\n";
  for (const auto& entry : catalogue.problems.entries()) {
    out << "  " << entry.name << "  -  " << entry.description << "\n";
    for (const auto& spec : entry.parameters) {
      out << "      " << spec.name << " = "
          << (spec.is_choice() ? spec.default_choice : FormatNumber(spec.default_value)) << "  ("
          << spec.AllowedText() << ")  " << spec.description << "\n";
    }
    if (entry.multiphase()) PrintPhases(entry, out);
  }
  out << "transcriptions:\n";
  for (const auto& transcription : transcriptions::AllTranscriptions()) {
    out << "  " << transcription->name() << "  -  " << transcription->description() << "\n";
  }
  out << "solvers:\n";
  for (const auto& name : solvers::SolverNames()) out << "  " << name << "\n";
}

void CheckNodes(int nodes) {
  if (nodes < 1 || nodes > 100000) {
    throw InvalidInput("--nodes", std::to_string(nodes), "an integer in [1, 100000]");
  }
}

/// `ocplab solve`'s names and numbers, before they become a problem and SolveOptions.
struct SolveCommand {
  std::string problem;
  std::vector<std::string> assignments;  ///< "name=value" parameter settings.
  std::string transcription = "hermite-simpson";
  int nodes = 100;
  int segments = 1;
  std::string solver = "ipopt";
  std::string warm_start;
};

int RunSolve(const CliCatalogue& catalogue, const SolveCommand& command, SolveOptions options,
             bool json, const std::string& out_directory, std::ostream& out) {
  const ProblemEntry& entry = catalogue.problems.Find(command.problem);
  if (entry.multiphase()) {
    return RunSolveMultiPhase(entry,
                              {command.assignments, command.transcription, command.nodes,
                               command.segments, command.solver, command.warm_start},
                              std::move(options), json, out_directory, out);
  }
  std::shared_ptr<const Problem> problem = entry.Make(command.assignments);
  options.transcription = transcriptions::MakeTranscription(command.transcription);
  options.nodes = command.nodes;
  options.segments = command.segments;
  options.solver = solvers::MakeSolver(command.solver);
  if (!command.warm_start.empty() && command.warm_start != "ceres") {
    throw InvalidInput("--warm-start", command.warm_start, "ceres (or omit)");
  }
  options.feasibility_warm_start = command.warm_start == "ceres";
  const SolveResult outcome = Solve(std::move(problem), options);
  if (!out_directory.empty()) WriteOutputs(outcome, out_directory);
  if (json) {
    out << ToJson(outcome).dump(2) << "\n";
  } else {
    PrintSummary(outcome, out);
  }
  return solvers::IsSuccess(outcome.status()) ? kExitSuccess : kExitSolverFailure;
}

}  // namespace
}  // namespace cli

CliCatalogue DefaultCatalogue(const ProblemRegistry& extra) {
  CliCatalogue catalogue;
  catalogue.problems = problems::ValidationProblems();
  catalogue.problems.Add(RegisteredProblems());
  catalogue.problems.Add(extra);
  return catalogue;
}

int RunCli(int argc, char** argv, const ProblemRegistry& extra_problems) {
  return RunCli(argc, argv, DefaultCatalogue(extra_problems));
}

int RunCli(int argc, char** argv, const CliCatalogue& catalogue) {
  return RunCli(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr, catalogue);
}

int RunCli(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err,
           const CliCatalogue& catalogue) {
  using namespace cli;
  CLI::App cli{"ocplab: optimal-control problems, transcriptions and NLP solvers"};
  cli.require_subcommand(1);
  cli.add_subcommand("list", "list problems (with parameters), transcriptions and solvers");

  CLI::App* solve = cli.add_subcommand("solve", "transcribe and solve a problem");
  SolveCommand request;
  SolveOptions solve_options;
  std::string hessian = "exact";
  bool json = false;
  std::string out_directory;
  solve->add_option("problem", request.problem, "problem name (see `ocplab list`)")->required();
  solve->add_option("--transcription", request.transcription,
                    "transcription name (a multi-phase problem: one, or one per phase "
                    "separated by ',')")
      ->capture_default_str();
  solve->add_option("--nodes", request.nodes,
                    "intervals (trapezoidal, hermite-simpson, multiple-shooting) or nodes per "
                    "interval (lgl, lgr)")
      ->capture_default_str();
  solve->add_option("--segments", request.segments, "intervals of lgl and lgr")
      ->capture_default_str();
  solve->add_option("--solver", request.solver, "NLP solver name")->capture_default_str();
  solve->add_option("--tol", solve_options.solver_options.tolerance, "optimality tolerance")
      ->capture_default_str();
  solve->add_option("--max-iter", solve_options.solver_options.max_iterations, "iteration limit")
      ->capture_default_str();
  solve->add_option("--max-seconds", solve_options.solver_options.max_seconds, "time limit of the solve")
      ->capture_default_str();
  solve->add_option("--set", request.assignments, "problem parameter NAME=VALUE (repeatable)");
  solve->add_option("--hessian", hessian, "exact or limited-memory (quasi-Newton)")
      ->capture_default_str();
  solve->add_option("--verbose", solve_options.solver_options.verbosity, "solver output level, 0 to 12")
      ->capture_default_str();
  solve->add_option("--warm-start", request.warm_start,
                    "ceres: start the solver at a feasible point found by Ceres");
  solve->add_flag("--json", json, "print one JSON object instead of the summary");
  solve->add_option("--out", out_directory, "write trajectory.csv and solution.json here");
  MeshRefinementOptions refinement;
  CLI::Option* mesh_tol = solve->add_option(
      "--mesh-tol", refinement.tolerance,
      "refine the mesh until the estimated relative error is below this (default off)");
  CLI::Option* mesh_iterations =
      solve->add_option("--mesh-iterations", refinement.max_iterations,
                        "most mesh refinements with --mesh-tol")
          ->capture_default_str();

  CLI::App* validate =
      cli.add_subcommand("validate", "solve every problem with a known optimum, beside it");
  ValidateRequest check;
  validate->add_option("--transcription", check.transcription, "transcription name")
      ->capture_default_str();
  validate->add_option("--nodes", check.nodes, "mesh intervals (local methods)")
      ->capture_default_str();
  validate->add_option("--solver", check.solver, "NLP solver name")->capture_default_str();
  validate->add_flag("--json", check.json, "print one JSON object instead of the table");
  validate->add_option("--out", check.out_directory, "write each solution and the table here");

  CLI::App* bench = cli.add_subcommand(
      "bench", "compare problems x transcriptions x solvers x mesh sizes: median times, errors");
  bench::BenchRequest timing;
  std::string bench_problem;
  std::string bench_hessian = "exact";
  bench->add_option("problem", bench_problem, "one problem (or use --problems)");
  bench->add_option("--problems", timing.problems, "problem names, e.g. lq-scalar,bryson-denham")
      ->delimiter(',');
  bench->add_option("--transcriptions,--transcription", timing.transcriptions,
                    "transcription specifications, e.g. hermite-simpson,multiple-shooting:"
                    "stepper=rkf78:substeps=2")
      ->delimiter(',')
      ->capture_default_str();
  bench->add_option("--solvers,--solver", timing.solvers, "solver names, e.g. ipopt,nlopt-slsqp")
      ->delimiter(',')
      ->capture_default_str();
  bench->add_option("--nodes", timing.nodes, "mesh sizes, e.g. 100,1000")
      ->delimiter(',')
      ->capture_default_str();
  bench->add_option("--segments", timing.segments, "intervals of lgl and lgr")
      ->capture_default_str();
  bench->add_option("--repeat", timing.repeats, "timed runs per cell")->capture_default_str();
  bench->add_option("--set", timing.assignments, "problem parameter NAME=VALUE (every problem)");
  bench->add_option("--tol", timing.options.tolerance, "optimality tolerance")
      ->capture_default_str();
  bench->add_option("--max-iter", timing.options.max_iterations, "iteration limit")
      ->capture_default_str();
  bench->add_option("--max-seconds", timing.options.max_seconds, "time limit per solve")
      ->capture_default_str();
  bench->add_option("--hessian", bench_hessian, "exact or limited-memory (quasi-Newton)")
      ->capture_default_str();
  bench->add_option("--warm-start", timing.warm_start,
                    "ceres: start every solver at a feasible point found by Ceres");
  bench->add_option("--out", timing.out_directory,
                    "write results.csv, results.json, report.md and the plots here");
  bench->add_flag("--json", timing.json, "print the results JSON instead of the report");

  CLI::App* reproduce =
      cli.add_subcommand("reproduce", "reproduce a paper's tables (or all papers) beside ours");
  ReproduceRequest paper;
  std::string papers;
  for (const auto& entry : catalogue.papers) papers += entry.name + ", ";
  reproduce->add_option("paper", paper.paper, papers + "or all")->required();
  reproduce->add_flag("--json", paper.json, "print JSON instead of the tables");
  reproduce->add_option("--out", paper.out_directory, "write tables (CSV, Markdown) and figures");

  std::string allowed;
  bool known = false;
  for (const CLI::App* command : cli.get_subcommands({})) {
    allowed += (allowed.empty() ? "" : ", ") + command->get_name();
    known = known || (!arguments.empty() && arguments.front() == command->get_name());
  }
  if (!arguments.empty() && !arguments.front().starts_with("-") && !known) {
    err << "error: " << InvalidInput("command", arguments.front(), "one of: " + allowed).what()
        << "\n";
    return kExitBadInput;
  }
  // CLI11 parses a vector in reverse order.
  std::vector<std::string> reversed(arguments.rbegin(), arguments.rend());
  try {
    cli.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << cli.help();
    return kExitSuccess;
  } catch (const CLI::ParseError& e) {
    err << "error: " << e.what() << "\n";
    return kExitBadInput;
  }

  try {
    if (cli.got_subcommand("list")) {
      PrintList(catalogue, out);
      return kExitSuccess;
    }
    if (cli.got_subcommand("bench")) {
      if (!bench_problem.empty()) timing.problems.insert(timing.problems.begin(), bench_problem);
      if (bench_hessian != "exact" && bench_hessian != "limited-memory") {
        throw InvalidInput("--hessian", bench_hessian, "one of: exact, limited-memory");
      }
      timing.options.exact_hessian = bench_hessian == "exact";
      return bench::RunBench(catalogue.problems, timing, out, err);
    }
    if (cli.got_subcommand("reproduce")) return RunReproduce(catalogue.papers, paper, out, err);
    if (cli.got_subcommand("validate")) {
      CheckNodes(check.nodes);
      return RunValidate(catalogue.problems, check, out);
    }
    CheckNodes(request.nodes);
    if (request.segments < 1 || request.segments > 10000) {
      throw InvalidInput("--segments", std::to_string(request.segments), "an integer in [1, 10000]");
    }
    if (hessian != "exact" && hessian != "limited-memory") {
      throw InvalidInput("--hessian", hessian, "one of: exact, limited-memory");
    }
    solve_options.solver_options.exact_hessian = hessian == "exact";
    if (mesh_tol->count() > 0 || mesh_iterations->count() > 0) {
      refinement.Validate();
      solve_options.refinement = refinement;
    }
    return RunSolve(catalogue, request, solve_options, json, out_directory, out);
  } catch (const InvalidInput& e) {
    err << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "error: " << e.what() << "\n";
    return kExitSolverFailure;
  }
}

}  // namespace ocplab
