#include "core/progress.hpp"

#include <cstdio>
#include <unistd.h>

namespace abrade::core {

Progress::Progress(std::string label, bool quiet)
    : label_(std::move(label)), quiet_(quiet), tty_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()), last_(start_) {}

Progress::~Progress() {
    if (open_line_) std::fputc('\n', stderr);
}

void Progress::update(double fraction, const std::string& text) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    // A terminal line refreshes a few times a second; a log line every 10 s.
    if (since < (tty_ ? 0.2 : 10.0)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double left = fraction > 1e-9 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(stderr, "%s%s %5.1f%%  %s  elapsed %.0f s, left ~%.0f s%s", tty_ ? "\r" : "",
                 label_.c_str(), 100.0 * fraction, text.c_str(), elapsed, left,
                 tty_ ? "\033[K" : "\n");
    open_line_ = tty_;
    std::fflush(stderr);
}

void Progress::note(const std::string& text) {
    if (quiet_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "%s%s  %s  elapsed %.0f s%s", tty_ ? "\r" : "", label_.c_str(),
                 text.c_str(), elapsed, tty_ ? "\033[K" : "\n");
    open_line_ = tty_;
    std::fflush(stderr);
}

void Progress::done(const std::string& text) {
    if (quiet_) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "%s%s done in %.1f s %s%s\n", tty_ ? "\r" : "", label_.c_str(), elapsed,
                 text.c_str(), tty_ ? "\033[K" : "");
    open_line_ = false;
}

} // namespace abrade::core
