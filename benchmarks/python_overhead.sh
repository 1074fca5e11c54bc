#!/usr/bin/env bash
# The Python module's overhead on a small solve: the same solve (lq-scalar, Hermite-Simpson,
# 40 intervals; bryson-denham, 100 intervals) timed as `ocplab solve --json` in a process of
# its own, as ocplab.solve() inside a running interpreter, and as a fresh interpreter that
# imports ocplab and solves; medians of 21 runs (11 for the fresh interpreters), with the
# solve's own time_s.total beside them.  Writes benchmarks/results/python_overhead.md.
. "$(dirname "$0")/common.sh"
require_built "$ocplab" build/python/ocplab
PYTHONPATH=build/python /usr/bin/python3 - <<'PYTHON' | tee benchmarks/results/python_overhead.md
import json, os, statistics, subprocess, sys, time
import ocplab

PROGRAM = "build/app/ocplab"
CASES = [("lq-scalar", 40), ("bryson-denham", 100)]

def median_ms(samples):
    return "%.2f" % (1e3 * statistics.median(samples))

print("# Python overhead of a small solve (%s, %d cores)\n" % (time.strftime("%Y-%m-%d", time.gmtime()), os.cpu_count()))
print("| solve | time_s.total | `ocplab solve --json` process | ocplab.solve() in process | fresh python3: import + solve | import ocplab alone |")
print("|---|---|---|---|---|---|")
for problem, nodes in CASES:
    cli, cli_inner = [], []
    for _ in range(21):
        start = time.perf_counter()
        out = subprocess.run([PROGRAM, "solve", problem, "--nodes", str(nodes), "--json", "--quiet"],
                             capture_output=True, text=True, check=True).stdout
        cli.append(time.perf_counter() - start)
        cli_inner.append(json.loads(out)["time_s"]["total"])
    python, python_inner = [], []
    for _ in range(21):
        start = time.perf_counter()
        result = ocplab.solve(problem, nodes=nodes)
        python.append(time.perf_counter() - start)
        python_inner.append(result.time["total"])
    fresh, imports = [], []
    code = "import ocplab; ocplab.solve(%r, nodes=%d)" % (problem, nodes)
    for _ in range(11):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", code], check=True)
        fresh.append(time.perf_counter() - start)
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", "import ocplab"], check=True)
        imports.append(time.perf_counter() - start)
    print("| %s, hermite-simpson %d | %s ms (CLI) / %s ms (Python) | %s ms | %s ms | %s ms | %s ms |" % (
        problem, nodes, median_ms(cli_inner), median_ms(python_inner), median_ms(cli),
        median_ms(python), median_ms(fresh), median_ms(imports)))
PYTHON
