#include "app/StopSignal.h"

#include <csignal>

namespace eurosim::app {
namespace {

// A signal handler may only touch a lock-free atomic or a volatile sig_atomic_t: this is the one global.
volatile std::sig_atomic_t g_stop = 0;

extern "C" void on_stop_signal(int /*signal*/) { g_stop = 1; }

}  // namespace

void install_stop_signals() {
  g_stop = 0;
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
}

bool stop_requested() { return g_stop != 0; }

}  // namespace eurosim::app
