#!/usr/bin/env bash
# The README's first command: install, build (Release) and run the main job. Without arguments that is
# the reduced 2D study of the paper (scripts/reproduce_2d.sh --quick: a 150-grain steel bed heated by
# 100 K under a fixed and a free lid, about a minute), figures in runs/quick_2d/figures_2d/.
# With a case file: run that case.  Usage: scripts/run.sh [CASE.toml [OUT_DIR]]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [[ $# == 0 ]]; then
  exec bash "$root/scripts/reproduce_2d.sh" --quick
fi
case_file=$1
name=$(basename "$case_file" .toml)
out=${2:-"$root/runs/$name"}
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build" Release
"$root/build/app/tpd" run "$case_file" --out "$out" --force
echo "output: $out (summary.json, series.csv, frames.h5, frames.xmf: open frames.xmf in ParaView)"
