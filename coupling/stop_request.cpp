// The stop flag: a volatile sig_atomic_t, so that a signal handler may set it.
#include "coupling/stop_request.hpp"

#include <csignal>

namespace tpd::coupling {
namespace {
volatile std::sig_atomic_t stop_flag = 0;
bool (*shared_by)(bool) = nullptr;
}  // namespace

bool stop_requested() { return shared_by ? shared_by(stop_flag != 0) : stop_flag != 0; }
bool stop_requested_here() { return stop_flag != 0; }
void share_stop_requests(bool (*any)(bool own)) { shared_by = any; }
bool on_any_rank(bool own) { return shared_by ? shared_by(own) : own; }
void request_stop() { stop_flag = 1; }
void clear_stop_request() { stop_flag = 0; }

}  // namespace tpd::coupling
