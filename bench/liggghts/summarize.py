#!/usr/bin/env python3
"""The table of scripts/bench-peers from its times.csv: per code and mode the median loop time over the
rounds, particle-steps per second from it, and tpd's ratio to LIGGGHTS; also the whole process's time."""
import csv
import statistics
import sys

rows = list(csv.DictReader(open(sys.argv[1])))
table = {}
for r in rows:
    table.setdefault((r["code"], r["mode"]), []).append(r)
print(f"| code | mode | runs | particles | steps | loop time [s] (median) | particle-steps/s | process time [s] |")
print("|---|---|---|---|---|---|---|---|")
rate = {}
for (code, mode), rs in sorted(table.items(), key=lambda kv: (kv[0][1], kv[0][0])):
    loop = statistics.median(float(r["loop_seconds"]) for r in rs)
    proc = statistics.median(float(r["process_seconds"]) for r in rs)
    n, steps = int(rs[0]["particles"]), int(rs[0]["steps"])
    rate[(code, mode)] = n * steps / loop
    spread = f"{min(float(r['loop_seconds']) for r in rs):.3f}-{max(float(r['loop_seconds']) for r in rs):.3f}"
    print(f"| {code} | {mode} | {len(rs)} | {n} | {steps} | {loop:.3f} ({spread}) | {rate[(code, mode)]:.4g} | {proc:.3f} |")
print()
for mode in ("mechanics", "conduction"):
    if ("tpd", mode) in rate and ("liggghts", mode) in rate:
        print(f"{mode}: tpd / LIGGGHTS = {rate[('tpd', mode)] / rate[('liggghts', mode)]:.2f}x particle-steps per second")
for code in ("tpd", "liggghts"):
    if (code, "mechanics") in rate and (code, "conduction") in rate:
        extra = rate[(code, "mechanics")] / rate[(code, "conduction")] - 1.0
        print(f"{code}: conduction adds {100 * extra:.1f} % to the run")
