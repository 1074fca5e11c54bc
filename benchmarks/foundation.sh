#!/usr/bin/env bash
# Foundation benchmark: Bryson-Denham with Hermite-Simpson at 100 and 1000 intervals, time by
# phase, median of 7 runs; the same with trapezoidal.  Writes benchmarks/results/foundation.md.
. "$(dirname "$0")/common.sh"
require_built "$ocplab"
{
  echo "# Foundation benchmark ($(date -u +%Y-%m-%d), $(nproc) cores)"
  echo
  for transcription in hermite-simpson trapezoidal; do
    "$ocplab" bench bryson-denham --transcription "$transcription" --nodes 100,1000 --repeat 7
    echo
  done
} | tee benchmarks/results/foundation.md
