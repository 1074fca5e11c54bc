#!/usr/bin/env bash
# Formation-keeping impulse problem: median wall time per solve of the analytic root and of the
# solvers on the same NLP (ipopt, nlopt-slsqp, ceres in least-squares mode, nlopt-auglag), from
# `ocplab reproduce formation-keeping --json`, and how far each lands from the analytic root.
# Writes benchmarks/results/formation_impulse.md.
. "$(dirname "$0")/common.sh"
require_built "$ocplab"
"$ocplab" reproduce formation-keeping --json 2>/dev/null | python3 -c '
import json, sys, datetime, os
d = json.load(sys.stdin)
print("# Formation-keeping impulse benchmark (%s, %d cores)" % (datetime.date.today(), os.cpu_count()))
print()
print("| method | solves | median per solve (s) | ratio to analytic |")
print("|---|---|---|---|")
for t in d["timing"]:
    print("| %s | %d | %.3g | %.3g |" % (t["method"], t["solves"], t["median_s"], t["ratio_to_analytic"]))
print()
print("Largest |dv - dv_analytic| / |dv_analytic| over the five Table 2 weight pairs:")
print()
worst = {}
for case in d["four_methods"]["cases"]:
    for name, m in case["methods"].items():
        worst[name] = max(worst.get(name, 0.0), m["relative_difference"])
for name, value in worst.items():
    if name != "analytic":
        print("- %s: %.2g" % (name, value))
' | tee benchmarks/results/formation_impulse.md
