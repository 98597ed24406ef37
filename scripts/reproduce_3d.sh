#!/usr/bin/env bash
# The paper's 3D thermal-cycling study (cases/paper2007, physics.md 6B): settles the glass bed in its
# cylinder, runs the cycling cases (dT = 10, 50, 100 K, 20 cycles each unless CYCLES is set), fits the
# Mittag-Leffler and stretched-exponential laws to the packing fractions after every cycle (tpd fit)
# and draws Figs. 9 and 10 (scripts/plot_3d_study.py).
# Output: RUNS_DIR/settle_3d_glass_cycling/, RUNS_DIR/cycling_3d_glass_dT<dT>/ (cycles.csv and the fits
# cycles.phi_bed.fit.json, cycles.phi.fit.json: the whole bed's and the measuring cylinder's), RUNS_DIR/figures_3d/.   Usage: [CYCLES=n] [DTS="10 50 100"] scripts/reproduce_3d.sh [RUNS_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-"$root/runs"}
dts=${DTS:-"10 50 100"}
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build" Release
tpd="$root/build/app/tpd"
if [[ ! -f "$runs/settle_3d_glass_cycling/summary.json" ]]; then
  "$tpd" run "$root/cases/paper2007/settle_3d_glass_cycling.toml" --out "$runs/settle_3d_glass_cycling" --force
fi
extra=()
if [[ -n "${CYCLES:-}" ]]; then extra=(--set "stages.0.count=$CYCLES"); fi
for dT in $dts; do
  name="cycling_3d_glass_dT$dT"
  "$tpd" run "$root/cases/paper2007/$name.toml" --out "$runs/$name" --force \
    --set "particles.from_frames=$runs/settle_3d_glass_cycling/frames.h5" "${extra[@]}"
  for column in phi_bed phi; do
    "$tpd" fit "$runs/$name/cycles.csv" --model both --x cycle --y "$column" --out "$runs/$name/cycles.$column.fit.json"
  done
done
/usr/bin/python3 "$root/scripts/plot_3d_study.py" "$runs/figures_3d" "$runs"/cycling_3d_glass_dT*
echo "runs in $runs, fits in $runs/cycling_3d_glass_dT*/cycles.*.fit.json, figures in $runs/figures_3d"
