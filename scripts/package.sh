#!/usr/bin/env bash
# The Debian package: a portable Release build (no -march=native, so that it runs on any x86-64 machine)
# in build-package/, then CPack. Prints the .deb's path; install it with apt-get install ./tpd_*.deb
# (apt brings its library dependencies), then run e.g. tpd run /usr/share/tpd/cases/settle_2d_steel.toml.
# Usage: scripts/package.sh [BUILD_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build-package"}
bash "$root/scripts/setup.sh"
# Only the tpd binary is built (CMAKE_SKIP_INSTALL_ALL_DEPENDENCY: cpack does not build the tests first).
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DTPD_NATIVE=OFF -DCMAKE_SKIP_INSTALL_ALL_DEPENDENCY=ON >/dev/null
cmake --build "$build" -j "$(nproc)" --target tpd
(cd "$build" && cpack -G DEB >/dev/null)
ls "$build"/tpd_*.deb
