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
  [examples]="core problems transcriptions solvers solve runs benchmarks app examples"
)
status=0
for layer in "${!allowed[@]}"; do
  [ -d "$layer" ] || continue
  while IFS= read -r line; do
    target=$(sed -E 's/.*#include ["<]ocplab\/([^/">]+)\/.*/\1/' <<< "$line")
    if [[ " ${allowed[$layer]} " != *" $target "* ]]; then
      echo "layering violation: $line  ($layer may include: ${allowed[$layer]})"
      status=1
    fi
  done < <(grep -rnE '#include ["<]ocplab/[^/">]+/' "$layer" --include='*.h' --include='*.cc')
  # Every project include names its folder through ocplab/.
  if grep -rnE '#include "(core|problems|transcriptions|solvers|solve|runs|benchmarks|papers|app)/' \
       "$layer" --include='*.h' --include='*.cc'; then
    echo "layering violation: the includes above do not start with ocplab/"
    status=1
  fi
done
[ $status -eq 0 ] && echo "layering: core <- {problems, transcriptions, solvers} <- solve <-" \
                          "runs <- benchmarks <- {papers, app} respected"
exit $status
