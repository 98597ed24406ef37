// A lock-free flag set from the signal handler.
#include "coupling/interrupt.hpp"

#include <atomic>
#include <csignal>

#include <unistd.h>

namespace tpd::coupling {
namespace {
volatile std::sig_atomic_t stop_flag = 0;
// Says on receipt that the run will stop (write(2) is safe in a handler; the run may take a while to
// reach its next check inside a long relaxation).
extern "C" void on_signal(int) {
  if (!stop_flag) {
    static const char message[] = "\ntpd: stopping at the next check; the outputs and a checkpoint are kept\n";
    [[maybe_unused]] const auto written = write(2, message, sizeof message - 1);
  }
  stop_flag = 1;
}
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGHUP, on_signal);  // a closed terminal or ssh session stops the run as Ctrl-C does
}
bool stop_requested() { return stop_flag != 0; }
void request_stop() { stop_flag = 1; }
void clear_stop_request() { stop_flag = 0; }

}  // namespace tpd::coupling
