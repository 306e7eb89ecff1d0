#pragma once
/// SIGINT/SIGTERM as a flag the long-running commands (`robot`, `live`) poll, so they shut down cleanly:
/// sockets closed, threads joined, logs and recordings complete.
namespace eurosim::app {

/// Installs the handlers (once per process; later calls reset the flag).
void install_stop_signals();
/// True after SIGINT or SIGTERM.
bool stop_requested();

}  // namespace eurosim::app
