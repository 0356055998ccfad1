#pragma once
// SIGINT and SIGTERM ask a run to stop: the handler only records the signal; the
// run loop polls it, finishes the step (and the coupling interval), writes a
// checkpoint and its results, and exits with 128 + the signal number. A second
// signal falls through to the default action and ends the process at once.
namespace abrade::core {

/// Installs the handlers (idempotent).
void install_stop_handlers();
/// The signal that asked to stop, or 0.
int stop_requested();

} // namespace abrade::core
