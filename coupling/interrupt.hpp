// Ctrl-C (SIGINT), SIGTERM and SIGHUP ask a run to stop: the stage loop ends at the next check, the last
// frame and the summary are written, and the run exits with code 130.
#pragma once

namespace tpd::coupling {

void install_interrupt_handler();
bool stop_requested();
void request_stop();        // as if Ctrl-C were pressed (tests)
void clear_stop_request();  // before a new run in the same process (tests)

}  // namespace tpd::coupling
