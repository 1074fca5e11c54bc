"""The rows of a benchmark script as a CSV file: each row a dict with the same keys, in order,
the keys the header line.  The scripts run from the repository root and import it with
sys.path.insert(0, "benchmarks") (python3 -B, so that no bytecode is left beside it)."""


def write_csv(path, rows):
    with open(path, "w") as csv:
        csv.write(",".join(rows[0]) + "\n")
        for r in rows:
            csv.write(",".join(str(v) for v in r.values()) + "\n")
