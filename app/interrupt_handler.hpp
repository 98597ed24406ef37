// Ctrl-C (SIGINT), SIGTERM and SIGHUP ask a run to stop (coupling/stop_request.hpp): the stage loop ends at
// the next check, the last frame and the summary are written, and the run exits with code 130.
#pragma once

namespace tpd::app {

void install_interrupt_handler();

}  // namespace tpd::app
