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
[[ -n "${DISPLAY:-}" ]] || command -v Xvfb >/dev/null || need+=(xvfb)
if [[ ${#need[@]} -gt 0 ]]; then
  echo "installing ${need[*]} (Debian packages)" >&2
  sudo=""; [[ $(id -u) == 0 ]] || sudo=sudo
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${need[@]}" >/dev/null
fi
# Debian's ParaView renders through X: where there is no display, a virtual one of our own (Xvfb on a
# display no other server holds, used once it listens, stopped and waited for at the end, so that the next
# call never meets a server still shutting down on the same display).
xvfb=""
stop_xvfb() { if [[ -n "$xvfb" ]]; then kill "$xvfb" 2>/dev/null || true; wait "$xvfb" 2>/dev/null || true; xvfb=""; fi; }
start_xvfb() {
  local n=$((100 + $$ % 800))
  while [[ -e /tmp/.X$n-lock || -e /tmp/.X11-unix/X$n ]]; do n=$((n + 1)); done
  Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb=$!
  for _ in $(seq 100); do
    [[ -S /tmp/.X11-unix/X$n ]] && kill -0 "$xvfb" 2>/dev/null && { export DISPLAY=":$n"; return 0; }
    kill -0 "$xvfb" 2>/dev/null || break
    sleep 0.1
  done
  echo "$0: Xvfb :$n did not start" >&2
  exit 1
}
trap stop_xvfb EXIT
xmf="$(cd "$run" && pwd)/frames.xmf"
own_display=0
[[ -n "${DISPLAY:-}" ]] || own_display=1
for attempt in 1 2 3; do
  [[ $own_display == 0 ]] || start_xvfb
  code=0
  pvbatch "$root/scripts/paraview_snapshot.py" "$xmf" "$frame" "$png" || code=$?
  [[ $code != 0 ]] || exit 0
  # pvbatch aborts (134) when its X connection fails, which a virtual display still does now and then.
  [[ $own_display == 1 && $code == 134 && $attempt -lt 3 ]] || exit "$code"
  echo "$0: pvbatch lost its virtual display; once more" >&2
  stop_xvfb
done
