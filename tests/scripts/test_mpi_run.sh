#!/usr/bin/env bash
# `tpd run` on MPI ranks (app/run_ranks.hpp) against the serial run: the frames of three cases on 2 and 3
# ranks, a one-rank linear solver refused, a stop on one rank stopping all (in a heat stage and in a
# decomposed mechanics stage) and resuming on another count, Ctrl-C to mpirun. Skipped (77) without an MPI
# build or mpirun. Usage: test_mpi_run.sh TPD SOURCE_DIR
set -euo pipefail
# - tests/cases/column_heat.toml (contact + conduction), column_expansion.toml (expansion, quasi-static
#   relaxations) and settle_2d_steel_small.toml shortened to a settle and a pressing stage (mechanics stages,
#   decomposed in space) on 2 and 3 ranks (3 oversubscribed) give the serial run's frames: temperatures
#   within 1e-6 K (the cases' CVODE tolerances are 1e-8 and 1e-6), positions and radii within 1e-12 m, the
#   same datasets and shapes, the same contact pairs (written by every rank: parallel HDF5) with forces and
#   heat flows within 1e-4 of the largest; summary.json says the ranks.
# - A case that asks for a one-rank linear solver is refused on 2 ranks (exit 2, said once, naming the key).
# - SIGINT to one rank only (rank 1, then rank 0) stops every rank at the same check (exit 130, an
#   interrupted summary and a checkpoint), and the run resumes on 3 ranks from there; SIGINT to mpirun
#   (Ctrl-C at the terminal) stops them cleanly too.
tpd=$1
src=$2
source "$(dirname "$0")/mpi_support.sh"
work=$(mktemp -d)
trap 'pkill -f "$work" 2>/dev/null || true; rm -rf "$work"' EXIT

# wait_for_progress LOG STAGE: until that stage has printed progress (the ranks' signal handlers are
# installed long before); fails the test after 60 s.
wait_for_progress() {
  for _ in $(seq 1 600); do grep -q "\[$2\] t =" "$1" && return 0; sleep 0.1; done
  cat "$1"; echo "no progress of the $2 stage within 60 s"; exit 1
}
wait_for_heat() { wait_for_progress "$1" heat; }
# rank_pid PATTERN RANK: the pid of the rank process (its command line begins with $tpd) of that rank.
rank_pid() {
  local pid
  for pid in $(pgrep -f "$1"); do
    if tr '\0' '\n' < "/proc/$pid/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$2"; then echo "$pid"; return 0; fi
  done
  echo "no process of rank $2 matches $1" >&2; exit 1
}

# wait_for_exit PID: waits for that background job and sets code to its exit code (not in a command
# substitution: a subshell cannot wait for its parent's jobs).
wait_for_exit() {
  code=0
  wait "$1" || code=$?
}
# expect_interrupted DIR RANKS LOG: DIR holds an interrupted run's summary (on RANKS ranks) and a checkpoint.
expect_interrupted() {
  /usr/bin/python3 -c 'import json, sys; s = json.load(open(sys.argv[1])); assert s["interrupted"] and s["ranks"] == int(sys.argv[2]), s' \
    "$1/summary.json" "$2" || { cat "$3"; exit 1; }
  [[ -f "$1/checkpoint.h5" ]] || { cat "$3"; echo "no checkpoint in $1 after the stop"; exit 1; }
}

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
    if k not in a:  # a run without conduction has no temperatures
        continue
    d = float(np.max(np.abs(a[k][()] - b[k][()])))
    assert d <= t, f"{k}: {d:.3g} apart, more than {t:g}"
    print(f"  {k}: {d:.2g} apart (<= {t:g})")
# The contacts, which every rank writes its block of: the same pairs and offsets, their lines' ends
# within the positions' bound, forces and heat flows within 1e-4 of the largest.
for k in ("contacts/offset", "contacts/pair", "contacts/line_index"):
    assert np.array_equal(a[k][()], b[k][()]), f"{k} differs"
d = float(np.max(np.abs(a["contacts/line_point"][()] - b["contacts/line_point"][()]), initial=0.0))
assert d <= 1e-12, f"contacts/line_point: {d:.3g} m apart"
for k in ("contacts/normal_force", "contacts/tangential_force", "contacts/heat_flow"):
    if k not in a:
        continue
    x, y = a[k][()], b[k][()]
    d = float(np.max(np.abs(x - y), initial=0.0)) / max(float(np.max(np.abs(x), initial=0.0)), 1e-300)
    assert d <= 1e-4, f"{k}: {d:.3g} of the largest apart"
print(f"  contacts: {a['contacts/pair'].shape[0]} rows, the same pairs")
s = json.load(open(sys.argv[2] + "/summary.json"))
assert s["ranks"] == ranks and s["status"] == "done", (s.get("ranks"), s.get("status"))
PY
}

# settle_2d_steel_small shortened: a settle stage and a pressing stage under a load, decomposed in space.
short_settle=(--set stages.0.max_time=0.01 --set stages.0.min_time=0.01 --set stages.1.max_time=0.0005
              --set stages.1.min_time=0.0005)
for name in column_heat column_expansion settle_2d_steel_small; do
  case_file="$src/tests/cases/$name.toml"
  sets=()
  [[ $name == settle_2d_steel_small ]] && sets=("${short_settle[@]}")
  "$tpd" run "$case_file" --out "$work/$name-1" --quiet "${sets[@]}" > "$work/$name-1.log" 2>&1 || { cat "$work/$name-1.log"; exit 1; }
  for ranks in 2 3; do
    timeout 300 mpirun -np "$ranks" "$tpd" run "$case_file" --out "$work/$name-$ranks" "${sets[@]}" > "$work/$name-$ranks.log" 2>&1 ||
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

