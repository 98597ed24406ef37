#!/usr/bin/env bash
# The README's first command: install, build (Release) and run the default case.
# Usage: scripts/run.sh [CASE.toml] [OUT_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
case_file=${1:-"$root/cases/settle_2d_steel.toml"}
name=$(basename "$case_file" .toml)
out=${2:-"$root/runs/$name"}
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build" Release
"$root/build/app/tpd" run "$case_file" --out "$out"
echo "output: $out (summary.json, series.csv, frames.h5, frames.xmf: open frames.xmf in ParaView)"
