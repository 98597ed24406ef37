// The signal handler: says on receipt that the run will stop (write(2) is safe in a handler; the run may
// take a while to reach its next check inside a long relaxation), then sets the stop flag.
#include "app/interrupt_handler.hpp"

#include <csignal>

#include <unistd.h>

#include "coupling/stop_request.hpp"

namespace tpd::app {
namespace {
extern "C" void on_signal(int) {
  if (!coupling::stop_requested_here()) {
    static const char message[] = "\ntpd: stopping at the next check; the outputs and a checkpoint are kept\n";
    [[maybe_unused]] const auto written = write(2, message, sizeof message - 1);
  }
  coupling::request_stop();
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGHUP, on_signal);  // a closed terminal or ssh session stops the run as Ctrl-C does
}

}  // namespace tpd::app
