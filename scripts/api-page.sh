#!/usr/bin/env bash
# Writes docs/api.md, the page of the public API, from an install prefix: every installed
# header (the public ones; cmake/ocplab_targets.cmake keeps the internal ones out) with the
# first sentence of its header comment.  The install test (tests/install/check_examples.cmake)
# compares the page with this script's output, so that the page lists exactly what is
# installed.
#
#   cmake --install build --prefix /tmp/prefix && scripts/api-page.sh /tmp/prefix > docs/api.md
set -euo pipefail
include="$1/include/ocplab"
[ -d "$include" ] || { echo "api-page.sh: no $include" >&2; exit 2; }
cat <<'HEADER'
# The public API

The headers `cmake --install` puts under `include/ocplab/` are ocplab's public API: a program
includes them as `#include <ocplab/FOLDER/FILE.h>` and links the target of their folder
(`ocplab::core`, `ocplab::transcriptions`, `ocplab::solvers`, `ocplab::problems`,
`ocplab::solve`, `ocplab::runs`, `ocplab::bench`, `ocplab::cli`, or `ocplab::ocplab` for all of
them but the command line). The library's own pieces stay in the source tree and are not
installed. This page is written by `scripts/api-page.sh` from an install; the install test
fails when it is out of date. Most programs need only `solve/solve.h` (Solve, SolveOptions,
SolveResult), the model concepts of `core/model.h` and, for several phases,
`core/multiphase_problem.h`; see docs/writing-a-problem.md.
HEADER
folder=""
for header in $(cd "$include" && find . -name '*.h' | sed 's|^\./||' | LC_ALL=C sort); do
  here=$(dirname "$header")
  if [ "$here" != "$folder" ]; then
    folder=$here
    printf '\n## %s\n\n' "$folder"
  fi
  # The header comment's first sentence: its leading // lines up to the first '.' or ':'.
  summary=$(sed -n '/^\/\//!q; s|^// \{0,1\}||p' "$include/$header" | tr '\n' ' ' |
            perl -ne 's/ +/ /g; print /^(.*?[.:])(?: |$)/ ? $1 : $_' | sed -E 's/[ :]+$//')
  printf -- '- `%s`: %s\n' "$header" "$summary"
done
