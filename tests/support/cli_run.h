// `ocplab ARGUMENTS...` run in-process (tests/support/program_cli.h) with its exit code and
// both streams captured, and the check of the one-line bad-input form.
#pragma once

#include <catch2/catch.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "ocplab/app/cli.h"
#include "tests/support/program_cli.h"

namespace ocplab::test {

struct CliRun {
  int code;
  std::string out;
  std::string err;
};

inline CliRun Cli(const std::vector<std::string>& arguments) {
  std::ostringstream out, err;
  const int code = RunProgram(arguments, out, err);
  return {code, out.str(), err.str()};
}

/// Exit 2, nothing on stdout, one line on stderr ("error: FIELD: invalid value ...") that
/// names every given word.
inline void RequireOneLineError(const CliRun& run, const std::vector<std::string>& words) {
  CHECK(run.code == kExitBadInput);
  CHECK(run.out.empty());
  REQUIRE(!run.err.empty());
  INFO(run.err);
  CHECK(run.err.rfind("error: ", 0) == 0);
  CHECK(run.err.find("invalid value '") != std::string::npos);
  CHECK(run.err.find('\n') == run.err.size() - 1);
  for (const auto& word : words) {
    INFO(word);
    CHECK(run.err.find(word) != std::string::npos);
  }
}

}  // namespace ocplab::test
