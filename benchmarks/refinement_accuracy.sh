#!/usr/bin/env bash
# What mesh refinement (`--mesh-tol 1e-7`, LGR) reaches from a coarse mesh on problems whose
# controls have kinks or switches: the relative error of J against its reference, the number
# of meshes solved, the kept mesh and the verdict.  References: Bryson-Denham J = 4/(9 l)
# (Bryson and Ho, 1975); orbit-raising r(tf) = 1.5252777006482 (LGR 32 x 10, which
# Hermite-Simpson on 1000 intervals matches to 3.7e-13); goddard h(tf) = 1.0128369283
# (Hermite-Simpson refined to 718 intervals; COPS 3.0 gives 1.01283 on its own mesh).
# The estimate is solve/mesh_refinement.h; docs/performance.md, "Mesh refinement that sees
# the junctions", explains the rows.  Writes benchmarks/results/refinement_accuracy.csv, .md.
#
#   benchmarks/refinement_accuracy.sh
. "$(dirname "$0")/common.sh"
require_built "$ocplab"
make_work_directory

cases=(
  "bryson-denham|4|1|100|--set l=0.1111111111111111"
  "bryson-denham|4|4|5|--set l=0.1111111111111111"
  "bryson-denham|4.444444444444444|1|100|--set l=0.1"
  "bryson-denham|4.444444444444444|4|5|--set l=0.1"
  "orbit-raising|-1.5252777006482|4|5|"
  "goddard|-1.0128369283|4|10|--mesh-iterations 16"
)
files=()
for entry in "${cases[@]}"; do
  IFS='|' read -r problem reference segments nodes extra <<< "$entry"
  file="$work/${#files[@]}.json"
  # shellcheck disable=SC2086  # $extra holds whole options
  "$ocplab" solve "$problem" --transcription lgr --segments "$segments" --nodes "$nodes" \
      --mesh-tol 1e-7 --json --quiet $extra > "$file" || true
  files+=("$file|$problem|$reference|$segments x $nodes ${extra}")
done

python3 -B - "$out" "${files[@]}" <<'PY'
import json, sys
sys.path.insert(0, "benchmarks")
from rows_csv import write_csv
out, *entries = sys.argv[1:]
rows = []
for entry in entries:
    path, problem, reference, mesh = entry.split("|")
    d = json.load(open(path))
    reference = float(reference)
    history = d["mesh_history"]
    rows.append({"problem": problem, "first_mesh": mesh.strip(),
                 "first_error": abs(history[0]["objective"] - reference) / abs(reference),
                 "error": abs(d["objective"] - reference) / abs(reference),
                 "meshes": len(history), "kept": d["mesh"]["kept_iteration"],
                 "intervals": d["mesh"]["intervals"], "nodes": d["mesh"]["nodes"],
                 "verified": d["verdict"]["verified"],
                 "state_error": d["verification"]["max_relative_state_error"]})
write_csv(f"{out}/refinement_accuracy.csv", rows)
with open(f"{out}/refinement_accuracy.md", "w") as md:
    md.write("# LGR with --mesh-tol 1e-7 from a coarse mesh\n\n")
    md.write("| problem | first mesh | J error there | J error refined | meshes (kept) | "
             "intervals, nodes | verified (state error) |\n|---|---|---|---|---|---|---|\n")
    for r in rows:
        md.write(f"| {r['problem']} | {r['first_mesh']} | {r['first_error']:.1e} | "
                 f"{r['error']:.1e} | {r['meshes']} ({r['kept']}) | {r['intervals']}, "
                 f"{r['nodes']} | {'yes' if r['verified'] else 'no'} "
                 f"({r['state_error']:.1e}) |\n")
print(open(f"{out}/refinement_accuracy.md").read())
PY
