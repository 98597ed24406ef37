// A request to stop the run, as a lock-free flag: set by Ctrl-C (app/interrupt_handler.hpp) or by a test;
// the stage loops read it at every check, end there, and the run writes its last frame and summary.
#pragma once

namespace tpd::coupling {

bool stop_requested();
bool stop_requested_here();  // this process's flag alone, never collective: what a signal handler may read
void request_stop();        // async-signal-safe: sets a sig_atomic_t
void clear_stop_request();  // before a new run in the same process (tests)

// Ranks that run one case together (`tpd run` under mpirun) must stop at the same check: with `any` set,
// stop_requested() returns any(this rank's flag), a collective call that is true when some rank's flag is
// set, so every rank must then make the same calls in the same order. nullptr: this rank alone (the default).
void share_stop_requests(bool (*any)(bool own));
// Whether `own` is true on some rank of a shared run (that same collective call), or `own` alone.
bool on_any_rank(bool own);

}  // namespace tpd::coupling
