#!/usr/bin/env bash
# The README's second command: install, build and run the whole test suite (Release, then the
# unit tests again under AddressSanitizer + UBSan).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup.sh"
bash "$root/scripts/build.sh" "$root/build" Release
(cd "$root/build" && ctest --output-on-failure -j "$(nproc)")
if [ "${TPD_SKIP_SANITIZERS:-0}" != "1" ]; then
  # Portable code generation here: GCC 12 reports false uninitialized warnings in its AVX-512 intrinsics.
  bash "$root/scripts/build.sh" "$root/build-asan" RelWithDebInfo -DTPD_SANITIZE=ON -DTPD_NATIVE=OFF
  (cd "$root/build-asan" && ctest --output-on-failure -j "$(nproc)" -L sanitize)
fi
