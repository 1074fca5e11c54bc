// The command line of the `ocplab` program (app/main.cc): the validation problems and the
// papers' problems and reproductions.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "ocplab/app/cli.h"
#include "ocplab/papers/paper_problems.h"
#include "ocplab/papers/paper_registry.h"

namespace ocplab::test {

inline CliCatalogue ProgramCatalogue() {
  CliCatalogue catalogue = DefaultCatalogue(papers::PaperProblems());
  catalogue.papers = papers::Papers();
  return catalogue;
}

/// `ocplab ARGUMENTS...` as the program runs it.
inline int RunProgram(const std::vector<std::string>& arguments, std::ostream& out,
                      std::ostream& err) {
  return RunCli(arguments, out, err, ProgramCatalogue());
}

}  // namespace ocplab::test
