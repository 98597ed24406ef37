// A request to stop the run, as a lock-free flag: set by Ctrl-C (app/interrupt_handler.hpp) or by a test;
// the stage loops read it at every check, end there, and the run writes its last frame and summary.
#pragma once

namespace tpd::coupling {

bool stop_requested();
void request_stop();        // async-signal-safe: sets a sig_atomic_t
void clear_stop_request();  // before a new run in the same process (tests)

}  // namespace tpd::coupling
