#!/usr/bin/env bash
# scripts/paraview_snapshot.sh on a small heated 2D bed, when ParaView (pvbatch) is present (ctest skips
# it otherwise: exit 77). Checks that ParaView's reader sees in frames.xmf the grains and contact lines that
# frames.h5 holds, that the chains it drew are the contacts above the frame's <F>, and that the picture
# is not empty: several colours, the grains coloured, the chains' dark lines over them.
# Usage: test_paraview_snapshot.sh TPD_BINARY SOURCE_DIR
set -euo pipefail
tpd=$1
src=$2
if ! command -v pvbatch >/dev/null; then
  echo "pvbatch not found: skipped (apt-get install paraview python3-paraview xvfb to run it)"
  exit 77
fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
"$tpd" run "$src/tests/cases/settle_2d_steel_small.toml" --out "$dir/settle" --force >/dev/null
"$tpd" run "$src/tests/cases/heat_2d_steel_small.toml" --out "$dir/heat" --force \
  --set "particles.from_frames=$dir/settle/frames.h5" >/dev/null
out=$(bash "$src/scripts/paraview_snapshot.sh" "$dir/heat" 2 "$dir/shot.png" | grep '^frame ')
echo "$out"
/usr/bin/python3 - "$dir/heat/frames.h5" "$dir/shot.png" "$out" <<'PY'
import re, sys
import h5py, numpy as np
from PIL import Image
h5, png, line = sys.argv[1:4]
m = re.search(r"points (\d+) lines (\d+) chains (\d+)", line)
points, lines, chains = map(int, m.groups())
with h5py.File(h5) as f:
    grains = f["radius"].shape[1]
    offset = f["contacts/offset"][:]
    force = f["contacts/normal_force"][offset[2]:offset[3]]
    assert f["contacts/line_point"].shape == (2 * offset[-1], 3), "two line ends per contact"
    assert f["contacts/heat_flow"].shape == (offset[-1],) and f["contacts/conductance"].shape == (offset[-1],)
assert points == grains, f"ParaView sees {points} grains, frames.h5 holds {grains}"
assert lines == len(force) > 0, f"ParaView sees {lines} contact lines in frame 2, frames.h5 holds {len(force)}"
expected = int(np.sum(force > force.mean()))
assert chains == expected > 0, f"{chains} chains drawn, {expected} contacts above <F>"
rgb = np.asarray(Image.open(png).convert("RGB"), dtype=int)
assert rgb.shape[:2] == (1000, 1200), rgb.shape
colours = len(np.unique(rgb.reshape(-1, 3), axis=0))
white = np.all(rgb > 245, axis=2).mean()
dark = np.all(rgb < 50, axis=2).mean()
warm = ((rgb[:, :, 0] > rgb[:, :, 2] + 40)).mean()  # the hot grains near the heated bottom
cold = ((rgb[:, :, 2] > rgb[:, :, 0] + 40)).mean()
print(f"{colours} colours; white {white:.3f}, dark (chains) {dark:.4f}, warm {warm:.3f}, cold {cold:.3f}")
assert colours > 100 and white < 0.9 and dark > 0.002 and warm > 0.01 and cold > 0.01
print("ok")
PY
