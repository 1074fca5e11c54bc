// The `ocplab` command line as a library call: `list`, `solve`, `validate`, `bench` and
// `reproduce` over a catalogue of problems and papers.  A researcher's program gets all of
// it for their own problems with
//
//   int main(int argc, char** argv) {
//     ocplab::ProblemRegistry mine;
//     mine.Add<Lander>("lander", "free-final-time bang-bang lander");
//     return ocplab::RunCli(argc, argv, mine);
//   }
//
// Exit codes: 0 success, 1 solver failure (reported as a status), 2 bad input.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "ocplab/benchmarks/paper_reproduction.h"
#include "ocplab/core/problem_registry.h"

namespace ocplab {

inline constexpr int kExitSuccess = 0;
inline constexpr int kExitSolverFailure = 1;
inline constexpr int kExitBadInput = 2;

/// What a program's command line offers.
struct CliCatalogue {
  ProblemRegistry problems;
  std::vector<bench::PaperEntry> papers;  ///< For `reproduce`; empty: none.
};

/// The validation problems (ocplab/problems/validation/validation_problems.h), then those
/// registered with RegisterProblem, then `extra`; no papers.  Throws InvalidInput when a
/// name is given twice.
CliCatalogue DefaultCatalogue(const ProblemRegistry& extra = {});

/// Runs the command in `arguments` (without the program name) over `catalogue`; writes
/// results to `out` and one-line errors to `err`.
int RunCli(const std::vector<std::string>& arguments, std::ostream& out, std::ostream& err,
           const CliCatalogue& catalogue);

/// main()'s form over DefaultCatalogue(extra_problems), on std::cout and std::cerr.
int RunCli(int argc, char** argv, const ProblemRegistry& extra_problems = {});
/// main()'s form over `catalogue`.
int RunCli(int argc, char** argv, const CliCatalogue& catalogue);

}  // namespace ocplab
