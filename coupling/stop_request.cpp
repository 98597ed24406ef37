// The stop flag: a volatile sig_atomic_t, so that a signal handler may set it.
#include "coupling/stop_request.hpp"

#include <csignal>

namespace tpd::coupling {
namespace {
volatile std::sig_atomic_t stop_flag = 0;
}  // namespace

bool stop_requested() { return stop_flag != 0; }
void request_stop() { stop_flag = 1; }
void clear_stop_request() { stop_flag = 0; }

}  // namespace tpd::coupling
