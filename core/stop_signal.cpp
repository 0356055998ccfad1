#include "core/stop_signal.hpp"

#include <csignal>

namespace abrade::core {

namespace {
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_stop_signal(int sig) {
    g_signal = sig;
    std::signal(sig, SIG_DFL); // the next one is not caught
}
} // namespace

void install_stop_handlers() {
    std::signal(SIGINT, on_stop_signal);
    std::signal(SIGTERM, on_stop_signal);
}

int stop_requested() {
    return g_signal;
}

} // namespace abrade::core
