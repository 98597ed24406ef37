#!/usr/bin/env bash
# The paper's 2D study (cases/paper2007): settles the steel and glass beds, heats each with the top
# wall fixed and free at dT = 50 K and 100 K (eight runs; every run writes its bed study into
# series.csv and summary.json) and draws figures like the paper's Figs. 2-8 (scripts/plot_2d_study.py).
# --quick: the reduced study, about a minute: the 150-grain steel bed (settle_2d_steel_small.toml),
# fixed and free lid at dT = 100 K (the free lid's load scaled to the bed's width, 324 N).
# Output: RUNS_DIR/settle_2d_<material>/, RUNS_DIR/heat_2d_<material>_<wall>_dT<dT>/, RUNS_DIR/figures_2d/
# (RUNS_DIR: runs/, or runs/quick_2d/ with --quick).
# Usage: scripts/reproduce_2d.sh [--quick] [RUNS_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
quick=0
if [[ "${1:-}" == "--quick" ]]; then quick=1; shift; fi
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build" Release
tpd="$root/build/app/tpd"
if [[ $quick == 1 ]]; then
  runs=${1:-"$root/runs/quick_2d"}
  "$tpd" run "$root/cases/paper2007/settle_2d_steel_small.toml" --out "$runs/settle_2d_steel_small" --force
  for wall in fixed free; do
    name="heat_2d_steel_${wall}_dT100"
    extra=()
    if [[ $wall == free ]]; then extra=(--set walls.3.load=324.0 --set walls.3.mass=0.017); fi
    "$tpd" run "$root/cases/paper2007/$name.toml" --out "$runs/$name" --force \
      --set "particles.from_frames=$runs/settle_2d_steel_small/frames.h5" "${extra[@]}"
  done
else
  runs=${1:-"$root/runs"}
  "$tpd" run "$root/cases/settle_2d_steel.toml" --out "$runs/settle_2d_steel" --force
  "$tpd" run "$root/cases/paper2007/settle_2d_glass.toml" --out "$runs/settle_2d_glass" --force
  for material in steel glass; do
    for wall in fixed free; do
      for dT in 50 100; do
        name="heat_2d_${material}_${wall}_dT${dT}"
        "$tpd" run "$root/cases/paper2007/$name.toml" --out "$runs/$name" --force \
          --set "particles.from_frames=$runs/settle_2d_$material/frames.h5"
      done
    done
  done
fi
/usr/bin/python3 "$root/scripts/plot_2d_study.py" "$runs/figures_2d" "$runs"/heat_2d_*_dT*
/usr/bin/python3 - "$runs" <<'PY'
import glob, json, os, sys
print(f"{'run':32s} {'steady at [s]':>13s} {'<F>/<F>(0) end':>15s} {'R^2 <F>~<r^1.5>':>16s} {'KS first-last':>14s}")
for d in sorted(glob.glob(os.path.join(sys.argv[1], "heat_2d_*_dT*"))):
    a = json.load(open(os.path.join(d, "summary.json")))["analysis"]
    print(f"{os.path.basename(d):32s} {a['steady_state_time']:13.0f} {a['mean_force_ratio_end']:15.3f} "
          f"{a['mean_force_vs_r_3_2']['r_squared']:16.3f} {a['force_distribution_ks_first_last']:14.3f}")
PY
echo "runs in $runs, figures in $runs/figures_2d (fig2-fig8 PNGs)"
