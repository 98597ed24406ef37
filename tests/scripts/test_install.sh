#!/usr/bin/env bash
# cmake --install into a fresh prefix, then the installed tpd from outside the source tree: --version
# names the version, the commit, the build type and the libraries; an installed case runs and writes its
# outputs; the installed docs and the plotting and ParaView scripts are there.
# Usage: test_install.sh BUILD_DIR
set -euo pipefail
build=$1
prefix=$(mktemp -d)
work=$(mktemp -d)
trap 'rm -rf "$prefix" "$work"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null
version=$("$prefix/bin/tpd" --version)
echo "$version"
grep -Eq '^tpd [0-9]+\.[0-9]+\.[0-9]+ \(git [0-9a-f]{12}(-dirty)?, [A-Za-z]+ build\)$' <<<"$(head -1 <<<"$version")" ||
  grep -Eq '^tpd [0-9]+\.[0-9]+\.[0-9]+ \(git unknown, [A-Za-z]+ build\)$' <<<"$(head -1 <<<"$version")"
grep -q 'SUNDIALS [0-9.]*, Eigen [0-9.]*, HDF5 [0-9.]*' <<<"$version"
for f in share/tpd/cases/README.md share/tpd/cases/paper2007/settle_2d_steel_small.toml share/tpd/scripts/plot_study.py \
         share/tpd/scripts/paraview_snapshot.sh share/tpd/scripts/paraview_snapshot.py share/doc/tpd/README.md \
         share/doc/tpd/output.md share/doc/tpd/performance.md; do
  [[ -f "$prefix/$f" ]] || { echo "missing after install: $f"; exit 1; }
done
[[ -x "$prefix/share/tpd/scripts/paraview_snapshot.sh" ]]
cd "$work"
"$prefix/bin/tpd" run "$prefix/share/tpd/cases/paper2007/settle_2d_steel_small.toml" --out run --quiet \
  --set stages.0.max_time=0.01 --set stages.0.min_time=0.01 --set stages.1.max_time=0.001 \
  --set stages.1.min_time=0.001
for f in summary.json series.csv frames.h5 frames.xmf checkpoint.h5; do
  [[ -s "run/$f" ]] || { echo "the installed tpd did not write run/$f"; exit 1; }
done
grep -q '"status": "done"' run/summary.json
echo "installed tpd ran an installed case in $work"
