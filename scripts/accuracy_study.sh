#!/usr/bin/env bash
# The accuracy study of docs/accuracy.md: what accuracy costs in time, with `tpd study`, on the paper's 2D
# steel bed (the 150-grain bed of cases/paper2007/settle_2d_steel_small.toml, fixed lid, dT = 100 K) and on
# the 3D glass bed of the cycling study (cases/accuracy/heat_3d_glass.toml, 1500 grains). Settles the beds
# if they are missing. Output: RUNS_DIR/accuracy_2d*/ and RUNS_DIR/accuracy_3d/ (study.md, study.csv,
# study.png each). Usage: [WHICH="2d 2d_fixed 3d"] scripts/accuracy_study.sh [RUNS_DIR]   (2D about 15 min, 3D about 45 min)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-"$root/runs"}
which=${WHICH:-"2d 2d_fixed 3d"}
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build" Release
tpd="$root/build/app/tpd"
bed2d="$runs/settle_2d_steel_small"
bed3d="$runs/settle_3d_glass_cycling"
case2d="$root/cases/paper2007/heat_2d_steel_fixed_dT100.toml"
# Frames, series rows and steady-state checks every 300 s (the case's 30 s would cap every macro-step at 30 s).
every300=(--set output.frame_interval=300.0 --set output.series_interval=300.0 --set stages.0.check_interval=300.0)
for w in $which; do
  case $w in
    2d|2d_fixed)
      [[ -f "$bed2d/summary.json" ]] || "$tpd" run "$root/cases/paper2007/settle_2d_steel_small.toml" --out "$bed2d" --force --quiet ;;
    3d)
      [[ -f "$bed3d/summary.json" ]] || "$tpd" run "$root/cases/paper2007/settle_3d_glass_cycling.toml" --out "$bed3d" --force --quiet ;;
  esac
  case $w in
    2d)  # adaptive macro-steps; every knob against one reference, on the every_grain relaxation
      "$tpd" study "$case2d" --out "$runs/accuracy_2d" --quiet \
        --set "particles.from_frames=$bed2d/frames.h5" --set 'coupling.force_criterion="every_grain"' "${every300[@]}" \
        --vary conduction.rtol=1e-3,1e-4,1e-5,1e-6,1e-7 \
        --vary coupling.target_change=16,8,4,2,1 \
        --vary 'coupling.splitting="lie","strang"' \
        --vary 'conduction.integrator="euler","dopri5"' \
        --vary contact.time_step_fraction=0.3,0.2,0.15 --reference contact.time_step_fraction=0.1 \
        --vary coupling.force_tolerance=1e-2,1e-3,1e-4 \
        --vary 'coupling.relaxation="newton","damped"' \
        --vary 'coupling.force_criterion="mean"' ;;
    2d_fixed)  # fixed macro-steps, Lie and Strang
      "$tpd" study "$case2d" --out "$runs/accuracy_2d_fixed" --quiet --grid \
        --set "particles.from_frames=$bed2d/frames.h5" --set 'coupling.force_criterion="every_grain"' \
        --set coupling.adaptive=false "${every300[@]}" \
        --vary coupling.macro_step=300,150,75,37.5 --reference coupling.macro_step=9.375 --vary 'coupling.splitting="lie","strang"' ;;
    3d)
      "$tpd" study "$root/cases/accuracy/heat_3d_glass.toml" --out "$runs/accuracy_3d" --quiet \
        --set "particles.from_frames=$bed3d/frames.h5" \
        --vary conduction.rtol=1e-4,1e-6 \
        --vary coupling.target_change=20,10,5 \
        --vary coupling.force_tolerance=3e-2,1e-2 \
        --vary 'coupling.force_criterion="mean"' ;;
    *) echo "accuracy_study.sh: unknown study $w (2d, 2d_fixed, 3d)"; exit 2 ;;
  esac
done
echo "studies in $runs/accuracy_*/ (study.md, study.csv, study.png)"
