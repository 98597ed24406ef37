// A lock-free flag set from the signal handler.
#include "coupling/interrupt.hpp"

#include <atomic>
#include <csignal>

namespace tpd::coupling {
namespace {
volatile std::sig_atomic_t stop_flag = 0;
extern "C" void on_signal(int) { stop_flag = 1; }
}  // namespace

void install_interrupt_handler() {
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
}
bool stop_requested() { return stop_flag != 0; }
void request_stop() { stop_flag = 1; }
void clear_stop_request() { stop_flag = 0; }

}  // namespace tpd::coupling
