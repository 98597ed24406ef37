"""The command line shared by the plot scripts: OUT_DIR RUN_DIR [RUN_DIR ...]."""
import os
import sys


def run(doc, per_run, overall):
    """Calls each of per_run(run, out) for every run folder, then overall(runs, out)."""
    if len(sys.argv) < 3:
        print(doc)
        return 2
    out, runs = sys.argv[1], sys.argv[2:]
    os.makedirs(out, exist_ok=True)
    for r in runs:
        for f in per_run:
            f(r, out)
    overall(runs, out)
    print(f"figures in {out}")
    return 0
