#!/usr/bin/env bash
# `tpd study` spread over MPI ranks (app/study_command.cpp): with 2 and 3 ranks (3 oversubscribed on 2 cores)
# the study of tests/cases/column_expansion.toml runs each of its 4 runs once, on the rank k % R, and its
# tables hold the serial study's errors and step counts to the digit; a command that does not share its
# work (`tpd check`) refuses 2 ranks (exit 2) rather than do the same job twice. Skipped (77) without an MPI build or mpirun.
# Usage: test_mpi_study.sh TPD SOURCE_DIR
set -euo pipefail
tpd=$1
src=$2
source "$(dirname "$0")/mpi_support.sh"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
case_file="$src/tests/cases/column_expansion.toml"
# study OUT COMMAND...: the study of the case by COMMAND (tpd, or mpirun ... tpd) into OUT.
study() { local out=$1; shift; "$@" study "$case_file" --vary coupling.macro_step=10,5,2.5 --no-plot --quiet --out "$out"; }
# The columns that do not depend on timing: errors, macro-steps, thermal and mechanics steps, frames.
columns() {
  python3 -c 'import csv, sys
for row in csv.DictReader(open(sys.argv[1])):
    print([v for k, v in row.items() if k != "wall_time [s]"])' "$1/study.csv"
}

study "$work/serial" "$tpd" > "$work/serial.log" 2>&1 || { cat "$work/serial.log"; exit 1; }
for ranks in 2 3; do
  study "$work/ranks$ranks" mpirun -np "$ranks" "$tpd" > "$work/ranks$ranks.log" 2>&1 ||
    { cat "$work/ranks$ranks.log"; echo "the study on $ranks ranks failed"; exit 1; }
  diff <(columns "$work/serial") <(columns "$work/ranks$ranks") ||
    { echo "the study on $ranks ranks differs from the serial one"; exit 1; }
  for k in 1 2 3 4; do
    rank=$(( (k - 1) % ranks ))
    n=$(grep -c "^study (rank $rank/$ranks): \[$k/4\]" "$work/ranks$ranks.log" || true)
    [[ "$n" == 1 ]] || { cat "$work/ranks$ranks.log"; echo "run $k of 4 was not run once by rank $rank of $ranks"; exit 1; }
  done
  [[ $(grep -c "^study (rank" "$work/ranks$ranks.log") == 8 ]] ||
    { cat "$work/ranks$ranks.log"; echo "expected 4 start and 4 end lines on $ranks ranks"; exit 1; }
  echo "study on $ranks ranks: the serial study's tables; each run once, on its rank"
done

set +e
mpirun -np 2 "$tpd" check "$case_file" > "$work/check.log" 2>&1
code=$?
set -e
[[ $code -eq 2 ]] || { cat "$work/check.log"; echo "tpd check on 2 ranks should refuse with exit 2, not $code"; exit 1; }
grep -q "share their work between MPI ranks" "$work/check.log" || { cat "$work/check.log"; exit 1; }
echo "tpd check on 2 ranks: refused (exit $code)"
