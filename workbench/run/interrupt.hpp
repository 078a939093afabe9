// Clean interruption: SIGINT / SIGTERM set a flag that the time loops read at the end of each
// step, so an interrupted run stops there, keeps its flushed gauges and writes its summary with
// "interrupted": true. A second signal of the same kind ends the process at once (the default
// action is restored by the first).
#pragma once

#include <stdexcept>

namespace sb {

/// Thrown by the CLI's commands once an interrupted run has written what it has; the CLI prints
/// what() and exits with 128 + the signal (130 for SIGINT, 143 for SIGTERM).
class Interrupted : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/// Installs the handlers (idempotent). The CLI calls it once at start.
void install_interrupt_handlers();
/// True once SIGINT or SIGTERM arrived.
bool interrupt_requested();
/// The signal that arrived (SIGINT, SIGTERM), 0 if none.
int interrupt_signal();

} // namespace sb
