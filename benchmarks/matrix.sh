#!/usr/bin/env bash
# Comparison matrix: the validation problems with a known optimum across every transcription
# and solver at two mesh sizes, median of 3 timed runs after a warm-up (`ocplab bench`).  Pairs a
# solver cannot take (NLopt MMA: no equalities; Ceres: no least-squares objective) are listed
# as refused.  Writes benchmarks/results/matrix/ (report.md with machine, compiler and library
# versions, results.csv, results.json, error-versus-time plots, performance profile).
# Usage: benchmarks/matrix.sh [extra `ocplab bench` options, e.g. --repeat 7]
. "$(dirname "$0")/common.sh"
require_built "$ocplab"
out=benchmarks/results/matrix
rm -rf "$out"
status=0
start=$(date +%s)
"$ocplab" bench \
  --problems lq-scalar,bryson-denham,brachistochrone,orbit-raising,goddard \
  --transcriptions trapezoidal,hermite-simpson,lgl,lgr,multiple-shooting,multiple-shooting:stepper=rkf78:substeps=2:control=linear \
  --solvers ipopt,nlopt-slsqp,nlopt-auglag,nlopt-mma,ceres \
  --nodes 10,20 --repeat 3 --max-seconds 10 --out "$out" "$@" > /dev/null || status=$?
# The derivative-free COBYLA takes seconds where the others take milliseconds: the smaller
# mesh only, one timed run, 5 s at most per run.
"$ocplab" bench \
  --problems lq-scalar,bryson-denham,brachistochrone,orbit-raising,goddard \
  --transcriptions trapezoidal,hermite-simpson,lgl,lgr,multiple-shooting \
  --solvers nlopt-cobyla --nodes 10 --repeat 1 --max-seconds 5 --out "$out/cobyla" \
  > /dev/null || status=$?
seconds=$(( $(date +%s) - start ))
{
  echo "# Solver and transcription matrix ($(date -u +%Y-%m-%d))"
  echo
  echo "Command: \`benchmarks/matrix.sh\` ($seconds s wall time; exit status $status: 1 when a"
  echo "run that was not refused failed).  Load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "on $(nproc) cores; the machine was shared, so absolute times are noisy and the ratios"
  echo "between solvers of one instance are the more reliable figures."
  echo
  echo "Libraries (Debian packages):"
  echo
  dpkg-query -W -f='- ${Package} ${Version}\n' coinor-libipopt-dev libmumps-dev libceres-dev \
    libnlopt-dev libboost-dev libeigen3-dev gnuplot-nox g++ cmake 2>/dev/null || true
  echo
  sed '1d' "$out/report.md"
  echo
  echo "## Derivative-free: nlopt-cobyla (10 intervals, one timed run, 5 s limit)"
  sed '1d' "$out/cobyla/report.md" | sed 's/^## /### /'
} > "$out/report.tmp"
mv "$out/report.tmp" "$out/report.md"
echo "wrote $out/report.md (exit status $status)"