# SIGINT to one rank (rank 1, not the one that writes): both stop at the same check. The heat stage checks every 1e-3 s, so it runs for hours.
long=(--set stages.1.check_interval=1e-3)
# A stop that one rank alone saw would leave the other waiting in a collective: timeout ends that as a failure.
timeout 120 mpirun -np 2 "$tpd" run "$src/tests/cases/column_heat.toml" "${long[@]}" --out "$work/stop" > "$work/stop.log" 2>&1 &
launcher=$!
wait_for_heat "$work/stop.log"
rank_pids=$(pgrep -f "^$tpd run .*$work/stop" || true)
[[ $(echo "$rank_pids" | wc -w) == 2 ]] || { cat "$work/stop.log"; echo "expected 2 rank processes, found: $rank_pids"; exit 1; }
kill -INT "$(rank_pid "^$tpd run .*$work/stop" 1)"
wait_for_exit "$launcher"
[[ $code -eq 130 ]] || { cat "$work/stop.log"; echo "a stop on one rank: exit $code, not 130"; exit 1; }
expect_interrupted "$work/stop" 2 "$work/stop.log"
stopped_at=$(/usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))["simulated_time"])' "$work/stop/summary.json")
echo "a stop on one of 2 ranks: both stopped (exit 130) at t = $stopped_at s"

# ... and the run goes on on 3 ranks from its checkpoint; this time rank 0, the writer, gets the signal.
timeout 120 mpirun -np 3 "$tpd" run --resume "$work/stop" > "$work/resume.log" 2>&1 &
launcher=$!
wait_for_heat "$work/resume.log"
rank_pids=$(pgrep -f "^$tpd run --resume $work/stop" || true)
[[ $(echo "$rank_pids" | wc -w) == 3 ]] || { cat "$work/resume.log"; echo "expected 3 rank processes, found: $rank_pids"; exit 1; }
kill -INT "$(rank_pid "^$tpd run --resume $work/stop" 0)"
wait_for_exit "$launcher"
[[ $code -eq 130 ]] || { cat "$work/resume.log"; echo "the resumed run on 3 ranks: exit $code, not 130"; exit 1; }
grep -q "resuming at t = " "$work/resume.log" || { cat "$work/resume.log"; exit 1; }
/usr/bin/python3 - "$work/stop/summary.json" "$stopped_at" <<'PY' || { cat "$work/resume.log"; exit 1; }
import json, sys
s = json.load(open(sys.argv[1]))
assert s["ranks"] == 3 and s["interrupted"] and s["simulated_time"] > float(sys.argv[2]), (s["ranks"], s["simulated_time"])
print(f"resumed on 3 ranks: from t = {float(sys.argv[2]):.4g} s to {s['simulated_time']:.4g} s")
PY

# Ctrl-C at the terminal goes to mpirun, which forwards SIGINT to every rank: a clean stop too (mpirun
# itself then exits 1, whatever the ranks return).
timeout 120 mpirun -np 2 "$tpd" run "$src/tests/cases/column_heat.toml" "${long[@]}" --out "$work/ctrl_c" > "$work/ctrl_c.log" 2>&1 &
launcher=$!
wait_for_heat "$work/ctrl_c.log"
kill -INT "$(pgrep -f "^mpirun -np 2 $tpd run .*$work/ctrl_c")"
wait_for_exit "$launcher"
[[ $code -ne 124 ]] || { cat "$work/ctrl_c.log"; echo "SIGINT to mpirun: the ranks did not stop"; exit 1; }
expect_interrupted "$work/ctrl_c" 2 "$work/ctrl_c.log"
echo "SIGINT to mpirun: both ranks stopped cleanly (mpirun exit $code)"

# A stop inside a decomposed mechanics stage (settle_2d_steel_small settling, some seconds on 2 ranks): rank
# 1 gets the signal, both stop at the same check with the whole bed gathered for the checkpoint, and the run
# finishes from that checkpoint on one rank.
timeout 120 mpirun -np 2 "$tpd" run "$src/tests/cases/settle_2d_steel_small.toml" --out "$work/settle" > "$work/settle.log" 2>&1 &
launcher=$!
wait_for_progress "$work/settle.log" settle
kill -INT "$(rank_pid "^$tpd run .*$work/settle" 1)"
wait_for_exit "$launcher"
[[ $code -eq 130 ]] || { cat "$work/settle.log"; echo "a stop in a decomposed stage: exit $code, not 130"; exit 1; }
expect_interrupted "$work/settle" 2 "$work/settle.log"
timeout 300 "$tpd" run --resume "$work/settle" > "$work/settle_resume.log" 2>&1 || { cat "$work/settle_resume.log"; exit 1; }
/usr/bin/python3 - "$work/settle/summary.json" <<'PY' || { cat "$work/settle_resume.log"; exit 1; }
import json, sys
s = json.load(open(sys.argv[1]))
assert s["status"] == "done" and not s["interrupted"] and s["ranks"] == 1, (s["status"], s["ranks"])
assert [st["ended_by"] for st in s["stages"]] == ["ke_tolerance", "ke_tolerance"], s["stages"]
print(f"a stop in a decomposed settle stage on 2 ranks, resumed on one: settled at t = {s['simulated_time']:.4g} s")
PY
