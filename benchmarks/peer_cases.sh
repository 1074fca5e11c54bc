#!/usr/bin/env bash
# The nine cases timed against PSOPT (docs/performance.md): our side only, since PSOPT is
# not packaged.  Each case is `ocplab solve ... --json` run REPEATS times (default 5) as a
# whole process; the table gives the median CPU time (user + system, /usr/bin/time), the
# Ipopt iterations, status, objective, the verification error (re-propagated state, relative)
# and the NLP's size and non-zeros, beside the PSOPT figures measured on this machine and
# their ratio to ours (PSOPT figures: docs/performance.md).  Writes
# benchmarks/results/peer_cases.md and .csv.
#
#   benchmarks/peer_cases.sh [REPEATS]
. "$(dirname "$0")/common.sh"
require_built "$ocplab"
[ -x /usr/bin/time ] || { echo "needs /usr/bin/time (Debian package time)" >&2; exit 2; }
repeats=${1:-5}
[[ "$repeats" =~ ^[1-9][0-9]?$ ]] || { echo "error: REPEATS: invalid value '$repeats' (allowed: 1-99)" >&2; exit 2; }
make_work_directory

leo=(leo-altitude --set altitude_km=450 --set f107=250 --set ap=25 --set period_days=1)
# name | PSOPT CPU seconds (low, high; README) | ocplab arguments
cases=(
  "bryson-denham|2.0|2.5|bryson-denham"
  "brachistochrone, lgl 40|1.6|2.2|brachistochrone --transcription lgl --nodes 40"
  "goddard|10.5|10.8|goddard"
  "leo lgl 1 x 40|7.1|7.1|${leo[*]} --transcription lgl --nodes 40"
  "leo lgl 1 x 80|49|49|${leo[*]} --transcription lgl --nodes 80"
  "leo lgl 16 x 8, climb-coast|15.2|15.2|${leo[*]} --transcription lgl --nodes 8 --segments 16 --set guess=climb-coast"
  "leo lgr 32 x 6|27|27|${leo[*]} --transcription lgr --nodes 6 --segments 32"
  "leo trapezoidal 320|59.5|59.5|${leo[*]} --transcription trapezoidal --nodes 320"
  "leo hermite-simpson 160|134|155|${leo[*]} --transcription hermite-simpson --nodes 160"
)

csv="$out/peer_cases.csv"
echo "case,psopt_low_s,psopt_high_s,cpu_median_s,cpu_runs_s,iterations,status,objective,verification_error,variables,constraints,jacobian_nonzeros,hessian_nonzeros" > "$csv"
for entry in "${cases[@]}"; do
  IFS='|' read -r name psopt_low psopt_high arguments <<< "$entry"
  read -r -a argv <<< "$arguments"
  times=()
  for ((r = 0; r < repeats; ++r)); do
    /usr/bin/time -f "%U %S" -o "$work/time" "$ocplab" solve "${argv[@]}" --json > "$work/run.json" || true
    times+=("$(tail -n 1 "$work/time" | awk '{print $1 + $2}')")  # after any exit-status line
  done
  python3 - "$name" "$psopt_low" "$psopt_high" "$work/run.json" "${times[@]}" >> "$csv" <<'PY'
import json, statistics, sys
name, low, high, path, *runs = sys.argv[1:]
d = json.load(open(path))
runs = [float(t) for t in runs]
print(",".join(str(v) for v in [
    f'"{name}"', low, high, f"{statistics.median(runs):.3f}", " ".join(f"{t:.2f}" for t in runs),
    d["iterations"], d["status"], f'{d["objective"]:.10f}',
    f'{d["verification"]["max_relative_state_error"]:.2e}', d["nlp"]["variables"],
    d["nlp"]["constraints"], d["nlp"]["jacobian_nonzeros"], d["nlp"]["hessian_nonzeros"]]))
PY
  echo "$name done" >&2
done

python3 - "$csv" "$repeats" > "$out/peer_cases.md" <<'PY'
import csv, os, platform, statistics, subprocess, sys, datetime
rows = list(csv.DictReader(open(sys.argv[1])))
cpu = open("/proc/cpuinfo").read().split("model name")[1].split("\n")[0].strip(": \t")
print(f"# The PSOPT cases, ocplab's side ({datetime.date.today()}, {os.cpu_count()} cores, {cpu})\n")
print(f"Whole-process CPU time, median of {sys.argv[2]} runs (`benchmarks/peer_cases.sh`). PSOPT: "
      "master with CppAD, Ipopt 3.11.9 + MUMPS, exact Hessian, tolerance 1e-8, measured on "
      "this machine for the same problems and meshes (docs/performance.md).\n")
print("| case | PSOPT (s) | ocplab (s) | PSOPT / ocplab | iterations | status | objective | "
      "verification | NLP variables | Jacobian nnz | Hessian nnz |")
print("|---|---|---|---|---|---|---|---|---|---|---|")
ratios = []
for r in rows:
    low, high, ours = float(r["psopt_low_s"]), float(r["psopt_high_s"]), float(r["cpu_median_s"])
    ratio = (low / ours, high / ours)
    ratios.append(0.5 * (ratio[0] + ratio[1]))
    psopt = f"{low:g}" if low == high else f"{low:g}-{high:g}"
    rtext = f"{ratio[0]:.0f}x" if low == high else f"{ratio[0]:.0f}-{ratio[1]:.0f}x"
    print(f"| {r['case']} | {psopt} | {ours:.3f} | {rtext} | {r['iterations']} | {r['status']} | "
          f"{r['objective']} | {r['verification_error']} | {r['variables']} | "
          f"{r['jacobian_nonzeros']} | {r['hessian_nonzeros']} |")
print(f"\nMedian ratio {statistics.median(ratios):.0f}x, least {min(ratios):.1f}x.")
PY
cat "$out/peer_cases.md"
