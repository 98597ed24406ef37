#!/usr/bin/env bash
# A PNG of one frame of a run through Debian's ParaView (pvbatch): the grains coloured by temperature
# (by speed without conduction) with the force chains above <F> drawn over them
# (scripts/paraview_snapshot.py). Installs ParaView (and Xvfb, for machines without a display) when it is
# missing. Prints the numbers of grains, contact lines and chains it drew.
# Usage: scripts/paraview_snapshot.sh RUN_DIR [FRAME [PNG]]   FRAME: from 0, negative from the end (-1, the
# default, is the last); PNG: RUN_DIR/snapshot.png unless given.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
if [[ $# -lt 1 || $# -gt 3 ]]; then
  echo "usage: $0 RUN_DIR [FRAME [PNG]]" >&2
  exit 2
fi
run=$1
frame=${2:--1}
png=${3:-"$run/snapshot.png"}
if [[ ! -f "$run/frames.xmf" ]]; then
  echo "$0: $run/frames.xmf does not exist (RUN_DIR is a tpd run's output folder)" >&2
  exit 2
fi
if ! [[ "$frame" =~ ^-?[0-9]+$ ]]; then
  echo "$0: FRAME must be an integer, not '$frame'" >&2
  exit 2
fi
need=()
command -v pvbatch >/dev/null || need+=(paraview python3-paraview)
[[ -n "${DISPLAY:-}" ]] || command -v xvfb-run >/dev/null || need+=(xvfb xauth)
if [[ ${#need[@]} -gt 0 ]]; then
  echo "installing ${need[*]} (Debian packages)" >&2
  sudo=""; [[ $(id -u) == 0 ]] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi
# Debian's ParaView renders through X: a virtual display where there is none.
display=()
[[ -n "${DISPLAY:-}" ]] || display=(xvfb-run -a -s "-screen 0 1280x1024x24")
"${display[@]}" pvbatch "$root/scripts/paraview_snapshot.py" "$(cd "$run" && pwd)/frames.xmf" "$frame" "$png"
