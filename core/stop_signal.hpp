#pragma once
// SIGINT and SIGTERM ask a run to stop: the handler only records the signal; the
// run loop polls it, finishes the step (and the coupling interval), writes a
// checkpoint and its results, and exits with 128 + the signal number; the packing and
// the settling poll it too and throw StoppedBeforeRun. A second signal falls through
// to the default action and ends the process at once.
#include <stdexcept>
#include <string>

namespace abrade::core {

/// A stop request met before the run's loop, where there is no state to keep: the
/// packing (nothing written yet) or the settling (no checkpoint).
class StoppedBeforeRun : public std::runtime_error {
  public:
    StoppedBeforeRun(int signal, const std::string& stage,
                     const std::string& left = "nothing was written")
        : std::runtime_error("stopped by signal " + std::to_string(signal) + " while " + stage +
                             ": " + left),
          signal_(signal) {}
    int signal() const { return signal_; }

  private:
    int signal_;
};

/// Installs the handlers (idempotent).
void install_stop_handlers();
/// The signal that asked to stop, or 0.
int stop_requested();

} // namespace abrade::core
