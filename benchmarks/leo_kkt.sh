#!/usr/bin/env bash
# The LEO cycle (450 km, solar max; LGR and LGL, 1.03 and 10.34 days, the reproduction's
# meshes): Ipopt's time per iteration beside one MUMPS factorisation of the KKT matrix at the
# solution, medians of 5 runs (papers/leo_kkt_benchmark.cc).  Writes
# benchmarks/results/leo_kkt.md.
. "$(dirname "$0")/common.sh"
program=build/papers/leo_kkt_benchmark
require_built "$program"
{
  echo "# LEO cycle: Ipopt iteration against one KKT factorisation ($(date -u +%Y-%m-%d), $(nproc) cores)"
  echo
  "$program" 5
} | tee benchmarks/results/leo_kkt.md
