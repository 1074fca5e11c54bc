#!/usr/bin/env bash
# The folders are the architecture: each layer may include only the project folders listed
# for it (every project include is written "ocplab/<folder>/...").  Prints every violating
# include and fails if there is one.
#
#   floor 7  python/                       the Python module
#   floor 6  app/                          the command line only (and the program)
#   floor 5  benchmarks/, papers/          bench matrix, reproduction rows; the four papers
#   floor 4  runs/                         many solves at once: sweeps, workers, MPI, journal
#   floor 3  solve/                        Solve(problem, options), refinement, reports
#   floor 2  problems/, transcriptions/, solvers/
#   floor 1  core/
#
# The tests and the examples are held to the same rules (below, after the library's).
set -uo pipefail
cd "$(dirname "$0")/.."
declare -A allowed=(
  [core]="core"
  [problems]="core problems"
  [transcriptions]="core transcriptions"
  [solvers]="core solvers"
  [solve]="core transcriptions solvers solve"
  [runs]="core transcriptions solvers solve runs"
  [benchmarks]="core transcriptions solvers solve runs benchmarks"
  [papers]="core problems transcriptions solvers solve runs benchmarks papers"
  # papers for main.cc, the `ocplab` program; the ocplab::cli library does not link them.
  [app]="core problems transcriptions solvers solve runs benchmarks papers app"
  # The Python module (python/module.cc) binds the library, not the command line.
  [python]="core problems transcriptions solvers solve runs benchmarks papers"
)
library="core problems transcriptions solvers solve runs benchmarks papers"
# The tests, by the folder they test (tests/<folder>/...):
#  - a test of a library folder (floors 1 to 5) may include the library, every floor of it
#    and no more: the STYLE's checks of a transcription's order or of a problem's optimum
#    solve a problem with a solver, so a test reaches across its own floor by design, and
#    the test executables link every library (tests/CMakeLists.txt).  It may not include
#    app/: the command line is a client of the library like any other, and a case that
#    drives it belongs with the app tests in tests/app;
#  - a test of app/ may include what app/ may;
#  - the models that must not compile (tests/compile_failures) and the Python tests'
#    out-of-tree problem (tests/python) are a researcher's problems: core only, as
#    problems/ is held to it;
#  - tests/support serves them all: a test may include a support header only when it may
#    include every folder the header reaches (through other support headers too), so that
#    a test of solve/ cannot drive the command line through tests/support/cli_run.h.
declare -A test_allowed=(
  [core]="$library" [problems]="$library" [transcriptions]="$library" [solvers]="$library"
  [solve]="$library" [runs]="$library" [benchmarks]="$library" [papers]="$library"
  [app]="${allowed[app]}"
  [compile_failures]="core"
  [python]="core"
)
# The examples are a researcher's programs, built against the installed package: they may
# include the headers of ocplab::ocplab (core, transcriptions, solvers, problems, solve, runs
# and benchmarks, the library's targets; not papers, which a project that adds ocplab with
# add_subdirectory does not have) and their own.  The command-line example (examples/main.cc,
# linked to ocplab::cli) may include ocplab/app/cli.h, the entry point RunCli, and no other
# header of app/: the rest of app/ is the command line's inside.
examples_allowed="core problems transcriptions solvers solve runs benchmarks"
examples_cli="examples/main.cc"

status=0
violation() {
  echo "layering violation: $*"
  status=1
}

# The project folders a file's includes name ("core", "app", ...), one per line.
folders_of() {
  grep -hoE '#include ["<]ocplab/[^/">]+/' "$@" | sed -E 's/.*ocplab\/([^/">]+)\/$/\1/'
}

# The folder an include line names, in $named: "core" for '... #include "ocplab/core/x.h"'.
include_pattern='#include ["<]ocplab/([^/">]+)/'
name_folder() {
  named=""
  if [[ $1 =~ $include_pattern ]]; then named=${BASH_REMATCH[1]}; fi
}

