#!/usr/bin/env bash
# Convergence study: objective error against the number of nodes for every transcription on
# lq-scalar (smooth), bryson-denham (state constraint: a kink in the control) and
# orbit-raising, plus Bryson-Denham with mesh refinement.  Writes
# benchmarks/results/convergence.csv and, with gnuplot, convergence.png.
. "$(dirname "$0")/common.sh"
require_built "$ocplab"
csv="$out/convergence.csv"
echo "problem,transcription,nodes,segments,nlp_variables,status,objective,abs_error,verification_error,time_s" > "$csv"

run() {  # problem transcription nodes segments [extra options]
  local problem=$1 transcription=$2 nodes=$3 segments=$4
  shift 4
  "$ocplab" solve "$problem" --transcription "$transcription" --nodes "$nodes" \
      --segments "$segments" --tol 1e-10 "$@" --json |
    python3 -c '
import json, sys
d = json.load(sys.stdin)
ref = d["reference"]["absolute_error"] if d["reference"] else float("nan")
print(",".join(str(v) for v in [d["problem"], d["transcription"], d["nodes"], d["segments"],
      d["nlp"]["variables"], d["status"], d["objective"], ref,
      d["verification"]["max_relative_state_error"], d["time_s"]["total"]]))' >> "$csv" || true
}

for problem in lq-scalar bryson-denham orbit-raising; do
  for n in 10 20 40 80 160 320; do
    run "$problem" trapezoidal "$n" 1
    run "$problem" hermite-simpson "$n" 1
    run "$problem" multiple-shooting "$n" 1
  done
  for n in 4 6 8 12 16 24 32; do
    run "$problem" lgl "$n" 1
    run "$problem" lgr "$n" 1
  done
done
for tol in 1e-5 1e-6 1e-7; do
  run bryson-denham hermite-simpson 10 1 --mesh-tol "$tol"
done
echo "wrote $csv ($(($(wc -l < "$csv") - 1)) solves)"

command -v gnuplot > /dev/null || exit 0
gnuplot <<GNUPLOT
set terminal pngcairo size 1500,450
set output "$out/convergence.png"
set datafile separator ","
set logscale xy
set format y "%.0e"
set xlabel "NLP variables"
set ylabel "|J - J*|"
set key bottom left
set multiplot layout 1,3
do for [p in "lq-scalar bryson-denham orbit-raising"] {
  set title p
  plot for [t in "trapezoidal hermite-simpson multiple-shooting lgl lgr"] \
    "$csv" using (strcol(1) eq p && strcol(2) eq t && \$8 > 0 ? \$5 : 1/0):8 \
    with linespoints title t
}
unset multiplot
GNUPLOT
echo "wrote $out/convergence.png"
