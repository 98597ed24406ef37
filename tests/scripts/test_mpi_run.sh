#!/usr/bin/env bash
# `tpd run` on MPI ranks (app/run_ranks.hpp): the mechanics on every rank, the cvode heat solve shared
# (hypre on the ranks' row blocks), the outputs from rank 0.
# - tests/cases/column_heat.toml (contact + conduction) and column_expansion.toml (expansion, quasi-static
#   relaxations) on 2 and 3 ranks (3 oversubscribed) give the serial run's frames: temperatures within
#   1e-6 K (the cases' CVODE tolerances are 1e-8 and 1e-6), positions and radii within 1e-12 m, the same
#   datasets and shapes; summary.json says the ranks.
# - A case that asks for a one-rank linear solver is refused on 2 ranks (exit 2, said once, naming the key).
# - Ctrl-C on one rank only stops every rank at the same check (exit 130, an interrupted summary and a
#   checkpoint), and the run resumes on 3 ranks from there.
# Skipped (77) without an MPI build or mpirun. Usage: test_mpi_run.sh TPD SOURCE_DIR
set -euo pipefail
tpd=$1
src=$2
if ! "$tpd" --version | grep -q "hypre"; then echo "tpd built without MPI: skipped"; exit 77; fi
if ! command -v mpirun >/dev/null; then echo "no mpirun: skipped"; exit 77; fi
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
work=$(mktemp -d)
trap 'pkill -f "$work" 2>/dev/null || true; rm -rf "$work"' EXIT

# compare SERIAL_DIR RANKS_DIR RANKS: the frames and the summary of a run on RANKS ranks against the serial run.
compare() {
  /usr/bin/python3 - "$1" "$2" "$3" <<'PY'
import json, sys
import h5py, numpy as np
a, b, ranks = h5py.File(sys.argv[1] + "/frames.h5", "r"), h5py.File(sys.argv[2] + "/frames.h5", "r"), int(sys.argv[3])
names = lambda f: sorted(k for k in f.keys())
assert names(a) == names(b), (names(a), names(b))
for k in names(a):
    if isinstance(a[k], h5py.Dataset):
        assert a[k].shape == b[k].shape, (k, a[k].shape, b[k].shape)
tol = {"temperature": 1e-6, "position": 1e-12, "radius": 1e-12}
for k, t in tol.items():
    d = float(np.max(np.abs(a[k][()] - b[k][()])))
    assert d <= t, f"{k}: {d:.3g} apart, more than {t:g}"
    print(f"  {k}: {d:.2g} apart (<= {t:g})")
s = json.load(open(sys.argv[2] + "/summary.json"))
assert s["ranks"] == ranks and s["status"] == "done", (s.get("ranks"), s.get("status"))
PY
}

for name in column_heat column_expansion; do
  case_file="$src/tests/cases/$name.toml"
  "$tpd" run "$case_file" --out "$work/$name-1" --quiet > "$work/$name-1.log" 2>&1 || { cat "$work/$name-1.log"; exit 1; }
  for ranks in 2 3; do
    timeout 300 mpirun -np "$ranks" "$tpd" run "$case_file" --out "$work/$name-$ranks" > "$work/$name-$ranks.log" 2>&1 ||
      { cat "$work/$name-$ranks.log"; echo "$name on $ranks ranks failed"; exit 1; }
    grep -q "on $ranks MPI ranks" "$work/$name-$ranks.log" || { cat "$work/$name-$ranks.log"; exit 1; }
    echo "$name on $ranks ranks against one:"
    compare "$work/$name-1" "$work/$name-$ranks" "$ranks" || { echo "$name on $ranks ranks differs from the serial run"; exit 1; }
  done
done

# A one-rank linear solver on 2 ranks: refused before anything is written, and said once.
set +e
timeout 120 mpirun -np 2 "$tpd" run "$src/tests/cases/column_heat.toml" --set conduction.linear_solver=ldlt --out "$work/ldlt" > "$work/ldlt.log" 2>&1
code=$?
set -e
[[ $code -eq 2 ]] || { cat "$work/ldlt.log"; echo "a one-rank linear solver on 2 ranks: exit $code, not 2"; exit 1; }
[[ $(grep -c "conduction.linear_solver" "$work/ldlt.log") == 1 ]] || { cat "$work/ldlt.log"; echo "the error should be said once"; exit 1; }
[[ ! -e "$work/ldlt" ]] || { echo "the refused run touched its folder"; exit 1; }
echo "linear_solver = ldlt on 2 ranks: refused (exit 2), said once"

# Ctrl-C on one rank: both stop at the same check. The heat stage checks every 1e-3 s, so it runs for hours.
long=(--set stages.1.check_interval=1e-3)
# A stop that one rank alone saw would leave the other waiting in a collective: timeout ends that as a failure.
timeout 120 mpirun -np 2 "$tpd" run "$src/tests/cases/column_heat.toml" "${long[@]}" --out "$work/stop" > "$work/stop.log" 2>&1 &
launcher=$!
for _ in $(seq 1 300); do grep -q "\[heat\] t =" "$work/stop.log" && break; sleep 0.1; done
rank_pids=$(pgrep -f "^$tpd run .*$work/stop" || true)
[[ $(echo "$rank_pids" | wc -w) == 2 ]] || { cat "$work/stop.log"; echo "expected 2 rank processes, found: $rank_pids"; exit 1; }
kill -INT "$(echo "$rank_pids" | tail -n 1)"
set +e
wait "$launcher"
code=$?
set -e
[[ $code -eq 130 ]] || { cat "$work/stop.log"; echo "a stop on one rank: exit $code, not 130"; exit 1; }
/usr/bin/python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); assert s["interrupted"] and s["ranks"] == 2, s' \
  "$work/stop/summary.json" || { cat "$work/stop.log"; exit 1; }
[[ -f "$work/stop/checkpoint.h5" ]] || { echo "no checkpoint after the stop"; exit 1; }
stopped_at=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["simulated_time"])' "$work/stop/summary.json")
echo "a stop on one of 2 ranks: both stopped (exit 130) at t = $stopped_at s"

# ... and the run goes on on 3 ranks from its checkpoint.
timeout 120 mpirun -np 3 "$tpd" run --resume "$work/stop" > "$work/resume.log" 2>&1 &
launcher=$!
for _ in $(seq 1 300); do grep -q "\[heat\] t =" "$work/resume.log" && break; sleep 0.1; done
kill -INT $(pgrep -f "^$tpd run --resume $work/stop" | head -n 1)
set +e
wait "$launcher"
code=$?
set -e
[[ $code -eq 130 ]] || { cat "$work/resume.log"; echo "the resumed run on 3 ranks: exit $code, not 130"; exit 1; }
grep -q "resuming at t = " "$work/resume.log" || { cat "$work/resume.log"; exit 1; }
/usr/bin/python3 - "$work/stop/summary.json" "$stopped_at" <<'PY' || { cat "$work/resume.log"; exit 1; }
import json, sys
s = json.load(open(sys.argv[1]))
assert s["ranks"] == 3 and s["interrupted"] and s["simulated_time"] > float(sys.argv[2]), (s["ranks"], s["simulated_time"])
print(f"resumed on 3 ranks: from t = {float(sys.argv[2]):.4g} s to {s['simulated_time']:.4g} s")
PY