# Every project include names its folder through ocplab/.
check_prefixed() {
  if grep -rnE '#include "(core|problems|transcriptions|solvers|solve|runs|benchmarks|papers|app)/' \
       "$@" --include='*.h' --include='*.cc'; then
    violation "the includes above do not start with ocplab/"
  fi
}

# check_includes WHERE ALLOWED: every ocplab/<folder>/ include under WHERE names one of ALLOWED.
check_includes() {
  local where=$1 allowed_here=$2 line
  while IFS= read -r line; do
    name_folder "$line"
    if [[ " $allowed_here " != *" $named "* ]]; then
      violation "$line  ($where may include: $allowed_here)"
    fi
  done < <(grep -rnE '#include ["<]ocplab/[^/">]+/' "$where" --include='*.h' --include='*.cc')
}

# The library.
for layer in "${!allowed[@]}"; do
  [ -d "$layer" ] || continue
  check_includes "$layer" "${allowed[$layer]}"
  check_prefixed "$layer"
done

# The folders each support header reaches, through the support headers it includes.
declare -A support_reach=()
reach_of() {  # reach_of tests/support/NAME.h: sets support_reach[NAME.h]
  local header=$1 name reached included
  name=$(basename "$header")
  [ -n "${support_reach[$name]+set}" ] && return
  support_reach[$name]=""  # a cycle of support headers ends here
  reached=$(folders_of "$header" | sort -u | tr '\n' ' ')
  for included in $(grep -hoE '#include "tests/support/[^"]+"' "$header" |
                    sed -E 's/.*tests\/support\/([^"]+)"/\1/'); do
    reach_of "tests/support/$included"
    reached+=" ${support_reach[$included]}"
  done
  support_reach[$name]=$(tr ' ' '\n' <<< "$reached" | sed '/^$/d' | sort -u | tr '\n' ' ')
}
for header in tests/support/*.h; do reach_of "$header"; done

# The tests.
for folder in tests/*/; do
  folder=${folder%/}
  layer=${folder#tests/}
  [ "$layer" = support ] && continue
  files=$(find "$folder" -name '*.h' -o -name '*.cc')
  [ -n "$files" ] || continue  # tests/install: no C++
  if [ -z "${test_allowed[$layer]+set}" ]; then
    violation "$folder: no rule for it (scripts/check-layering.sh, test_allowed)"
    continue
  fi
  check_includes "$folder" "${test_allowed[$layer]}"
  while IFS= read -r line; do
    header=""
    [[ $line =~ \#include\ \"tests/support/([^\"]+)\" ]] && header=${BASH_REMATCH[1]}
    if [ -z "${support_reach[$header]+set}" ]; then
      violation "$line  (no such support header)"
      continue
    fi
    for target in ${support_reach[$header]}; do
      if [[ " ${test_allowed[$layer]} " != *" $target "* ]]; then
        violation "$line  (tests/support/$header reaches $target/; $folder may include:" \
                  "${test_allowed[$layer]})"
      fi
    done
  done < <(grep -rnE '#include "tests/support/' "$folder" --include='*.h' --include='*.cc')
done
check_prefixed tests

# The examples.
while IFS= read -r line; do
  file=${line%%:*}
  name_folder "$line"
  if [[ " $examples_allowed " == *" $named "* ]]; then continue; fi
  if [ "$file" = "$examples_cli" ] && [[ "$line" =~ \#include\ [\"\<]ocplab/app/cli\.h[\"\>] ]]; then
    continue
  fi
  violation "$line  (an example may include: $examples_allowed; $examples_cli also" \
            "ocplab/app/cli.h)"
done < <(grep -rnE '#include ["<]ocplab/[^/">]+/' examples --include='*.h' --include='*.cc')
check_prefixed examples

[ $status -eq 0 ] && echo "layering: core <- {problems, transcriptions, solvers} <- solve <-" \
                          "runs <- benchmarks <- {papers, app} respected, by the tests and the" \
                          "examples too"
exit $status
