# What the benchmark scripts share, sourced first by each (`. "$(dirname "$0")/common.sh"`):
# strict mode, the repository root as the working directory, the program and the results
# folder most of them use, the check that what a script runs has been built and a scratch
# folder.
set -euo pipefail
cd "$(dirname "$0")/.."
ocplab=build/app/ocplab
out=benchmarks/results
mkdir -p "$out"

# Exits 2, asking for a build, unless every PATH given exists (a program: is executable).
require_built() {
  local path
  for path in "$@"; do
    [ -x "$path" ] || { echo "build first: scripts/test.sh" >&2; exit 2; }
  done
}

# Sets work to a new temporary folder, removed when the script exits.
make_work_directory() {
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
}
