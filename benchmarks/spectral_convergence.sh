#!/usr/bin/env bash
# Why one pseudospectral interval converges slowly on orbit-raising although its solution is
# smooth.  The objective error of LGR and LGL on one interval of N points (N = 10 to 150)
# against LGR on 2 and 3 uniform intervals of the same total, relative to J* from LGR
# 32 x 10 (checked against Hermite-Simpson on 1000 intervals), with the verification's state
# error.  A spectral method converges like rho^-N, rho set by the distance of the solution's
# nearest singularity from the interval in the complex plane (Trefethen, Approximation
# Theory and Approximation Practice, 2013, ch. 8); the thrust direction of orbit-raising
# swings by 2.8 rad within about 0.15 TU around t = 1.70 = 0.51 tf, so the rate depends on
# whether that swing lies inside an interval (1 and 3 intervals) or at a boundary (2).
# Writes benchmarks/results/spectral_convergence.csv and .md (docs/performance.md).
#
#   benchmarks/spectral_convergence.sh
. "$(dirname "$0")/common.sh"
require_built "$ocplab"
make_work_directory

solve() {  # transcription nodes segments -> JSON file path on stdout
  local file="$work/$1-$2-$3.json"
  "$ocplab" solve orbit-raising --transcription "$1" --nodes "$2" --segments "$3" --json \
      --quiet > "$file" || true
  echo "$file"
}

reference=$(solve lgr 10 32)
check=$(solve hermite-simpson 1000 1)
files=()
for n in 10 20 30 40 50 60 80 100 120 150; do
  files+=("$(solve lgr "$n" 1)" "$(solve lgl "$n" 1)")
done
for n in 10 20 30 40 50 60 80; do
  files+=("$(solve lgr $((n / 2)) 2)")
done
for n in 21 30 39 60 81; do
  files+=("$(solve lgr $((n / 3)) 3)")
done

python3 -B - "$out" "$reference" "$check" "${files[@]}" <<'PY'
import json, sys
sys.path.insert(0, "benchmarks")
from rows_csv import write_csv
out, reference_path, check_path, *paths = sys.argv[1:]
reference = json.load(open(reference_path))
check = json.load(open(check_path))
j_star = reference["objective"]
rows = []
for path in paths:
    d = json.load(open(path))
    rows.append({"transcription": d["transcription"], "segments": d["segments"],
                 "nodes": d["nodes"], "total_nodes": d["segments"] * d["nodes"],
                 "status": d["status"], "iterations": d["iterations"],
                 "objective": d["objective"],
                 "relative_error": abs(d["objective"] - j_star) / abs(j_star),
                 "state_error": d["verification"]["max_relative_state_error"]})
write_csv(f"{out}/spectral_convergence.csv", rows)
with open(f"{out}/spectral_convergence.md", "w") as md:
    md.write("# orbit-raising: one pseudospectral interval against two and three\n\n")
    md.write(f"J* = {j_star:.13f} (LGR 32 x 10); Hermite-Simpson 1000 differs by "
             f"{abs(check['objective'] - j_star) / abs(j_star):.1e} (relative).\n\n")
    md.write("| mesh | points | status | iterations | relative error of J | state error |\n")
    md.write("|---|---|---|---|---|---|\n")
    for r in sorted(rows, key=lambda r: (r["segments"], r["transcription"], r["total_nodes"])):
        md.write(f"| {r['transcription']} {r['segments']} x {r['nodes']} | {r['total_nodes']} | "
                 f"{r['status']} | {r['iterations']} | {r['relative_error']:.2e} | "
                 f"{r['state_error']:.1e} |\n")
print(open(f"{out}/spectral_convergence.md").read())
PY
