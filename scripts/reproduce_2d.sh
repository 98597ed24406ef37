#!/usr/bin/env bash
# The paper's 2D study (cases/paper2007): settles the steel and glass beds, heats each with the top
# wall fixed and free at dT = 50 K and 100 K (eight runs), analyses every run (tpd analyze) and draws
# figures like the paper's Figs. 2-8 (scripts/plot_2d_study.py).
# Output: runs/settle_2d_{steel,glass}/, runs/heat_2d_<material>_<wall>_dT<dT>/ with analysis.csv/json,
# and runs/figures_2d/.
# Usage: scripts/reproduce_2d.sh [RUNS_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-"$root/runs"}
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build" Release
tpd="$root/build/app/tpd"
"$tpd" run "$root/cases/settle_2d_steel.toml" --out "$runs/settle_2d_steel"
"$tpd" run "$root/cases/paper2007/settle_2d_glass.toml" --out "$runs/settle_2d_glass"
for material in steel glass; do
  for wall in fixed free; do
    for dT in 50 100; do
      name="heat_2d_${material}_${wall}_dT${dT}"
      "$tpd" run "$root/cases/paper2007/$name.toml" --out "$runs/$name" \
        --set "particles.from_frames=$runs/settle_2d_$material/frames.h5"
      "$tpd" analyze "$runs/$name"
    done
  done
done
/usr/bin/python3 "$root/scripts/plot_2d_study.py" "$runs/figures_2d" "$runs"/heat_2d_*_dT*
echo "runs and analyses in $runs, figures in $runs/figures_2d"
